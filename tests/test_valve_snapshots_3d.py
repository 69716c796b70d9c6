#!/usr/bin/python3
"""The 3D valve snapshots (benchmarks/charts/plane_slice.py, valve_snapshots_3d.py) on a unit
cube in 3 x 3 x 3 small cubes of six tetrahedra each (Kuhn's split, conforming). Checks that a
plane's cut has the cross-section's area and perimeter, through cells, vertices and along
edges; that a linear field is reproduced at the cut's corners; that the boundary faces of a
set of cells enclose it; that the script draws a run of that cube with a contact switch,
and refuses a run without fields naming the file; and that the Courant number of that run
(benchmarks/valves/courant.py) is k max|u| / h with h the cells' longest edge.

Run by ctest as valve_snapshots_3d (label unit): /usr/bin/python3 tests/test_valve_snapshots_3d.py
"""
import contextlib
import io
import itertools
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
import plane_slice  # noqa: E402
import valve_snapshots  # noqa: E402
import valve_snapshots_3d  # noqa: E402
import xdmf_series  # noqa: E402

sys.path.insert(0, os.path.join(CHARTS, "..", "valves"))
import courant  # noqa: E402

N = 3  # small cubes a side


def unit_cube():
    points = np.array([[i, j, k] for k in range(N + 1) for j in range(N + 1) for i in range(N + 1)], float) / N
    index = lambda i, j, k: i + (N + 1) * (j + (N + 1) * k)  # noqa: E731
    tets = []
    for i, j, k in itertools.product(range(N), repeat=3):
        for order in itertools.permutations(range(3)):
            corner = [i, j, k]
            path = [index(*corner)]
            for axis in order:
                corner[axis] += 1
                path.append(index(*corner))
            tets.append(path)
    return points, np.array(tets)


def triangle_areas(points, triangles):
    corners = points[triangles]
    return 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)


# (origin, normal, the cross-section's area, its perimeter) of planes through the cube: inside
# the small cubes, through their vertices and faces (z = 1/3), along their edges (x = y), a
# regular hexagon of side sqrt(2)/2, and a slanted rectangle.
PLANES = [([0, 0, 0.3], [0, 0, 1], 1.0, 4.0),
          ([0, 0, 1 / 3], [0, 0, 1], 1.0, 4.0),
          ([0, 0, 0], [1, -1, 0], np.sqrt(2), 2 + 2 * np.sqrt(2)),
          ([0.5, 0.5, 0.5], [1, 1, 1], 3 * np.sqrt(3) / 4, 3 * np.sqrt(2)),
          ([0.2, 0, 0], [1, 0, -0.3], np.sqrt(1.09), 2 + 2 * np.sqrt(1.09))]


class PlaneSlice(unittest.TestCase):
    def setUp(self):
        self.points, self.tets = unit_cube()
        self.matrix = np.array([[1.0, -2.0, 0.5], [0.3, 0.7, -1.1], [2.0, 0.0, 1.5]])
        self.velocity = self.points @ self.matrix.T + [0.1, -0.2, 0.3]

    def test_cut_area_is_the_cross_section(self):
        for origin, normal, area, _ in PLANES:
            cut = plane_slice.slice_tetrahedra(self.points, self.tets, self.velocity, origin, normal)
            self.assertAlmostEqual(cut.areas().sum(), area, places=12, msg=f"plane {origin}, {normal}")
            points, _, triangles, _ = cut.triangulation()
            self.assertAlmostEqual(triangle_areas(points, triangles).sum(), area, places=12)

    def test_cut_is_conforming(self):
        # One corner a place, no triangle of zero area (the cuts through a vertex or along an
        # edge merged away), and the sides used once are the cross-section's boundary: were the
        # corners of neighbouring polygons not merged, their shared sides would count too.
        for origin, normal, _, perimeter in PLANES:
            cut = plane_slice.slice_tetrahedra(self.points, self.tets, self.velocity, origin, normal)
            points, _, triangles, _ = cut.triangulation()
            self.assertEqual(len(np.unique(points.round(12), axis=0)), len(points))
            self.assertGreater(triangle_areas(points, triangles).min(), 1e-6)
            outline = valve_snapshots.solid_outline(triangles, np.ones(len(triangles), bool))
            length = sum(np.linalg.norm(points[a] - points[b]) for a, b in outline)
            self.assertAlmostEqual(length, perimeter, places=12, msg=f"plane {origin}, {normal}")

    def test_linear_field_is_reproduced(self):
        for origin, normal, _, _ in PLANES:
            cut = plane_slice.slice_tetrahedra(self.points, self.tets, self.velocity, origin, normal)
            for points, values, _, _ in cut.polygons():
                np.testing.assert_allclose(values, points @ self.matrix.T + [0.1, -0.2, 0.3], rtol=0, atol=1e-13)
                distance = (points - origin) @ np.asarray(normal, float)
                np.testing.assert_allclose(distance, 0.0, atol=1e-14)

    def test_boundary_faces_enclose_the_cells(self):
        centres = self.points[self.tets].mean(axis=1)
        for selected, area in [(np.ones(len(self.tets), bool), 6.0), (centres[:, 2] < 1 / 3, 2 + 4 / 3)]:
            faces, owner = plane_slice.boundary_faces(self.tets, selected)
            self.assertAlmostEqual(triangle_areas(self.points, faces).sum(), area, places=12)
            self.assertTrue(selected[owner].all())


def write_cube_run(directory, topology_type="Tetrahedron"):
    """The cube, centred on the z axis, at t = 0 and 0.1 s, the bottom layer solid, at 0.1 s the layer above too (a
    contact switch), the mesh moved by a uniform displacement, a shear flow."""
    points, tets = unit_cube()
    points[:, :2] -= 0.5
    centres = points[tets].mean(axis=1)
    with h5py.File(os.path.join(directory, "fields.h5"), "w") as h5:
        h5["/mesh/topology"] = tets
        for k in range(2):
            shift = np.tile([0.0, 0.0, 0.01 * k], (len(points), 1))
            h5[f"/mesh/geometry/{k}"] = points + shift
            h5[f"/fields/displacement/{k}"] = shift
            h5[f"/fields/velocity/{k}"] = np.column_stack([points[:, 2], 0 * points[:, 0], 0 * points[:, 0]])
            h5[f"/fields/phase/{k}"] = (centres[:, 2] >= (k + 1) / 3).astype(float)

    def item(dimensions, kind, dataset):
        return f'<DataItem Dimensions="{dimensions}" NumberType="{kind}" Format="HDF">fields.h5:{dataset}</DataItem>'

    grids = ""
    for k in range(2):
        fields = "".join(f'<Attribute Name="{name}" Center="{center}">{item(shape, "Float", f"/fields/{name}/{k}")}'
                         "</Attribute>" for name, center, shape in
                         [("velocity", "Node", f"{len(points)} 3"), ("displacement", "Node", f"{len(points)} 3"),
                          ("phase", "Cell", len(tets))])
        grids += (f'<Grid Name="mesh" GridType="Uniform"><Time Value="{0.1 * k}"/>'
                  f'<Topology TopologyType="{topology_type}">{item(f"{len(tets)} 4", "Int", "/mesh/topology")}'
                  f'</Topology><Geometry GeometryType="XYZ">{item(f"{len(points)} 3", "Float", f"/mesh/geometry/{k}")}'
                  f"</Geometry>{fields}</Grid>")
    with open(os.path.join(directory, "fields.xdmf"), "w") as f:
        f.write('<?xml version="1.0"?><Xdmf Version="3.0"><Domain>'
                f'<Grid Name="mesh" GridType="Collection" CollectionType="Temporal">{grids}</Grid></Domain></Xdmf>')
    return int((centres[:, 2] < 2 / 3).sum() - (centres[:, 2] < 1 / 3).sum())


def run(*args):
    """valve_snapshots_3d.py's main() in this process: its exit code and stderr."""
    err = io.StringIO()
    argv, sys.argv = sys.argv, ["valve_snapshots_3d.py", *args]
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
            valve_snapshots_3d.main()
        return 0, err.getvalue()
    except SystemExit as exit:
        return (exit.code if isinstance(exit.code, int) else 1), err.getvalue() + str(exit.code)
    finally:
        sys.argv = argv


class Snapshots3d(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="valve_snapshots_3d_")
        self.addCleanup(shutil.rmtree, self.dir)

    def test_snapshots_of_a_run_with_a_switch(self):
        switched = write_cube_run(self.dir)
        code, err = run(self.dir, "--times", "0,0.1", "--dpi", "40")
        self.assertEqual(code, 0, err)
        for name in "snapshot3d_t0.0000.png", "snapshot3d_t0.1000.png":
            with open(os.path.join(self.dir, "snapshots", name), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        series = xdmf_series.Series(os.path.join(self.dir, "fields.xdmf"))
        first = series.steps[0].field("phase", "Cell") < 0.5
        snap = valve_snapshots_3d.Snapshot(series, series.steps[1], first, 0.0)
        self.assertEqual(int(snap.closing.sum()), switched)
        self.assertAlmostEqual(snap.largest_displacement(), 10.0)  # 0.01 m in mm

    def test_without_fields_names_the_file(self):
        code, err = run(os.path.join(self.dir, "missing"), "--times", "0")
        self.assertNotEqual(code, 0)
        self.assertIn("fields.xdmf does not exist", err)

    def test_triangle_mesh_is_refused(self):
        write_cube_run(self.dir, topology_type="Triangle")
        code, err = run(self.dir, "--times", "0")
        self.assertNotEqual(code, 0)
        self.assertIn("3D tetrahedral meshes only", err)


class Courant(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="courant_")
        self.addCleanup(shutil.rmtree, self.dir)

    def test_the_number_is_k_times_speed_over_the_longest_edge(self):
        write_cube_run(self.dir)
        with open(os.path.join(self.dir, "summary.json"), "w") as f:
            json.dump({"settings": {"time": {"dt": 0.01}}}, f)
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(courant.main([self.dir]), 0)
        # The fastest cells touch the top, |u| = z = 1; Kuhn's tetrahedra's longest edge is the
        # small cube's diagonal, sqrt(3) / N.
        expected = 0.01 * 1.0 / (np.sqrt(3) / N)
        self.assertIn(f"largest CFL {expected:.3f}", out.getvalue())

    def test_a_run_without_its_time_step_is_named(self):
        write_cube_run(self.dir)
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            self.assertEqual(courant.main([self.dir]), 1)
        self.assertIn("summary.json", err.getvalue())


if __name__ == "__main__":
    unittest.main()
