#!/usr/bin/python3
"""Keeps a sweep's runs in the repository, so that RESULTS.md can be regenerated from them.

Usage: record.py SWEEP_DIR NAME

Copies SWEEP_DIR/runs/<hash>/{summary.json, request.json, history.csv} (the output of
`fsilab compare`) into benchmarks/recorded/NAME/runs/<hash>/, adding to what is there. A
history longer than MAX_ROWS rows is thinned to every k-th row (the first and last kept): the
charts draw from it, the statistics in summary.json come from the full run.
"""
import os
import shutil
import sys

MAX_ROWS = 2000
HERE = os.path.dirname(os.path.abspath(__file__))


def thin_copy(source, target):
    with open(source) as f:
        lines = f.readlines()
    header, rows = lines[:1], lines[1:]
    if len(rows) > MAX_ROWS:
        step = -(-len(rows) // MAX_ROWS)
        rows = rows[::step] + ([rows[-1]] if (len(rows) - 1) % step else [])
    with open(target, "w") as f:
        f.writelines(header + rows)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[2])
    source, name = sys.argv[1], sys.argv[2]
    runs = os.path.join(source, "runs")
    if not os.path.isdir(runs):
        sys.exit(f"record.py: {runs}: no such directory (expected the output of fsilab compare)")
    kept = 0
    for run in sorted(os.listdir(runs)):
        summary = os.path.join(runs, run, "summary.json")
        if not os.path.isfile(summary):
            continue
        target = os.path.join(HERE, "recorded", name, "runs", run)
        os.makedirs(target, exist_ok=True)
        for file in ("summary.json", "request.json"):
            if os.path.isfile(os.path.join(runs, run, file)):
                shutil.copyfile(os.path.join(runs, run, file), os.path.join(target, file))
        history = os.path.join(runs, run, "history.csv")
        if os.path.isfile(history):
            thin_copy(history, os.path.join(target, "history.csv"))
        kept += 1
    print(f"record.py: kept {kept} runs in {os.path.join(HERE, 'recorded', name)}")


if __name__ == "__main__":
    main()
