#!/usr/bin/python3
"""PNG snapshots of a 3D run without ParaView, one figure an instant: the leaflets on the
moved mesh from the aorta (looking down the axis, -z) and from an oblique viewpoint, and the
velocity magnitude in a meridional plane through the root's axis (z).

Usage: valve_snapshots_3d.py RUN_DIR [--times T1,T2,...] [--phases] [-o OUT_DIR] [--vmax V]
                             [--angle DEG] [--zlim A,B] [--dpi N]

RUN_DIR holds fields.xdmf / fields.h5 (a run with output.fields=true) on tetrahedra and
summary.json. The leaflets are the boundary faces of the solid cells (cell field "phase" 0),
shaded, coloured by the displacement's magnitude; the cells that are solid but were fluid at
the first output (the closing cells, switched at contact) in one colour of their own. The
plane holds the axis and the direction at azimuth --angle (default 0: the plane y = 0, through
the middle of the leaflet centred on +x and the commissure opposite); its cut of the mesh
carries the P1 velocity interpolated linearly, drawn in filled contours (40 levels), the solid
cells' cut on top in grey with its outline. --times, --phases, --vmax, -o and --dpi are those
of valve_snapshots.py; --vmax tops the velocity scale, the displacement scale is the largest
over the snapshots drawn. --zlim=A,B (mm) crops the plane's z range. Writes OUT_DIR/snapshot3d_<instant>_t<time>.png
(snapshot3d_t<time>.png for --times; default OUT_DIR: RUN_DIR/snapshots) and prints each path.
"""
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only; these are small
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

import plane_slice  # noqa: E402
import valve_snapshots  # noqa: E402
import valve_summary  # noqa: E402
import xdmf_series  # noqa: E402

MM = 1e3  # metres to millimetres
CLOSING_COLOUR = np.array([0.85, 0.33, 0.2])
# (elevation, azimuth, title) of the 3D views: matplotlib's camera angles in degrees.
VIEWS = [(90, -90, "from the aorta, down the axis (-z)"), (25, -60, "oblique (elevation 25°, azimuth -60°)")]


def fail(message):
    sys.exit(f"valve_snapshots_3d.py: {message}")


def numbers(text, option, count=None):
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        fail(f"{option} {text!r}: expected numbers separated by commas")
    if count is not None and len(values) != count:
        fail(f"{option} {text!r}: expected {count} numbers separated by commas")
    return values


class Snapshot:
    """One output's mesh, moved, with the solid cells, the closing ones among them, and its
    cut by the plane through the axis at azimuth `angle` (plane_slice.Cut.triangulation)."""

    def __init__(self, series, step, first_solid, angle):
        self.step = step
        self.points = series.moved_coordinates(step, dim=3) * MM
        self.tets = step.topology()
        if not step.has("phase"):
            fail(f"{series.path}: no cell field 'phase' at t = {step.time:g} (the unified solver writes it)")
        self.solid = step.field("phase", "Cell") < 0.5
        same_mesh = len(first_solid) == len(self.solid)
        self.closing = self.solid & ~first_solid if same_mesh else np.zeros_like(self.solid)
        self.displacement = np.linalg.norm(step.field("displacement", "Node"), axis=1) * MM
        self.radial = np.array([np.cos(angle), np.sin(angle), 0.0])
        normal = np.array([-np.sin(angle), np.cos(angle), 0.0])
        cut = plane_slice.slice_tetrahedra(self.points, self.tets, step.field("velocity", "Node"), np.zeros(3),
                                           normal)
        self.slice = cut.triangulation()
        if not len(self.slice[2]):
            fail(f"{series.path}: the plane through the z axis at azimuth {np.degrees(angle):g}° misses the mesh "
                 f"at t = {step.time:g}")

    def largest_displacement(self):
        return float(self.displacement[np.unique(self.tets[self.solid])].max(initial=0.0))

    def largest_speed(self):
        return float(np.linalg.norm(self.slice[1], axis=1).max(initial=0.0))


def plane_coordinates(points, radial):
    """Points of the plane as (signed distance from the axis along `radial`, z)."""
    return np.stack([points[..., :3] @ radial, points[..., 2]], axis=-1)


def draw_leaflets(ax, snap, view, d_top, cmap):
    faces, owner = plane_slice.boundary_faces(snap.tets, snap.solid)
    corners = snap.points[faces]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normal /= np.maximum(np.linalg.norm(normal, axis=1), 1e-300)[:, None]
    elevation, azimuth = np.radians(view[0]), np.radians(view[1] + 30)  # lit from beside the eye
    light = np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
    # Two-sided: a face's orientation in the list says nothing of which side is wetted.
    brightness = 0.35 + 0.65 * np.abs(normal @ (light / np.linalg.norm(light)))
    colour = cmap(np.clip(snap.displacement[faces].mean(axis=1) / d_top, 0, 1))[:, :3]
    colour[snap.closing[owner]] = CLOSING_COLOUR
    ax.add_collection3d(Poly3DCollection(corners, facecolors=colour * brightness[:, None], edgecolors="none"))
    low, high = snap.points[faces].reshape(-1, 3).min(axis=0), snap.points[faces].reshape(-1, 3).max(axis=0)
    centre, half = 0.5 * (low + high), 0.5 * (high - low).max()
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1), zoom=1.15)
    ax.view_init(elev=view[0], azim=view[1])
    ax.set_xlabel("x [mm]"), ax.set_ylabel("y [mm]")
    if view[0] == 90:
        ax.set_zticks([])  # seen edge-on
    else:
        ax.set_zlabel("z [mm]")
    ax.set_title(view[2] + (f"\nclosing cells in orange ({int(snap.closing.sum())})" if snap.closing.any() else ""),
                 fontsize=10)


def draw_slice(ax, snap, limits, zlim):
    points, velocity, triangles, cells = snap.slice
    xy = plane_coordinates(points, snap.radial)
    tri = Triangulation(xy[:, 0], xy[:, 1], triangles)
    # Filled contours of the P1 field, linear on each triangle: Gouraud shading would show
    # the slivers that a plane through a mesh's vertices cuts as streaks of extrapolated colour.
    speed = np.linalg.norm(velocity, axis=1)
    image = ax.tricontourf(tri, speed, levels=np.linspace(*limits, 41), cmap="viridis",
                           extend="max" if speed.max(initial=0.0) > limits[1] else "neither")
    solid_triangles = snap.solid[cells]
    ax.add_collection(PolyCollection(xy[triangles[solid_triangles]], facecolor=valve_snapshots.SOLID_COLOUR,
                                     edgecolor="none", antialiased=False, zorder=2))
    outline = valve_snapshots.solid_outline(triangles, solid_triangles)
    ax.add_collection(LineCollection([xy[list(e)] for e in outline], colors="k", linewidths=0.6, zorder=3))
    ax.set_aspect("equal")
    if zlim:
        ax.set_ylim(*zlim)
    angle = np.degrees(np.arctan2(snap.radial[1], snap.radial[0]))
    ax.set_xlabel("x [mm]" if abs(angle) < 1e-9 else f"distance from the axis towards azimuth {angle:g}° [mm]")
    ax.set_ylabel("z [mm]")
    ax.set_title("|u| in the plane y = 0" if abs(angle) < 1e-9 else f"|u| in the plane at azimuth {angle:g}°",
                 fontsize=10)
    return image


def draw(snap, label, asked, scales, view, path):
    fig = plt.figure(figsize=(16, 6.2))
    grid = fig.add_gridspec(1, 3, width_ratios=[1, 1, 0.9], wspace=0.35, left=0.03, right=0.95)
    cmap = plt.get_cmap("magma_r")
    for k, camera in enumerate(VIEWS):
        draw_leaflets(fig.add_subplot(grid[0, k], projection="3d"), snap, camera, scales["displacement"], cmap)
    mappable = plt.cm.ScalarMappable(norm=plt.Normalize(0, scales["displacement"]), cmap=cmap)
    fig.colorbar(mappable, ax=fig.axes[:2], label="displacement [mm]", orientation="horizontal", fraction=0.05,
                 pad=0.12, shrink=0.5, ticks=MaxNLocator(5))
    ax = fig.add_subplot(grid[0, 2])
    image = draw_slice(ax, snap, scales["velocity"], view["zlim"])
    fig.colorbar(image, ax=ax, label="velocity magnitude [m/s]", fraction=0.05, pad=0.03, ticks=MaxNLocator(6))
    fig.suptitle(valve_snapshots.instant_title(view["case"], snap.step.time, asked, label))
    fig.savefig(path, dpi=view["dpi"])
    plt.close(fig)


def main():
    parser = valve_snapshots.snapshot_parser(__doc__)
    parser.add_argument("--vmax", type=float)
    parser.add_argument("--angle", type=float, default=0.0)
    parser.add_argument("--zlim")
    parser.add_argument("--dpi", type=int, default=110)
    args = parser.parse_args()
    if args.times and args.phases:
        fail("give --times or --phases, not both")
    if args.vmax is not None and not args.vmax > 0:
        fail(f"--vmax {args.vmax:g}: expected a speed above 0 (m/s)")
    try:
        if args.times:
            instants = [(None, t) for t in numbers(args.times, "--times")]
        else:
            instants = valve_summary.phase_instants(args.run_dir)
        series = xdmf_series.Series(os.path.join(args.run_dir, "fields.xdmf"))
        if series.topology_type != "Tetrahedron":
            fail(f"{series.path}: 3D tetrahedral meshes only (this one has {series.topology_type} cells)")
        first = series.steps[0]
        first_solid = first.field("phase", "Cell") < 0.5 if first.has("phase") else np.zeros(0, bool)
        angle = np.radians(args.angle)
        chosen = [(label, t, Snapshot(series, series.nearest(t), first_solid, angle)) for label, t in instants]
        speed_top = max(max(s.largest_speed() for _, _, s in chosen), 1e-12)
        scales = {"velocity": (0.0, args.vmax if args.vmax is not None else speed_top),
                  "displacement": max(max(s.largest_displacement() for _, _, s in chosen), 1e-12)}
        try:
            summary = valve_summary.read(os.path.join(args.run_dir, "summary.json"))
        except valve_summary.SummaryError:
            summary = {}  # only the case name comes from it here
        view = {"case": valve_summary.case_name(summary, args.run_dir), "dpi": args.dpi,
                "zlim": numbers(args.zlim, "--zlim", 2) if args.zlim else None}
        out = args.output or os.path.join(args.run_dir, "snapshots")
        os.makedirs(out, exist_ok=True)
        for label, asked, snap in chosen:
            path = os.path.join(out, f"snapshot3d_{label + '_' if label else ''}t{snap.step.time:.4f}.png")
            draw(snap, label, asked, scales, view, path)
            print(f"valve_snapshots_3d.py: wrote {path}")
    except (xdmf_series.XdmfError, valve_summary.SummaryError) as error:
        fail(str(error))


if __name__ == "__main__":
    main()
