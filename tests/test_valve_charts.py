#!/usr/bin/python3
"""The valve pictures (benchmarks/charts/valve_history.py, valve_snapshots.py) on synthetic
runs: a history.csv of one valve cycle with its phases in summary.json, and a fields.xdmf of
a unit square in eight triangles, two of them solid, written in core/xdmf_writer.cpp's
layout. Checks that the charts and snapshots are written as PNG, that a missing file or
column is refused naming it, that the solid outline is the region's boundary (not the edges
between solid cells) and that the moved mesh is the one drawn.

Run by ctest as valve_charts (label unit): /usr/bin/python3 tests/test_valve_charts.py
"""
import contextlib
import csv
import io
import json
import os
import shutil
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.dont_write_bytecode = True
CHARTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmarks", "charts")
sys.path.insert(0, CHARTS)
import valve_history  # noqa: E402
import valve_snapshots  # noqa: E402
import xdmf_series  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

# The phases of the cycle below, as core/valve_phases.cpp writes them (tests/test_valve_phases.cpp).
PHASES = {"max_area": 0.02, "max_area_time": 0.05,
          "thresholds": {"closed": 0.02, "rapid_closing": 0.25, "fully_open": 0.9},
          "phases": {"rapid_opening": {"start": 0.001, "end": 0.045, "duration": 0.044},
                     "quasi_steady": {"start": 0.045, "end": 0.2227, "duration": 0.1777},
                     "slow_closing": {"start": 0.2227, "end": 0.37, "duration": 0.1473},
                     "rapid_closing": {"start": 0.37, "end": 0.3976, "duration": 0.0276}},
          "closure_time": 0.3976, "contact_time": 0.4, "release_time": None, "reopening_time": None}


class Result:
    def __init__(self, returncode, stdout, stderr):
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr


def run(script, *args):
    """The script's main() in this process (one matplotlib start for all tests), as the
    command line `script args` would run it: exit code, stdout and stderr."""
    module = {"valve_history.py": valve_history, "valve_snapshots.py": valve_snapshots}[script]
    out, err = io.StringIO(), io.StringIO()
    argv, sys.argv = sys.argv, [script, *args]
    code = 0
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            module.main()
    except SystemExit as exit:
        code = exit.code if isinstance(exit.code, int) else 1
        if isinstance(exit.code, str):
            err.write(exit.code + "\n")
    finally:
        sys.argv = argv
    return Result(code, out.getvalue(), err.getvalue())


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == PNG_SIGNATURE and os.path.getsize(path) > 1000


def write_history(directory, columns):
    time = np.linspace(0.0, 0.5, 101)
    area = np.interp(time, [0, 0.05, 0.2, 0.37, 0.4, 0.5], [0, 0.02, 0.02, 0.005, 0, 0])
    data = {"step": np.arange(len(time)), "time": time, "opening_area": area,
            "flow_rate": 5.0 * area * np.cos(6 * time), "pressure_drop": 100 * np.sin(8 * time),
            "leaflet_angle_1": 45 * area / 0.02, "contact": (time >= 0.4).astype(float)}
    with open(os.path.join(directory, "history.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for i in range(len(time)):
            writer.writerow([data[c][i] for c in columns])


def write_fields(directory, moved):
    """A unit square, 2 x 2 squares of two triangles each, written at t = 0, 0.2, 0.4. The
    lower left square (cells 0, 1) is solid, and at 0.4 s the lower right one too (a contact
    switch). The mesh is shifted by `moved` from 0.2 s on: geometry 1, which the step at 0.4 s
    refers to again (unmoved since), as the writer does."""
    xs = np.array([[i * 0.5, j * 0.5, 0.0] for j in range(3) for i in range(3)])
    cells = []
    for j in range(2):
        for i in range(2):
            v = j * 3 + i
            cells += [[v, v + 1, v + 4], [v, v + 4, v + 3]]
    times, geometry = [0.0, 0.2, 0.4], [0, 1, 1]
    with h5py.File(os.path.join(directory, "fields.h5"), "w") as h5:
        h5["/mesh/topology"] = np.array(cells, dtype=np.int64)
        h5["/mesh/geometry/0"] = xs
        h5["/mesh/geometry/1"] = xs + [moved, 0.0, 0.0]
        for k in range(3):
            shift = moved if k else 0.0
            phase = np.ones(len(cells))
            phase[:4 if k == 2 else 2] = 0.0
            h5[f"/fields/velocity/{k}"] = np.column_stack([xs[:, 1] * (k + 1), 0 * xs[:, 0], 0 * xs[:, 0]])
            h5[f"/fields/displacement/{k}"] = np.tile([shift, 0.0, 0.0], (len(xs), 1))
            h5[f"/fields/phase/{k}"] = phase
    def item(dimensions, kind, dataset):
        return (f'<DataItem Dimensions="{dimensions}" NumberType="{kind}" Precision="8" Format="HDF">'
                f"fields.h5:{dataset}</DataItem>")

    def attribute(name, kind, center, dimensions, k):
        return (f'<Attribute Name="{name}" AttributeType="{kind}" Center="{center}">'
                f"{item(dimensions, 'Float', f'/fields/{name}/{k}')}</Attribute>")

    grids = ""
    for k, time in enumerate(times):
        grids += (f'<Grid Name="mesh" GridType="Uniform"><Time Value="{time}"/>'
                  f'<Topology TopologyType="Triangle" NumberOfElements="{len(cells)}" NodesPerElement="3">'
                  f"{item(f'{len(cells)} 3', 'Int', '/mesh/topology')}</Topology>"
                  f'<Geometry GeometryType="XYZ">{item("9 3", "Float", f"/mesh/geometry/{geometry[k]}")}</Geometry>'
                  f'{attribute("velocity", "Vector", "Node", "9 3", k)}'
                  f'{attribute("displacement", "Vector", "Node", "9 3", k)}'
                  f'{attribute("phase", "Scalar", "Cell", len(cells), k)}</Grid>\n')
    with open(os.path.join(directory, "fields.xdmf"), "w") as f:
        f.write('<?xml version="1.0"?><Xdmf Version="3.0"><Domain>'
                f'<Grid Name="mesh" GridType="Collection" CollectionType="Temporal">{grids}</Grid></Domain></Xdmf>')


def write_summary(directory):
    with open(os.path.join(directory, "summary.json"), "w") as f:
        json.dump({"case": "synthetic-valve", "status": "completed", "valve": PHASES}, f)


class ValveHistory(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="valve_charts_")
        self.addCleanup(shutil.rmtree, self.dir)

    def test_chart_written_with_phases(self):
        write_history(self.dir, ["step", "time", "opening_area", "flow_rate", "pressure_drop", "leaflet_angle_1",
                                 "contact"])
        write_summary(self.dir)
        result = run("valve_history.py", self.dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertNotIn("no phases shaded", result.stdout)
        self.assertTrue(is_png(os.path.join(self.dir, "valve_history.png")))

    def test_missing_column_is_named(self):
        write_history(self.dir, ["step", "time", "opening_area", "pressure_drop"])
        result = run("valve_history.py", self.dir)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("no column 'flow_rate'", result.stderr)
        self.assertIn("--flow", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "valve_history.png")))

    def test_missing_history_is_named(self):
        result = run("valve_history.py", self.dir)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("history.csv does not exist", result.stderr)


class ValveSnapshots(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="valve_snapshots_")
        self.addCleanup(shutil.rmtree, self.dir)
        write_fields(self.dir, moved=0.25)

    def test_snapshots_at_the_phase_instants(self):
        write_summary(self.dir)
        result = run("valve_snapshots.py", self.dir, "--phases", "--dpi", "60")
        self.assertEqual(result.returncode, 0, result.stderr)
        written = sorted(os.listdir(os.path.join(self.dir, "snapshots")))
        # The four phase starts, the closure and the contact, each from the nearest output.
        self.assertEqual(written, ["snapshot_closure_t0.4000.png", "snapshot_contact_t0.4000.png",
                                   "snapshot_quasi_steady_start_t0.0000.png",
                                   "snapshot_rapid_closing_start_t0.4000.png",
                                   "snapshot_rapid_opening_start_t0.0000.png",
                                   "snapshot_slow_closing_start_t0.2000.png"])
        for name in written:
            self.assertTrue(is_png(os.path.join(self.dir, "snapshots", name)))

    def test_time_outside_the_outputs_is_refused(self):
        result = run("valve_snapshots.py", self.dir, "--times", "0.7")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("no output near t = 0.7", result.stderr)

    def test_without_fields_names_the_file(self):
        result = run("valve_snapshots.py", os.path.join(self.dir, "missing"), "--times", "0")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("fields.xdmf does not exist", result.stderr)

    def test_solid_outline_is_the_region_boundary(self):
        series = xdmf_series.Series(os.path.join(self.dir, "fields.xdmf"))
        outlines = []
        for step in series.steps[0], series.steps[2]:
            solid = step.field("phase", "Cell") < 0.5
            outlines.append(sorted(valve_snapshots.solid_outline(step.topology(), solid)))
        # The lower left square: its four sides, not its diagonal (shared by its two cells);
        # after the switch at 0.4 s the lower half: six sides, not the edge between the squares.
        self.assertEqual(outlines[0], [(0, 1), (0, 3), (1, 4), (3, 4)])
        self.assertEqual(outlines[1], [(0, 1), (0, 3), (1, 2), (2, 5), (3, 4), (4, 5)])

    def test_moved_mesh_is_drawn(self):
        series = xdmf_series.Series(os.path.join(self.dir, "fields.xdmf"))
        x0, x1, x2 = (series.moved_coordinates(s) for s in series.steps)
        np.testing.assert_allclose(x1 - x0, np.tile([0.25, 0.0], (9, 1)))  # the geometry, not + displacement
        np.testing.assert_allclose(x2, x1)


if __name__ == "__main__":
    unittest.main()
