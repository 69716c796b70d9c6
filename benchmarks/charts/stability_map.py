#!/usr/bin/python3
"""Stability map: for each strategy (rows) and each value of a swept parameter (columns: the
density ratio, the time step, ...), whether the runs converged and in how many iterations per
step, or diverged. Drawn from a sweep's table.csv; the explicit scheme's failure region at
density ratio ~ 1 is the picture this is for.

Usage: stability_map.py TABLE.csv [--x COLUMN] [--y COLUMN] [-o FILE.png]

With --y as well (e.g. --x density_ratio --y dt) it draws one panel per strategy over both
parameters: the explicit scheme's failure region as an area, not a column.

COLUMN is a table column (dt, density_ratio, level) or a --set key of the runs' variant
(solid.rho); default: density_ratio where the table has it, else dt. When several runs fall in
one cell (other levels, other variants), the cell shows the worst: diverged, else failed, else
the most iterations per step.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

sys.dont_write_bytecode = True  # the source tree may be read-only; these are small
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import table  # noqa: E402

SEVERITY = {"completed": 0, "failed": 1, "diverged": 2}


def iterations_per_step(row):
    """Coupling iterations for a partitioned scheme, nonlinear ones for the monolithic solver."""
    coupling = table.number(row.get("coupling_per_step"))
    if coupling:
        return coupling
    return table.number(row.get("nonlinear_per_step"))


def worst_by(rows, parameters):
    """{(strategy, *values of parameters): (status, iterations per step)}, the worst run of
    each cell; rows without every parameter are left out."""
    worst = {}
    for row in rows:
        values = tuple(table.column_or_setting(row, p) for p in parameters)
        if any(v is None for v in values) or not row.get("strategy"):
            continue
        status = row.get("status") or "failed"
        entry = (status, iterations_per_step(row))
        key = (row["strategy"],) + values
        old = worst.get(key)
        rank = (SEVERITY.get(status, 1), entry[1] or 0)
        if old is None or rank > (SEVERITY.get(old[0], 1), old[1] or 0):
            worst[key] = entry
    return worst


def cells(rows, x):
    """{(strategy, x value): (status, iterations per step)}, the worst run of each cell."""
    return worst_by(rows, [x])


def default_axis(rows):
    has_ratio = any(table.column_or_setting(r, "density_ratio") is not None for r in rows)
    return "density_ratio" if has_ratio else "dt"


def draw(rows, x, path):
    """Writes the map to path; returns False (writing nothing) if no run has a value of x."""
    worst = cells(rows, x)
    if not worst:
        return False
    strategies = table.strategy_order({s for s, _ in worst})
    values = sorted({v for _, v in worst}, key=lambda v: (isinstance(v, str), v))
    iterations = [i for _, i in worst.values() if i]
    top = max(iterations) if iterations else 1.0
    colours = plt.get_cmap("YlGn")

    fig, ax = plt.subplots(figsize=(1.2 * len(values) + 2.5, 0.6 * len(strategies) + 1.6))
    for (strategy, value), (status, its) in worst.items():
        i, j = values.index(value), strategies.index(strategy)
        colour, text = cell_style(status, its, top, colours)
        ax.add_patch(Rectangle((i, j), 1, 1, facecolor=colour, edgecolor="white"))
        ax.text(i + 0.5, j + 0.5, text, ha="center", va="center", fontsize=8)
    ax.set_xlim(0, len(values))
    ax.set_ylim(0, len(strategies))
    ax.set_xticks([i + 0.5 for i in range(len(values))])
    ax.set_xticklabels([tick_text(v) for v in values])
    ax.set_yticks([j + 0.5 for j in range(len(strategies))])
    ax.set_yticklabels(strategies)
    ax.set_xlabel(x)
    ax.set_title("Stability: iterations per step, or where it diverged")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def cell_style(status, its, top, colours):
    if status == "completed":
        return colours(0.25 + 0.6 * (its or 0) / top), ("%.1f" % its if its else "ok")
    if status == "diverged":
        return "#d62728", "div."
    return "0.7", "failed"


def tick_text(v):
    return "%g" % v if isinstance(v, float) else str(v)


def draw_grid(rows, x, y, path):
    """One panel per strategy over (x, y); returns False when no run has both values."""
    worst = worst_by(rows, [x, y])
    if not worst:
        return False
    strategies = table.strategy_order({s for s, _, _ in worst})
    xs = sorted({v for _, v, _ in worst}, key=lambda v: (isinstance(v, str), v))
    ys = sorted({v for _, _, v in worst}, key=lambda v: (isinstance(v, str), v))
    iterations = [i for _, i in worst.values() if i]
    top = max(iterations) if iterations else 1.0
    colours = plt.get_cmap("YlGn")
    columns = min(3, len(strategies))
    lines = (len(strategies) + columns - 1) // columns
    fig, axes = plt.subplots(lines, columns, squeeze=False,
                             figsize=(columns * (0.55 * len(xs) + 1.4), lines * (0.4 * len(ys) + 1.3)))
    for n, strategy in enumerate(strategies):
        ax = axes[n // columns][n % columns]
        for (s, xv, yv), (status, its) in worst.items():
            if s != strategy:
                continue
            colour, text = cell_style(status, its, top, colours)
            i, j = xs.index(xv), ys.index(yv)
            ax.add_patch(Rectangle((i, j), 1, 1, facecolor=colour, edgecolor="white"))
            ax.text(i + 0.5, j + 0.5, text, ha="center", va="center", fontsize=6)
        ax.set_xlim(0, len(xs))
        ax.set_ylim(0, len(ys))
        ax.set_xticks([i + 0.5 for i in range(len(xs))])
        ax.set_xticklabels([tick_text(v) for v in xs], fontsize=7, rotation=45)
        ax.set_yticks([j + 0.5 for j in range(len(ys))])
        ax.set_yticklabels([tick_text(v) for v in ys], fontsize=7)
        ax.set_title(strategy, fontsize=9)
        ax.set_xlabel(x, fontsize=8)
        ax.set_ylabel(y, fontsize=8)
    for n in range(len(strategies), lines * columns):
        axes[n // columns][n % columns].axis("off")
    fig.suptitle("Stability: iterations per step, or where it diverged", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("table", help="table.csv of a sweep (fsilab compare)")
    parser.add_argument("--x", help="the swept parameter: a column or a --set key")
    parser.add_argument("--y", help="a second swept parameter: one panel per strategy")
    parser.add_argument("-o", "--output",
                        help="PNG to write (default: stability_<x>.png beside the table)")
    args = parser.parse_args()
    try:
        rows = table.read(args.table)
    except OSError as error:
        sys.exit(f"stability_map.py: {error}")
    x = args.x or default_axis(rows)
    name = f"stability_{x}_{args.y}.png" if args.y else f"stability_{x}.png"
    path = args.output or os.path.join(os.path.dirname(args.table), name)
    drawn = draw_grid(rows, x, args.y, path) if args.y else draw(rows, x, path)
    if not drawn:
        sys.exit(f"stability_map.py: no run in {args.table} has a value of '{x}'")
    print(f"stability_map.py: wrote {path}")


if __name__ == "__main__":
    main()
