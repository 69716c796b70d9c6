"""Accuracy against cost: for each quantity's relative error, |error| against CPU seconds,
one curve per strategy (and variant) over mesh levels / time steps, the Pareto front marked.

The front is the set of runs that no other run beats on both axes: for any accuracy, the
cheapest way there. A strategy's curve that lies on it is the one to use at that accuracy.
Errors within 1 % of each other count as the same accuracy: strategies that converge to one
discrete state differ in the error's third or fourth digit by their coupling tolerance, and
that should not put a run costing four times as much on the front.
"""
import math
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import table  # noqa: E402


SAME_ACCURACY = 0.01  # relative difference of two errors below which neither is more accurate


def pareto_front(points):
    """Points (cost, error) that no other point beats in both, by rising cost."""
    front, best = [], math.inf
    for cost, error in sorted(points):
        if error < best * (1.0 - SAME_ACCURACY):
            front.append((cost, error))
            best = error
    return front


def error_columns(rows):
    """The .rel_error columns with something to draw: a positive error of a completed run."""
    columns = set()
    for row in rows:
        for column, value in row.items():
            if column.endswith(".rel_error") and table.number(value) and value != 0:
                columns.add(column)
    return sorted(columns)


def at_least_a_decade(values):
    """Log-axis limits around values, a decade wide at least: the axis would otherwise zoom in
    on a spread of 0.01 % (two strategies that agree) until it looks like a factor of two."""
    lo, hi = min(values), max(values)
    if hi / lo >= 10:
        return None
    middle = math.sqrt(lo * hi)
    return middle / 10 ** 0.6, middle * 10 ** 0.6


def draw(rows, path):
    """Writes the chart to path; returns False (writing nothing) if no run has an error."""
    # A diverged or failed run has no accuracy to speak of; the stability map shows those.
    rows = [r for r in rows
            if r.get("status") == "completed" and table.number(r.get("cpu_seconds"))]
    columns = error_columns(rows)
    if not columns:
        return False
    several_cases = len({r.get("case") for r in rows}) > 1
    ncols = min(3, len(columns))
    nrows = math.ceil(len(columns) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.8 * ncols, 3.8 * nrows), squeeze=False)
    for ax, column in zip(axes.flat, columns):
        curves = defaultdict(list)
        for r in rows:
            error = table.number(r.get(column))
            if error:
                label = table.curve_label(r, several_cases)
                curves[label].append((r["cpu_seconds"], abs(error), r))
        for label in sorted(curves):
            points = sorted(curves[label], key=lambda p: p[0])
            ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=label)
            for cost, error, r in points:
                ax.annotate(table.point_label(r), (cost, error), textcoords="offset points",
                            xytext=(4, 4), fontsize=7)
        front = pareto_front([(p[0], p[1]) for pts in curves.values() for p in pts])
        ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=0.8,
                drawstyle="steps-post")
        ax.scatter([p[0] for p in front], [p[1] for p in front], s=110, facecolors="none",
                   edgecolors="k", label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        points = [p for pts in curves.values() for p in pts]
        for limits, values in ((ax.set_xlim, [p[0] for p in points if p[0] > 0]),
                               (ax.set_ylim, [p[1] for p in points])):
            wide = at_least_a_decade(values) if values else None
            if wide:
                limits(*wide)
        ax.set_title(column[: -len(".rel_error")].replace(".value", ""))
        ax.set_xlabel("CPU seconds")
        ax.set_ylabel("|relative error|")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(columns):]:
        ax.set_visible(False)
    fig.suptitle("Accuracy against cost")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True
