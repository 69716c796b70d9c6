#!/usr/bin/python3
"""The native valve's mesh study: the time of contact and the four phases' durations of runs
of one case on several meshes, as a markdown table (stdout), with the spread of each row over
the meshes (max - min, and that as a fraction of the mean) — the paper's three meshes put
their contact at 0.440 / 0.442 / 0.434 s, a spread of 1.8 %.

Usage: mesh_study.py RUN_DIR ... (coarsest first)

Each RUN_DIR holds a run's summary.json (its mesh size and valve_phases, valve_summary.py).
"""
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "charts"))
import valve_summary  # noqa: E402


def row(label, values, unit_scale=1.0, digits=4):
    cells = [f"{v * unit_scale:.{digits}f}" if v is not None else "–" for v in values]
    known = [v for v in values if v is not None]
    if len(known) >= 2:
        spread = max(known) - min(known)
        mean = sum(known) / len(known)
        cells += [f"{spread * unit_scale:.{digits}f}", f"{100 * spread / mean:.1f} %" if mean else "–"]
    else:
        cells += ["–", "–"]
    return f"| {label} | " + " | ".join(cells) + " |"


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    runs = []
    for directory in argv:
        try:
            summary = valve_summary.read(os.path.join(directory, "summary.json"))
        except valve_summary.SummaryError as error:
            print(f"mesh_study.py: {error}", file=sys.stderr)
            return 1
        record = valve_summary.find_phases(summary)
        if record is None:
            print(f"mesh_study.py: {directory}/summary.json has no valve phases", file=sys.stderr)
            return 1
        runs.append((summary.get("mesh") or {}, record))
    header = " | ".join(f"{m.get('cells', '?')} cells" for m, _ in runs)
    print(f"| | {header} | spread | spread / mean |")
    print("|---|" + "---:|" * (len(runs) + 2))
    print(row("contact [s]", [r.get("contact_time") for _, r in runs], digits=3))
    for name in valve_summary.PHASES:
        durations = [r["phases"][name].get("duration") for _, r in runs]
        print(row(f"{valve_summary.LABELS[name]} [ms]", durations, 1e3, 1))
    print(row("largest opening [mm]", [r.get("max_area") for _, r in runs], 1e3, 2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
