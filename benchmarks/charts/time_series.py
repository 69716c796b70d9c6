"""Time series of the runs of a sweep, from each run's history.csv (one row per step):
each quantity against its reference band (mean +- amplitude for a periodic reference, a line
for a steady one), and the coupling iterations per step of each scheme.

Only runs with at least two steps are drawn; a steady run has no history to speak of.
"""
import csv
import json
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import table  # noqa: E402

# The columns history.csv always has; the others are the quantities the solver chose to log.
BOOKKEEPING = {"step", "time", "nonlinear_iterations", "linear_iterations",
               "coupling_iterations", "wall_seconds"}


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {}
    for name in rows[0].keys() if rows else []:
        values = []
        for r in rows:
            try:
                values.append(float(r[name]))
            except (TypeError, ValueError):
                values.append(float("nan"))
        columns[name] = values
    return columns


def runs_with_history(rows, directory):
    """(row, history, summary) of every run that recorded two steps or more."""
    found = []
    for row in rows:
        run_dir = os.path.join(directory, "runs", row.get("run") or "")
        history_file = os.path.join(run_dir, "history.csv")
        if row.get("status") not in ("completed", "diverged") or not os.path.exists(history_file):
            continue
        history = read_history(history_file)
        if len(history.get("time", [])) < 2:
            continue
        try:
            with open(os.path.join(run_dir, "summary.json")) as f:
                summary = json.load(f)
        except (OSError, ValueError):
            summary = {}
        found.append((row, history, summary))
    return found


def label(row, several_cases):
    return f"{table.curve_label(row, several_cases)} {table.point_label(row)}".strip()


def reference_band(ax, reference):
    if not isinstance(reference, dict):
        return
    mean, amplitude = reference.get("mean"), reference.get("amplitude")
    if isinstance(mean, (int, float)) and isinstance(amplitude, (int, float)):
        ax.axhspan(mean - amplitude, mean + amplitude, color="0.85", zorder=0,
                   label="reference mean +- amplitude")
        ax.axhline(mean, color="0.4", ls=":", lw=1)
    elif isinstance(reference.get("value"), (int, float)):
        ax.axhline(reference["value"], color="0.4", ls=":", lw=1, label="reference")


def draw(rows, directory):
    """Writes timeseries_<quantity>.png and coupling_iterations.png; returns the files written."""
    runs = runs_with_history(rows, directory)
    several_cases = len({r.get("case") for r, _, _ in runs}) > 1
    written = []
    quantities = sorted({c for _, h, _ in runs for c in h} - BOOKKEEPING)
    for quantity in quantities:
        fig, ax = plt.subplots(figsize=(8, 4))
        reference = None
        for row, history, summary in runs:
            if quantity in history:
                ax.plot(history["time"], history[quantity], lw=1, label=label(row, several_cases))
                recorded = summary.get("quantities", {}).get(quantity, {})
                reference = reference or recorded.get("reference")
        reference_band(ax, reference)
        ax.set_xlabel("time")
        ax.set_ylabel(quantity)
        ax.set_title(f"{quantity} against time")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        safe = re.sub(r"[^A-Za-z0-9_.-]", "_", quantity)
        path = os.path.join(directory, "timeseries_%s.png" % safe)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    coupled = [(r, h) for r, h, _ in runs if any(v > 0 for v in h.get("coupling_iterations", []))]
    if coupled:
        fig, ax = plt.subplots(figsize=(8, 4))
        for row, history in coupled:
            ax.plot(history["time"], history["coupling_iterations"], lw=1, drawstyle="steps-mid",
                    label=label(row, several_cases))
        ax.set_xlabel("time")
        ax.set_ylabel("coupling iterations in the step")
        ax.set_title("Coupling iterations per step")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        path = os.path.join(directory, "coupling_iterations.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written
