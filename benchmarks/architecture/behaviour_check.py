#!/usr/bin/env python3
"""Behaviour preserved across a refactoring: runs the same cases with two fsilab binaries and
compares them column by column — every history.csv column but the timings, and every
quantity in summary.json — and says what differs.

    benchmarks/architecture/behaviour_check.py BEFORE_BINARY AFTER_BINARY OUT_DIR [--only NAME...]

Writes OUT_DIR/<binary tag>/<run>/ and prints one line per run: identical, or the columns
that differ with their largest relative difference. Exit 1 when any run differs.
"""
import argparse
import csv
import json
import math
import subprocess
import sys
from pathlib import Path

# The issue-18 set: FSI1 level 0 under every strategy, FSI3 level 1 for 0.2 s (unified,
# IQN-ILS), CFD3 level 0 for 0.5 s, CSM3 for 1 s, the added-mass model.
RUNS = {
    # FSI1 as issue 18 ran it: the coarse mesh, marched (the case solves it steady since issue 21).
    **{f"fsi1-{s}": f"turek-hron/fsi1 --level 0 --strategy {s} --set time.steady=false "
                    "--set geometry.parameters.h=0.04 --set geometry.parameters.h_body=0.008"
       for s in ["unified", "explicit", "constant", "aitken", "iqn-ils", "anderson"]},
    "fsi3-unified": "turek-hron/fsi3 --level 1 --strategy unified --end 0.2",
    "fsi3-iqn-ils": "turek-hron/fsi3 --level 1 --strategy iqn-ils --end 0.2",
    "cfd3": "turek-hron/cfd3 --level 0 --end 0.5",
    "csm3": "turek-hron/csm3 --end 1",
    "added-mass-model": "added-mass/model",
}


def timing(column):
    return "seconds" in column or column.startswith("wall")


def run(binary, tag, name, args, out):
    directory = out / tag / name
    log = out / tag / f"{name}.log"
    directory.parent.mkdir(parents=True, exist_ok=True)
    command = f"{binary} run {args} --set output.fields=false -o {directory}"
    with open(log, "w") as f:
        rc = subprocess.call(command, shell=True, stdout=f, stderr=subprocess.STDOUT)
    return directory, rc


def history(directory):
    path = directory / "history.csv"
    if not path.exists():
        return {}
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {c: [r[k] for r in body] for k, c in enumerate(header) if not timing(c)}


def flatten(prefix, value, out):
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(f"{prefix}.{k}", v, out)
    elif not isinstance(value, str) or prefix.endswith("status"):
        out[prefix] = value


def quantities(directory):
    path = directory / "summary.json"
    if not path.exists():
        return {}
    s = json.load(open(path))
    out = {"status": s.get("status")}
    flatten("quantities", s.get("quantities", {}), out)
    return out


def relative(a, b):
    try:
        x, y = float(a), float(b)
    except (TypeError, ValueError):
        return math.inf
    if x == y:
        return 0.0
    return abs(x - y) / max(abs(x), abs(y), 1e-300)


def compare(before, after):
    differences = []
    hb, ha = history(before), history(after)
    for column in sorted(set(hb) | set(ha)):
        if hb.get(column) != ha.get(column):
            a, b = hb.get(column, []), ha.get(column, [])
            worst = max((relative(x, y) for x, y in zip(a, b)), default=math.inf)
            if len(a) != len(b):
                worst = math.inf
            differences.append(f"history {column} ({worst:.1e})")
    qb, qa = quantities(before), quantities(after)
    for key in sorted(set(qb) | set(qa)):
        if qb.get(key) != qa.get(key):
            differences.append(f"{key}: {qb.get(key)} -> {qa.get(key)}")
    return differences


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("out", type=Path)
    parser.add_argument("--only", nargs="*", default=None, help="run names (default: all)")
    parser.add_argument("--reuse-before", action="store_true", help="keep existing runs of the first binary")
    parser.add_argument("--before-only", action="store_true", help="only run the first binary (to reuse later)")
    a = parser.parse_args()
    names = a.only or list(RUNS)
    failed = False
    for name in names:
        before_dir = a.out / "before" / name
        if not (a.reuse_before and (before_dir / "summary.json").exists()):
            run(a.before, "before", name, RUNS[name], a.out)
        if a.before_only:
            continue
        after_dir, _ = run(a.after, "after", name, RUNS[name], a.out)
        differences = compare(before_dir, after_dir)
        failed = failed or bool(differences)
        status = quantities(after_dir).get("status")
        print(f"{name} ({status}): " + ("identical" if not differences else "; ".join(differences)), flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
