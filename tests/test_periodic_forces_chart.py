#!/usr/bin/python3
"""The periodic forces chart (benchmarks/charts/periodic_forces.py) on a synthetic run: the
titles carry the run's statistics against the reference, a PNG is written, and a run without
a history or without a lift column is refused with the file named.

Run by ctest as periodic_forces_chart (label unit): /usr/bin/python3 tests/test_periodic_forces_chart.py
"""
import json
import math
import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmarks", "charts"))
import periodic_forces  # noqa: E402
from chart_main import run_main  # noqa: E402


def write_run(d, columns=("time", "drag", "lift")):
    with open(os.path.join(d, "history.csv"), "w") as f:
        f.write("step," + ",".join(columns) + "\n")
        for n in range(200):
            t = 0.01 * n
            values = {"time": t, "drag": 440 + 5 * math.sin(8 * math.pi * t), "lift": 400 * math.sin(4 * math.pi * t)}
            f.write(f"{n}," + ",".join(str(values[c]) for c in columns) + "\n")
    quantities = {"drag": {"mean": 440.0, "amplitude": 5.0, "frequency": 4.0, "error": {"mean": 0.001},
                           "reference": {"mean": 439.45, "amplitude": 5.6183}},
                  "lift": {"mean": 0.0, "amplitude": 400.0, "frequency": 2.0, "error": {"amplitude": -0.0864},
                           "reference": {"mean": -11.893, "amplitude": 437.81}}}
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"quantities": quantities}, f)


def run(argv):
    return run_main(periodic_forces.main, argv)


class PeriodicForces(unittest.TestCase):
    def test_a_run_is_drawn_with_its_statistics(self):
        self.assertEqual(periodic_forces.statistics({"amplitude": 400.0, "error": {"amplitude": -0.0864}}),
                         "amplitude 400 (-8.6 %)")
        with tempfile.TemporaryDirectory() as d:
            write_run(d)
            status, out, _ = run([d])
            self.assertEqual(status, 0)
            self.assertIn("forces.png", out)
            with open(os.path.join(d, "forces.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_a_missing_history_or_column_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            status, _, err = run([d])
            self.assertEqual(status, 1)
            self.assertIn("cannot read the run", err)
            write_run(d, columns=("time", "drag"))
            status, _, err = run([d])
            self.assertEqual(status, 1)
            self.assertIn("history.csv has no column lift", err)


if __name__ == "__main__":
    unittest.main()
