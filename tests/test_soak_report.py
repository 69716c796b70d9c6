#!/usr/bin/python3
"""The soak's report (benchmarks/reliability/soak_report.py) on a synthetic soak: one row per
finished 2 s segment with the swing of uy_A over its last second, the minimum quality and the
segment's summary figures, a running segment marked so, and the chart written.

Run by ctest as soak_report (label unit): /usr/bin/python3 tests/test_soak_report.py
"""
import json
import math
import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmarks", "reliability"))
import soak_report  # noqa: E402


def write_soak(directory, swing, end):
    run = os.path.join(directory, "fsi3-l1-unified")
    os.makedirs(run)
    with open(os.path.join(run, "history.csv"), "w") as f:
        f.write("step,time,drag,uy_A,min_quality\n")
        for n in range(1, int(end * 100) + 1):
            t = 0.01 * n
            f.write(f"{n},{t},{460 + math.sin(t)},{swing * math.sin(2 * math.pi * 5.3 * t)},{0.7 - 0.001 * t}\n")
    for seg_end in (2, 4):
        with open(os.path.join(run, f"summary-t{seg_end}.json"), "w") as f:
            json.dump({"status": "completed", "cost": {"cpu_seconds": 10.0 * seg_end},
                       "quantities": {"stress_state_drift": {"value": 1e-12},
                                      "nonlinear_iterations": {"mean": 4.0}}}, f)


class SoakReport(unittest.TestCase):
    def test_segments_swing_and_chart(self):
        with tempfile.TemporaryDirectory() as d:
            write_soak(d, 0.0327, 5.0)
            runs = soak_report.soak_runs(d)
            text = soak_report.report(runs)
            rows = [line for line in text.splitlines() if line.startswith("| ") and "segment" not in line]
            self.assertEqual(len(rows), 3, text)  # 2 s and 4 s finished, 5 s running
            first = [c.strip() for c in rows[0].strip("|").split("|")]
            self.assertAlmostEqual(float(first[0]), 2.0)
            self.assertAlmostEqual(float(first[1]), 0.7 - 0.002, places=4)
            self.assertAlmostEqual(float(first[2]), 0.0327, delta=0.0327 * 0.01)  # half the range
            self.assertEqual(first[-1], "completed")
            self.assertEqual(first[-2], "20")
            self.assertTrue(rows[2].rstrip().endswith("running |"), rows[2])
            png = os.path.join(d, "soak.png")
            soak_report.chart(runs, png)
            self.assertGreater(os.path.getsize(png), 10000)


if __name__ == "__main__":
    unittest.main()
