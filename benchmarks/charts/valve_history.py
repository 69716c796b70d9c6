#!/usr/bin/python3
"""The chart of a valve run over time, from its history.csv (one row per step) and
summary.json: opening area, flow rate and transvalvular pressure drop, and the leaflet
angles and angular velocities where the run logged them (the mechanical valve), one panel
each on a shared time axis. The valve's phases (summary.json, core/valve_phases.cpp) are
shaded on every panel, the contact time and the reopening marked by vertical lines, and the
contacts of later cycles (the summary's contact events) too.

Usage: valve_history.py RUN_DIR [-o PNG] [--area COL] [--flow COL] [--pressure-drop COL]
                        [--angles REGEX] [--contact COL]

The three columns default to opening_area, flow_rate and pressure_drop and must be there;
angle panels take every column matching --angles (default ^(leaflet_)?angle), angular
velocities those matching angular_velocity. Without phases in summary.json the chart has no
shading; the contact time then comes from the --contact column (default contact: its
first nonzero row), if there is one. Writes PNG (default RUN_DIR/valve_history.png).
"""
import argparse
import csv
import math
import os
import re
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only; these are small
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import valve_summary  # noqa: E402

PHASE_COLOURS = {"rapid_opening": "tab:green", "quasi_steady": "tab:blue",
                 "slow_closing": "tab:orange", "rapid_closing": "tab:red"}
LABELS = {"opening_area": "opening area\n[m (2D: open length), m² (3D)]",
          "flow_rate": "flow rate\n[m²/s (2D, per unit depth), m³/s (3D)]",
          "pressure_drop": "pressure drop\n[Pa]"}


def fail(message):
    sys.exit(f"valve_history.py: {message}")


def read_history(path):
    """Columns of history.csv as float lists (non-numbers as NaN)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except FileNotFoundError:
        fail(f"{path} does not exist (RUN_DIR must be a run's output directory)")
    except OSError as error:
        fail(f"{path}: {error}")
    if not rows:
        fail(f"{path} has no rows")
    columns = {}
    for name in rows[0].keys():
        values = []
        for r in rows:
            try:
                values.append(float(r[name]))
            except (TypeError, ValueError):
                values.append(math.nan)
        columns[name] = values
    return columns


def require(columns, name, option, path):
    if name not in columns:
        fail(f"{path} has no column '{name}' (columns: {', '.join(columns)}); name the column with {option}")
    return columns[name]


def read_summary(directory):
    """summary.json and its phases record (None, with a note, where there is none)."""
    path = os.path.join(directory, "summary.json")
    try:
        summary = valve_summary.read(path)
    except valve_summary.SummaryError as error:
        print(f"valve_history.py: {error}: no phases shaded")
        return {}, None
    record = valve_summary.find_phases(summary)
    if record is None:
        print(f"valve_history.py: {path} has no valve phases: no phases shaded")
    return summary, record


def contact_from_history(columns, name, time):
    for t, flag in zip(time, columns.get(name, [])):
        if flag > 0.5:
            return t
    return None


def later_contacts(summary, contact):
    """The contacts of later cycles: the contact's "closed" events after the first."""
    if contact is None:
        return []
    quantities = summary.get("quantities", {}) if isinstance(summary, dict) else {}
    events = quantities.get("valve_contact", {}).get("events", []) if isinstance(quantities, dict) else []
    return [e["time"] for e in events if isinstance(e, dict) and e.get("event") == "closed" and e.get("time", 0) > contact]


def mark_phases(ax, record, end_time, contact, label, later=()):
    if record is not None:
        for name in valve_summary.PHASES:
            phase = record["phases"][name]
            if phase.get("start") is None:
                continue
            complete = phase.get("end") is not None
            stop = phase["end"] if complete else end_time
            text = valve_summary.LABELS[name] + ("" if complete else " (unfinished)")
            ax.axvspan(phase["start"], stop, color=PHASE_COLOURS[name], alpha=0.15 if complete else 0.07,
                       hatch=None if complete else "//", lw=0, label=text if label else None)
        if record.get("reopening_time") is not None:
            ax.axvline(record["reopening_time"], color="k", ls=":", lw=1,
                       label=f"reopening {record['reopening_time']:.4f} s" if label else None)
    if contact is not None:
        ax.axvline(contact, color="k", ls="--", lw=1, label=f"contact {contact:.4f} s" if label else None)
    for i, t in enumerate(later):
        ax.axvline(t, color="0.4", ls="--", lw=1,
                   label=f"contact, cycle {i + 2}: {t:.4f} s" if label else None)


def panels(columns, args, path):
    """(column, label) of every panel, in order."""
    chosen = []
    for name, option in ((args.area, "--area"), (args.flow, "--flow"), (args.pressure_drop, "--pressure-drop")):
        require(columns, name, option, path)
        chosen.append((name, LABELS.get(name, name)))
    angles = re.compile(args.angles)
    chosen += [(c, c.replace("_", " ") + "\n[deg]") for c in columns if angles.search(c)]
    chosen += [(c, c.replace("_", " ") + "\n[rad/s]") for c in columns if "angular_velocity" in c]
    return chosen


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir")
    parser.add_argument("-o", "--output")
    parser.add_argument("--area", default="opening_area")
    parser.add_argument("--flow", default="flow_rate")
    parser.add_argument("--pressure-drop", default="pressure_drop")
    parser.add_argument("--angles", default=r"^(leaflet_)?angle")
    parser.add_argument("--contact", default="contact")
    args = parser.parse_args()
    try:
        re.compile(args.angles)
    except re.error as error:
        fail(f"--angles {args.angles!r} is not a regular expression: {error}")

    path = os.path.join(args.run_dir, "history.csv")
    columns = read_history(path)
    time = require(columns, "time", "(the time loop always writes it)", path)
    chosen = panels(columns, args, path)
    summary, record = read_summary(args.run_dir)
    contact = record.get("contact_time") if record else contact_from_history(columns, args.contact, time)

    fig, axes = plt.subplots(len(chosen), 1, sharex=True, figsize=(9, 2.2 * len(chosen) + 0.8), squeeze=False)
    for i, (ax, (name, label)) in enumerate(zip(axes[:, 0], chosen)):
        mark_phases(ax, record, time[-1], contact, label=i == 0, later=later_contacts(summary, contact))
        ax.plot(time, columns[name], color="k", lw=1.2)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.3)
    if axes[0, 0].get_legend_handles_labels()[0]:
        axes[0, 0].legend(fontsize=7, loc="best", ncol=2)  # over the least of the curves
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].set_title(valve_summary.case_name(summary, args.run_dir))
    fig.tight_layout()
    out = args.output or os.path.join(args.run_dir, "valve_history.png")
    fig.savefig(out, dpi=150)
    print(f"valve_history.py: wrote {out}")


if __name__ == "__main__":
    main()
