#!/usr/bin/python3
"""The cost-growth chart (benchmarks/charts/cost_growth.py) on synthetic compare tables: the
fitted exponent is the one the costs were made with, a run that did not complete is left out,
and a table in which no strategy has two meshes is refused.

Run by ctest as cost_growth_chart (label unit): /usr/bin/python3 tests/test_cost_growth_chart.py
"""
import csv
import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmarks", "charts"))
import cost_growth  # noqa: E402
from chart_main import run_main  # noqa: E402


def write_table(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["run", "strategy", "status", "dofs", "steps", "cpu_seconds"])
        writer.writeheader()
        for i, row in enumerate(rows):
            writer.writerow({"run": f"r{i}", **row})


def run(argv):
    return run_main(cost_growth.main, argv)


class CostGrowth(unittest.TestCase):
    def test_the_fitted_exponent_is_the_costs(self):
        with tempfile.TemporaryDirectory() as d:
            rows = []
            for dofs in (1000, 4000, 16000):
                rows.append({"strategy": "unified", "status": "completed", "dofs": dofs, "steps": 10,
                             "cpu_seconds": 10 * 2e-6 * dofs ** 1.5})
                rows.append({"strategy": "iqn-ils", "status": "completed", "dofs": dofs, "steps": 20,
                             "cpu_seconds": 20 * 5e-4 * dofs})
            rows.append({"strategy": "iqn-ils", "status": "diverged", "dofs": 64000, "steps": 3, "cpu_seconds": 1e6})
            table = os.path.join(d, "table.csv")
            write_table(table, rows)
            status, out, _ = run([table])
            self.assertEqual(status, 0)
            self.assertRegex(out, r"\| unified \|.*\| 1\.50 \|")
            self.assertRegex(out, r"\| iqn-ils \| 1000 / 4000 / 16000 \|.*\| 1\.00 \|")
            with open(os.path.join(d, "cost_growth.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_one_mesh_per_strategy_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            table = os.path.join(d, "table.csv")
            write_table(table, [{"strategy": "unified", "status": "completed", "dofs": 1000, "steps": 1,
                                 "cpu_seconds": 1.0}])
            status, _, err = run([table])
            self.assertEqual(status, 1)
            self.assertIn("two or more meshes", err)
            self.assertFalse(os.path.exists(os.path.join(d, "cost_growth.png")))

    def test_a_missing_table_is_named(self):
        status, _, err = run(["/nonexistent/table.csv"])
        self.assertEqual(status, 1)
        self.assertIn("/nonexistent/table.csv", err)


if __name__ == "__main__":
    unittest.main()
