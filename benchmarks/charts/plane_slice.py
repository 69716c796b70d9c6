"""A tetrahedral mesh cut by a plane, and the boundary of a set of its cells: the geometry the
3D snapshots (valve_snapshots_3d.py) draw, in numpy only.

A tetrahedron that the plane crosses is cut in a triangle (one vertex on one side) or a
quadrilateral (two on each side); the cut's vertices lie on the crossed edges, where a P1
field is interpolated linearly along the edge, so that the field on the cut is the P1 field
itself. A vertex on the plane counts as lying above it: a face lying in the plane is then
cut once, from the tetrahedron below it (not at all where it bounds the mesh from below).
"""
import numpy as np

# The tetrahedron's four faces, each by its vertices' local numbers.
TET_FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])


class Cut:
    """The polygons of a plane cut: the triangles and the quadrilaterals, each with its
    corners' points (n x k x 3), the field's values there (n x k x ...), the cell it cuts
    and its corners' names (n x k x 2 vertex numbers, see _crossing)."""

    def __init__(self, triangles, quads):
        (self.triangle_points, self.triangle_values, self.triangle_cells, self.triangle_names) = triangles
        (self.quad_points, self.quad_values, self.quad_cells, self.quad_names) = quads

    def polygons(self):
        """The cut's polygons as (points, values, cells, names), the triangles first."""
        return [(self.triangle_points, self.triangle_values, self.triangle_cells, self.triangle_names),
                (self.quad_points, self.quad_values, self.quad_cells, self.quad_names)]

    def areas(self):
        """The area of each polygon, triangles first (their corners run round the polygon)."""
        found = []
        for points, _, _, _ in self.polygons():
            twice = np.zeros((len(points), 3))
            for k in range(points.shape[1]):
                twice += np.cross(points[:, k], points[:, (k + 1) % points.shape[1]])
            found.append(0.5 * np.linalg.norm(twice, axis=1))
        return np.concatenate(found)

    def triangulation(self):
        """The cut as one conforming triangulation, each polygon a fan of triangles, the
        corners that share a name merged: (points, values, triangles m x 3, the cell of each
        triangle). The triangles with a repeated corner (where the plane passes through a
        vertex or along an edge, the cut degenerates) are left out."""
        names, points, values, triangles, cells = [], [], [], [], []
        for corner_points, corner_values, polygon_cells, corner_names in self.polygons():
            n, k = corner_points.shape[:2]
            corners = sum(len(p) for p in points) + np.arange(n * k).reshape(n, k)
            names.append(corner_names.reshape(-1, 2))
            points.append(corner_points.reshape(-1, 3))
            values.append(corner_values.reshape((n * k,) + corner_values.shape[2:]))
            for j in range(1, k - 1):
                triangles.append(corners[:, [0, j, j + 1]])
                cells.append(polygon_cells)
        _, first, merged = np.unique(np.concatenate(names), axis=0, return_index=True, return_inverse=True)
        triangles = merged.reshape(-1)[np.concatenate(triangles)]
        distinct = ((triangles[:, 0] != triangles[:, 1]) & (triangles[:, 1] != triangles[:, 2])
                    & (triangles[:, 2] != triangles[:, 0]))
        return (np.concatenate(points)[first], np.concatenate(values)[first], triangles[distinct],
                np.concatenate(cells)[distinct])


def _crossing(points, values, tets, a, b, distance):
    """The points and values where the edges (tets[:, a], tets[:, b]) meet the plane, and
    the crossings' names: the edges as sorted vertex pairs, (v, v) for a vertex v on the
    plane (every edge from it meets the plane there); a, b are per-row local vertex numbers."""
    rows = np.arange(len(tets))
    va, vb = tets[rows, a], tets[rows, b]
    t = distance[va] / (distance[va] - distance[vb])  # one of the two lies strictly below
    shape = (-1,) + (1,) * (values.ndim - 1)
    point = points[va] + t[:, None] * (points[vb] - points[va])
    value = values[va] + t.reshape(shape) * (values[vb] - values[va])
    name = np.stack([np.where(distance[vb] == 0.0, vb, va), np.where(distance[va] == 0.0, va, vb)], axis=1)
    return point, value, np.sort(name, axis=1)


def slice_tetrahedra(points, tets, values, origin, normal):
    """The cut of the tetrahedra `tets` (n x 4 vertex numbers into `points`) by the plane
    through `origin` with normal `normal`, with the P1 field `values` (one row a vertex)."""
    points, values = np.asarray(points, float), np.asarray(values, float)
    tets = np.asarray(tets, np.int64)
    distance = (points - np.asarray(origin, float)) @ np.asarray(normal, float)
    above = distance[tets] >= 0.0
    count = above.sum(axis=1)
    # The local vertices, those below first: one above -> [b b b a], three -> [b a a a],
    # two -> [b b a a].
    order = np.argsort(above, axis=1, kind="stable")
    cells = np.arange(len(tets))

    def polygons(selected, edges):
        corners = [_crossing(points, values, tets[selected], order[selected, i], order[selected, j], distance)
                   for i, j in edges]
        return (np.stack([c[0] for c in corners], axis=1), np.stack([c[1] for c in corners], axis=1),
                cells[selected], np.stack([c[2] for c in corners], axis=1))

    one_above, three_above, two_above = count == 1, count == 3, count == 2
    lone_up = polygons(one_above, [(3, 0), (3, 1), (3, 2)])
    lone_down = polygons(three_above, [(0, 1), (0, 2), (0, 3)])
    triangles = tuple(np.concatenate([u, d]) for u, d in zip(lone_up, lone_down))
    # Below c, d (local 0, 1), above a, b (2, 3): the edges ac, ad, bd, bc run round the cut.
    quads = polygons(two_above, [(2, 0), (2, 1), (3, 1), (3, 0)])
    return Cut(triangles, quads)


def boundary_faces(tets, selected_cells):
    """The faces of the cells `selected_cells` (a boolean per cell) that belong to exactly one
    of them: (faces n x 3 vertex numbers, the cell each bounds)."""
    cells = np.flatnonzero(selected_cells)
    faces = np.asarray(tets, np.int64)[cells][:, TET_FACES]  # cells x 4 x 3
    flat, owner = faces.reshape(-1, 3), np.repeat(cells, 4)
    _, index, counts = np.unique(np.sort(flat, axis=1), axis=0, return_index=True, return_counts=True)
    once = index[counts == 1]
    return flat[once], owner[once]
