#!/usr/bin/python3
"""Cost growth: CPU seconds per time step against the number of dofs, one line per strategy,
on log-log axes, with the exponent p of a least-squares fit cost ~ dofs^p in the legend. A
direct solve's p sits well above 1 (the factorization's fill), a scalable iterative solve's
near 1; a coupling scheme multiplies the fluid's and the solid's cost by its iterations, so
its line lies above the monolithic one by that factor if the exponents agree.

Usage: cost_growth.py TABLE_CSV [-o OUT.png]

TABLE_CSV is a `fsilab compare` table (table.csv): the rows' strategy, dofs, steps and
cpu_seconds are read; runs that did not complete are left out. The fitted exponents go to
stdout as a markdown table.
"""
import argparse
import math
import os
import sys
from collections import defaultdict

sys.dont_write_bytecode = True  # the source tree may be read-only
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import table  # noqa: E402


def exponent(points):
    """The least-squares slope of log(cost) against log(dofs)."""
    xs = [math.log(d) for d, _ in points]
    ys = [math.log(c) for _, c in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def curves(rows):
    by_strategy = defaultdict(list)
    for r in rows:
        if r.get("status") != "completed":
            continue
        dofs, steps, cpu = (table.number(r.get(k)) for k in ("dofs", "steps", "cpu_seconds"))
        if dofs and steps and cpu:
            by_strategy[r["strategy"]].append((dofs, cpu / steps))
    return {s: sorted(p) for s, p in by_strategy.items() if len({d for d, _ in p}) >= 2}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table_csv")
    parser.add_argument("-o", "--output", help="the PNG (default: cost_growth.png beside the table)")
    args = parser.parse_args(argv)
    try:
        rows = table.read(args.table_csv)
    except OSError as error:
        print(f"cost_growth.py: {args.table_csv}: {error}", file=sys.stderr)
        return 1
    lines = curves(rows)
    if not lines:
        print(f"cost_growth.py: {args.table_csv}: no strategy has completed runs on two or more meshes",
              file=sys.stderr)
        return 1
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    print("| strategy | dofs | CPU s per step | exponent p |")
    print("|---|---|---|---:|")
    for strategy in table.strategy_order(lines):
        points = lines[strategy]
        p = exponent(points)
        ax.loglog([d for d, _ in points], [c for _, c in points], "o-", label=f"{strategy} (p = {p:.2f})")
        print(f"| {strategy} | {' / '.join(f'{d:.0f}' for d, _ in points)} | "
              f"{' / '.join(f'{c:.3g}' for _, c in points)} | {p:.2f} |")
    ax.set_xlabel("dofs")
    ax.set_ylabel("CPU seconds per time step")
    ax.set_title("cost growth: cost per step ~ dofs^p")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    output = args.output or os.path.join(os.path.dirname(os.path.abspath(args.table_csv)), "cost_growth.png")
    fig.tight_layout()
    fig.savefig(output, dpi=130)
    print(f"cost_growth.py: wrote {output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
