#!/usr/bin/env python3
"""Two runs' history.csv compared row by row, every column but the timings (as the restart
tests do): the first row that differs and, per column, the largest relative difference (of the
column's largest magnitude). Exit 0 when they are equal bitwise, 1 otherwise.

    /usr/bin/python3 benchmarks/reliability/compare_histories.py A/history.csv B/history.csv
"""
import csv
import sys


def read(path):
    with open(path) as f:
        return list(csv.reader(f))


def untimed(header):
    return [i for i, name in enumerate(header) if "seconds" not in name and "wall" not in name]


def main(a_path, b_path):
    a, b = read(a_path), read(b_path)
    if a[0] != b[0]:
        print(f"the headers differ:\n  {a[0]}\n  {b[0]}")
        return 1
    keep = untimed(a[0])
    print(f"{a_path}: {len(a) - 1} rows, {b_path}: {len(b) - 1} rows")
    first = None
    worst = {}
    for row, (ra, rb) in enumerate(zip(a[1:], b[1:]), start=1):
        if first is None and [ra[i] for i in keep] != [rb[i] for i in keep]:
            first = row
        for i in keep:
            if ra[i] != rb[i]:
                x, y = float(ra[i]), float(rb[i])
                worst[a[0][i]] = max(worst.get(a[0][i], 0.0), abs(x - y))
    if first is None and len(a) == len(b):
        print("bitwise equal in every column but the timings")
        return 0
    print(f"first differing row: {first} (step {a[first][0]}, t = {a[first][1]})" if first else "rows differ in number")
    for name, d in sorted(worst.items()):
        i = a[0].index(name)
        scale = max(abs(float(r[i])) for r in a[1:] if r[i] != "") or 1.0
        print(f"  {name}: largest difference {d:.3e} ({d / scale:.2e} of its largest magnitude {scale:.4e})")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
