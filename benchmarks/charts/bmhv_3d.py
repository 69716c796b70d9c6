#!/usr/bin/python3
"""The bileaflet valve's discs in 3D (benchmarks/geometry/bmhv_3d.geo) at instants of a run: the
boundary triangles of the groups leaflet_1 and leaflet_2 as gmsh draws them (at the geometry's
angle), each turned rigidly about its hinge axis (the z line through (0, +-hinge_y, 0)) to the
angle the run's history.csv gives at that instant, with the aorta's wall as a wire frame. The
discs turn as rigid bodies in both models (the rigid one exactly; the stiff elastic one to
1e-6), so the turned surface is the disc the run had. The surfaces are read by gmsh_surfaces.py.

    /usr/bin/python3 benchmarks/charts/bmhv_3d.py RUN_DIR out.png [--times 0,0.05,0.15,0.3]
        [--drawn 57.5] [--hinge-y 0.007] [gmsh options, e.g. -setnumber h_leaflet 0.001]
"""
import argparse
import bisect
import csv
import math
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gmsh_surfaces  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

GEO = os.path.join(os.path.dirname(__file__), "..", "geometry", "bmhv_3d.geo")
COLOURS = {"leaflet_1": "#c0392b", "leaflet_2": "#2e86c1"}
SENSE = {"leaflet_1": 1.0, "leaflet_2": -1.0}  # hinges.opening_sense: counterclockwise about +z opens leaflet_1


def angles_at(history, t):
    """Each leaflet's angle [deg] at t, linear between the steps."""
    with open(history) as f:
        rows = list(csv.DictReader(f))
    times = [float(r["time"]) for r in rows]
    i = min(max(bisect.bisect_left(times, t), 1), len(times) - 1)
    w = 0.0 if times[i] == times[i - 1] else min(max((t - times[i - 1]) / (times[i] - times[i - 1]), 0.0), 1.0)
    return {g: (1 - w) * float(rows[i - 1][g + "_angle"]) + w * float(rows[i][g + "_angle"]) for g in COLOURS}


def turned(p, hinge_y, phi):
    """p turned by phi about the z line through (0, hinge_y)."""
    x, y, z = p[0], p[1] - hinge_y, p[2]
    c, s = math.cos(phi), math.sin(phi)
    return (c * x - s * y, hinge_y + s * x + c * y, z)


def draw_wall(ax, radius_mm, x_range):
    for x in x_range:
        ts = [2 * math.pi * k / 48 for k in range(49)]
        ax.plot([x] * len(ts), [radius_mm * math.cos(t) for t in ts], [radius_mm * math.sin(t) for t in ts],
                color="0.6", linewidth=0.5)
    for k in range(12):
        t = 2 * math.pi * k / 12
        ax.plot(x_range, [radius_mm * math.cos(t)] * 2, [radius_mm * math.sin(t)] * 2, color="0.8", linewidth=0.4)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("output")
    parser.add_argument("--times", default="0,0.05,0.15,0.3")
    parser.add_argument("--drawn", type=float, default=57.5, help="the geometry's angle [deg]")
    parser.add_argument("--hinge-y", type=float, default=0.007)
    parser.add_argument("--radius", type=float, default=0.0125)
    parser.add_argument("--title", default="")
    args, gmsh_args = parser.parse_known_args()
    vertices, triangles = gmsh_surfaces.surface_mesh(GEO, gmsh_args)
    times = [float(s) for s in args.times.split(",")]
    fig = plt.figure(figsize=(4 * len(times), 8.4))
    views = [(22, -58, "oblique"), (90, -90, "along z: the section's angles")]
    for panel, t in enumerate(times):
        angles = angles_at(os.path.join(args.run, "history.csv"), t)
        for row, (elevation, azimuth, view) in enumerate(views):
            ax = fig.add_subplot(2, len(times), row * len(times) + panel + 1, projection="3d")
            draw_wall(ax, 1e3 * args.radius, (-12.0, 12.0))
            for group, colour in COLOURS.items():
                sign = 1.0 if group == "leaflet_1" else -1.0
                phi = SENSE[group] * math.radians(angles[group] - args.drawn)
                faces = [[tuple(1e3 * c for c in turned(vertices[v], sign * args.hinge_y, phi)) for v in tri]
                         for tri in triangles.get(group, [])]
                ax.add_collection3d(Poly3DCollection(faces, facecolor=colour, edgecolor="k", linewidth=0.1,
                                                     alpha=0.9))
            ax.set_xlim(-12, 12), ax.set_ylim(-13, 13), ax.set_zlim(-13, 13)
            ax.set_box_aspect((24, 26, 26))
            ax.view_init(elev=elevation, azim=azimuth)
            ax.set_xlabel("x (flow) [mm]"), ax.set_ylabel("y [mm]"), ax.set_zlabel("z [mm]")
            ax.set_title(f"t = {t:.3f} s ({view}): {angles['leaflet_1']:.1f} / {angles['leaflet_2']:.1f} deg",
                         fontsize=8)
    fig.suptitle(args.title or "Bileaflet valve in 3D: the discs at the run's angles (from the valve plane)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"picture: {args.output}")


if __name__ == "__main__":
    main()
