#!/usr/bin/python3
"""The bileaflet mechanical valve's two models side by side (issue 19 D): model (a), the
stiff elastic plates of the unified continuum, and model (b), the rigid hinged leaflets of the
partitioned driver, from their run directories (history.csv, summary.json).

Prints, over the time both runs cover: the largest difference of each leaflet's angle (and
when), each model's lock and release events (the ends of the steps where its lock column
changes, the same ruler for both), and its cost (wall and CPU seconds per simulated
second, nonlinear and coupling iterations per step). Draws both angle histories, one panel per
leaflet, to PNG.

Usage: bmhv_models.py RUN_A RUN_B [-o PNG] [--leaflets leaflet_1,leaflet_2] [--title TEXT]
(2D or 3D: the columns are the same; benchmarks/cases/valves/bmhv-3d.yaml uses it too.)
"""
import argparse
import bisect
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_run(directory):
    with open(os.path.join(directory, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{directory}/history.csv: no steps")
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    return rows, summary


def column(rows, name):
    if name not in rows[0]:
        sys.exit(f"history.csv has no column {name}")
    return [float(r[name]) for r in rows]


def interpolate(t, y, s):
    """y(t) at s, linear between the steps (s inside [t[0], t[-1]])."""
    i = min(max(bisect.bisect_left(t, s), 1), len(t) - 1)
    w = (s - t[i - 1]) / (t[i] - t[i - 1])
    return (1 - w) * y[i - 1] + w * y[i]


def history_events(rows, leaflet):
    """Lock and release events from the <leaflet>_lock column (a run that stopped early has
    none in summary.json): each change of the lock state, at the end of its step."""
    events, before = [], None
    for r in rows:
        lock = int(float(r[leaflet + "_lock"]))
        if before is not None and lock != before:
            stop = {-1: "closed", 1: "open"}[lock if lock != 0 else before]
            events.append({"time": float(r["time"]), "stop": stop, "event": "lock" if lock != 0 else "release"})
        before = lock
    return events


def cost(rows, summary):
    t_end = float(rows[-1]["time"])
    steps = len(rows)
    c = summary.get("cost", {})
    mean = lambda key: sum(float(r[key] or 0) for r in rows) / steps if key in rows[0] else float("nan")
    return {"status": summary.get("status"), "steps": steps, "t_end": t_end,
            "wall_per_s": c.get("wall_seconds", float("nan")) / t_end,
            "cpu_per_s": c.get("cpu_seconds", float("nan")) / t_end,
            "wall_per_step": c.get("wall_seconds", float("nan")) / steps,
            "cpu_per_step": c.get("cpu_seconds", float("nan")) / steps,
            "nonlinear_per_step": mean("nonlinear_iterations"), "coupling_per_step": mean("coupling_iterations")}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_a")
    parser.add_argument("run_b")
    parser.add_argument("-o", "--output")
    parser.add_argument("--leaflets", default="leaflet_1,leaflet_2")
    parser.add_argument("--title", default="", help="the chart's title")
    args = parser.parse_args()
    runs = {"a": read_run(args.run_a), "b": read_run(args.run_b)}
    leaflets = args.leaflets.split(",")
    ta, tb = (column(runs[m][0], "time") for m in "ab")
    t_common = [s for s in ta if s <= tb[-1]]
    fig, axes = plt.subplots(len(leaflets), 1, sharex=True, figsize=(8, 3 * len(leaflets)), squeeze=False)
    for ax, leaflet in zip(axes[:, 0], leaflets):
        ya, yb = column(runs["a"][0], leaflet + "_angle"), column(runs["b"][0], leaflet + "_angle")
        diffs = [(abs(interpolate(ta, ya, s) - interpolate(tb, yb, s)), s) for s in t_common if s >= tb[0]]
        d, when = max(diffs) if diffs else (float("nan"), float("nan"))
        print(f"{leaflet}: largest angle difference {d:.3f} deg at t = {when:.4f} s (over t <= {t_common[-1]:.4f} s)")
        ax.plot(ta, ya, label="(a) stiff elastic, unified")
        ax.plot(tb, yb, "--", label="(b) rigid, partitioned")
        ax.set_ylabel(f"{leaflet} angle [deg]")
        ax.legend(loc="best")
    axes[-1, 0].set_xlabel("t [s]")
    if args.title:
        fig.suptitle(args.title)
    for m in "ab":
        rows, summary = runs[m]
        for leaflet in leaflets:
            text = ", ".join(f"{e['event']} {e['stop']} {e['time']:.4f}" for e in history_events(rows, leaflet))
            print(f"({m}) {leaflet} events (step ends): {text}")
        c = cost(rows, summary)
        print(f"({m}) {c['status']}, {c['steps']} steps to t = {c['t_end']:.4f} s: {c['wall_per_s']:.0f} wall s and "
              f"{c['cpu_per_s']:.0f} CPU s per simulated s ({c['wall_per_step']:.1f} wall s, "
              f"{c['cpu_per_step']:.1f} CPU s per step); {c['nonlinear_per_step']:.2f} nonlinear and "
              f"{c['coupling_per_step']:.2f} coupling iterations per step")
    output = args.output or os.path.join(os.path.dirname(os.path.abspath(args.run_a)), "bmhv_models.png")
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(f"chart: {output}")


if __name__ == "__main__":
    main()
