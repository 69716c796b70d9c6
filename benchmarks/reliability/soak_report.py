#!/usr/bin/env python3
"""The soak's record (soak_fsi3.sh), one table per strategy, one row per 2 s segment: the
fluid mesh's minimum quality over the segment, the flag's swing over the segment's last second
(half the range of uy_A, and the drag's mean over it: a growing or decaying swing of a settled
flutter is energy the scheme adds or takes), the stress-state drift (unified: the largest
|F - F(geometry)| over the solid cells at the segment's end), the iterations and the CPU
seconds. A segment not yet finished shows the rows written so far. With --chart PNG it also
draws uy_A and the fluid mesh's minimum quality against time, one colour per strategy: a swing
that holds its envelope over 20 s is the picture of a scheme that neither adds nor takes energy.

    /usr/bin/python3 benchmarks/reliability/soak_report.py [DIR] [--chart PNG]
"""
import csv
import json
import os
import sys


def history(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) if v not in ("", None) else None for k, v in r.items()} for r in rows]


def segment_row(rows, start, end, summary):
    seg = [r for r in rows if start < r["time"] <= end + 1e-9]
    if not seg:
        return None
    last_second = [r for r in seg if r["time"] > seg[-1]["time"] - 1.0]
    uy = [r["uy_A"] for r in last_second]
    drag = [r["drag"] for r in last_second]
    q = summary.get("quantities", {}) if summary else {}
    drift = q.get("stress_state_drift", {}).get("value")
    iterations = q.get("nonlinear_iterations", q.get("coupling_iterations", {})).get("mean")
    cpu = summary["cost"]["cpu_seconds"] if summary else None
    return {
        "t": seg[-1]["time"],
        "min_quality": min(r["min_quality"] for r in seg),
        "uy_swing": (max(uy) - min(uy)) / 2,
        "drag_mean": sum(drag) / len(drag),
        "drift": drift,
        "iterations": iterations,
        "cpu": cpu,
        "status": summary["status"] if summary else "running",
    }


def fmt(v, spec):
    return "–" if v is None else format(v, spec)


def soak_runs(directory):
    """Each strategy's run under `directory` that has a history: (name, folder, history rows)."""
    runs = []
    for name in sorted(os.listdir(directory)):
        run = os.path.join(directory, name)
        if os.path.isfile(os.path.join(run, "history.csv")):
            runs.append((name, run, history(os.path.join(run, "history.csv"))))
    return runs


def report(runs):
    out = []
    for name, run, rows in runs:
        out.append(f"\n{name}: t = {rows[-1]['time']:.3f} s reached, {len(rows)} steps\n")
        out.append("| segment end | min quality | uy_A swing (last 1 s) | drag mean | stress-state drift |"
                   " iterations/step (run so far) | CPU s (run so far) | status |")
        out.append("|---:|---:|---:|---:|---:|---:|---:|---|")
        for end in range(2, 21, 2):
            path = os.path.join(run, f"summary-t{end}.json")
            summary = json.load(open(path)) if os.path.exists(path) else None
            r = segment_row(rows, end - 2, end, summary)
            if r is None:
                break
            out.append(f"| {r['t']:.3f} | {r['min_quality']:.4f} | {r['uy_swing']:.5e} | {r['drag_mean']:.3f} |"
                       f" {fmt(r['drift'], '.2e')} | {fmt(r['iterations'], '.2f')} | {fmt(r['cpu'], '.0f')} |"
                       f" {r['status']} |")
    return "\n".join(out) + "\n"


def chart(runs, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_u, ax_q) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True, height_ratios=[3, 1])
    for name, _, rows in runs:
        t = [r["time"] for r in rows]
        label = name.replace("fsi3-l1-", "")
        ax_u.plot(t, [r["uy_A"] * 1e3 for r in rows], lw=0.4, label=label)
        ax_q.plot(t, [r["min_quality"] for r in rows], lw=0.8, label=label)
    ax_u.set_ylabel("uy_A [mm]")
    ax_u.set_title("FSI3 level 1 soak")
    ax_u.legend(loc="lower left")
    ax_q.set_ylabel("min quality")
    ax_q.set_xlabel("time [s]")
    for ax in (ax_u, ax_q):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"soak_report.py: wrote {png}")


if __name__ == "__main__":
    args = sys.argv[1:]
    png = None
    if "--chart" in args:
        at = args.index("--chart")
        png = args[at + 1]
        del args[at:at + 2]
    runs = soak_runs(args[0] if args else "out/soak")
    print(report(runs))
    if png:
        chart(runs, png)
