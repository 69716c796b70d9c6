#!/usr/bin/python3
"""PNG snapshots of a 2D run without ParaView: the velocity magnitude on the moved mesh, the
solid cells (cell field "phase" 0: the leaflets, and the closing cells after contact) drawn
on top in one colour with their outline, axes in mm, the time in the title.

Usage: valve_snapshots.py RUN_DIR [--times T1,T2,...] [--phases] [-o OUT_DIR]
                          [--field velocity|pressure] [--vmax V] [--xlim A,B] [--ylim A,B]
                          [--dpi N]

RUN_DIR holds fields.xdmf / fields.h5 (a run with output.fields=true) and summary.json.
--times draws the outputs nearest the given times; --phases the instants of the valve's
phases in summary.json (each phase's start, the closure, the contact, the reopening); with
neither, --phases. All snapshots share one colour scale (its top: --vmax, or the largest
value over the snapshots drawn), so that they compare. Lengths are taken in metres and
shown in mm; --xlim/--ylim are in mm. Writes OUT_DIR/snapshot_<instant>_t<time>.png
(snapshot_t<time>.png for --times; default OUT_DIR: RUN_DIR/snapshots) and prints each path.
"""
import argparse
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only; these are small
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402

import valve_summary  # noqa: E402
import xdmf_series  # noqa: E402

MM = 1e3  # metres to millimetres
SOLID_COLOUR = "0.78"


def fail(message):
    sys.exit(f"valve_snapshots.py: {message}")


def number_list(text, option):
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        fail(f"{option} {text!r}: expected numbers separated by commas")


def pair(text, option):
    values = number_list(text, option) if text else None
    if values is not None and len(values) != 2:
        fail(f"{option} {text!r}: expected two numbers A,B (mm)")
    return values


def snapshot_parser(doc):
    """The options both snapshot scripts read: the run, the instants (requested_instants) and
    where the PNGs go; each script adds its own."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir")
    parser.add_argument("--times")
    parser.add_argument("--phases", action="store_true")
    parser.add_argument("-o", "--output")
    return parser


def requested_instants(args):
    """(label, time) of the snapshots to draw."""
    if args.times:
        return [(None, t) for t in number_list(args.times, "--times")]
    try:
        return valve_summary.phase_instants(args.run_dir)
    except valve_summary.SummaryError as error:
        fail(str(error))


def scalar(step, field):
    if field == "velocity":
        u = step.field("velocity", "Node")
        return np.linalg.norm(u[:, :2], axis=1), "velocity magnitude [m/s]"
    return step.field("pressure", "Node"), "pressure [Pa]"


def solid_outline(cells, solid):
    """Edges of the solid region: edges of solid cells that no other solid cell shares."""
    count = {}
    for cell in cells[solid]:
        for a, b in ((cell[0], cell[1]), (cell[1], cell[2]), (cell[2], cell[0])):
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    return [edge for edge, n in count.items() if n == 1]


def figure_size(xy, xlim, ylim):
    """8 inches of plot width and the height the domain's aspect ratio asks, within 2.5 to 8
    inches, plus room for the title and labels."""
    width = (xlim[1] - xlim[0]) if xlim else np.ptp(xy[:, 0])
    height = (ylim[1] - ylim[0]) if ylim else np.ptp(xy[:, 1])
    aspect = height / width if width > 0 else 1.0
    return 10.0, min(max(8.0 * aspect, 2.5), 8.0) + 1.2


def instant_title(case, time, asked, label):
    """'case: t = ... s (phase, nearest output to ... s)': the snapshot's instant, the phase it
    was asked for, and whether the output nearest the asked time is another."""
    notes = [label.replace("_", " ")] if label else []
    if abs(time - asked) > 1e-12:
        notes.append(f"nearest output to {asked:g} s")
    return f"{case}: t = {time:.4f} s" + (f" ({', '.join(notes)})" if notes else "")


def draw(series, step, label, field, limits, view, path):
    xy = series.moved_coordinates(step) * MM
    cells = step.topology()
    values, name = scalar(step, field)
    fig, ax = plt.subplots(figsize=figure_size(xy, view["xlim"], view["ylim"]))
    tri = Triangulation(xy[:, 0], xy[:, 1], cells)
    image = ax.tripcolor(tri, values, shading="gouraud", cmap="viridis", vmin=limits[0], vmax=limits[1])
    if step.has("phase"):
        solid = step.field("phase", "Cell") < 0.5
        # Not antialiased: antialiasing leaves hairline gaps between the cells; the outline
        # drawn over them smooths the region's edge.
        ax.add_collection(PolyCollection(xy[cells[solid]], facecolor=SOLID_COLOUR, edgecolor="none",
                                         antialiased=False, zorder=2))
        edges = solid_outline(cells, solid)
        ax.add_collection(LineCollection([xy[list(e)] for e in edges], colors="k", linewidths=0.7, zorder=3))
    fig.colorbar(image, ax=ax, label=name, fraction=0.046, pad=0.03)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    if view["xlim"]:
        ax.set_xlim(*view["xlim"])
    if view["ylim"]:
        ax.set_ylim(*view["ylim"])
    ax.set_title(instant_title(view["case"], step.time, view["asked"], label))
    fig.tight_layout()
    fig.savefig(path, dpi=view["dpi"])
    plt.close(fig)


def main():
    parser = snapshot_parser(__doc__)
    parser.add_argument("--field", choices=["velocity", "pressure"], default="velocity")
    parser.add_argument("--vmax", type=float)
    parser.add_argument("--xlim")
    parser.add_argument("--ylim")
    parser.add_argument("--dpi", type=int, default=150)
    args = parser.parse_args()
    if args.times and args.phases:
        fail("give --times or --phases, not both")

    try:
        series = xdmf_series.Series(os.path.join(args.run_dir, "fields.xdmf"))
        if series.topology_type != "Triangle":
            fail(f"{series.path}: 2D triangle meshes only (this one has {series.topology_type} cells)")
        chosen = [(label, t, series.nearest(t)) for label, t in requested_instants(args)]
        values = [scalar(step, args.field)[0] for _, _, step in chosen]
        low = 0.0 if args.field == "velocity" else min(float(v.min()) for v in values)
        high = args.vmax if args.vmax is not None else max(float(v.max()) for v in values)
        try:
            summary = valve_summary.read(os.path.join(args.run_dir, "summary.json"))
        except valve_summary.SummaryError:
            summary = {}  # only the case name comes from it here
        view = {"case": valve_summary.case_name(summary, args.run_dir), "xlim": pair(args.xlim, "--xlim"),
                "ylim": pair(args.ylim, "--ylim"), "dpi": args.dpi}
        out = args.output or os.path.join(args.run_dir, "snapshots")
        os.makedirs(out, exist_ok=True)
        for label, asked, step in chosen:
            path = os.path.join(out, f"snapshot_{label + '_' if label else ''}t{step.time:.4f}.png")
            draw(series, step, label, args.field, (low, high), dict(view, asked=asked), path)
            print(f"valve_snapshots.py: wrote {path}")
    except xdmf_series.XdmfError as error:
        fail(str(error))


if __name__ == "__main__":
    main()
