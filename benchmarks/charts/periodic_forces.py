"""Drag and lift of one periodic run against time, each over the reference band (mean +-
amplitude), with the run's own statistics of its last period in the panel's title: what a
reader checks first on CFD3 or 2D-2, whether the wake sheds and how close it comes.

Usage: periodic_forces.py RUN_DIR [-o PNG]

RUN_DIR holds history.csv (columns time, drag, lift) and summary.json (quantities.drag and
quantities.lift with their mean, amplitude, frequency and reference, as fsilab writes them).
Writes RUN_DIR/forces.png unless -o names another file.
"""
import argparse
import json
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from time_series import read_history, reference_band  # noqa: E402


def statistics(quantity):
    """The run's mean, amplitude and frequency as a title line ('' where it has none)."""
    parts = []
    for key, unit in (("mean", ""), ("amplitude", ""), ("frequency", " Hz")):
        value = quantity.get(key)
        if isinstance(value, (int, float)):
            error = quantity.get("error", {}).get(key)
            against = f" ({100 * error:+.1f} %)" if isinstance(error, (int, float)) else ""
            parts.append(f"{key} {value:.4g}{unit}{against}")
    return ", ".join(parts)


def main(argv=None):
    parser = argparse.ArgumentParser(description="drag and lift of a periodic run against its reference")
    parser.add_argument("run_dir")
    parser.add_argument("-o", "--output")
    args = parser.parse_args(argv)
    history_file = os.path.join(args.run_dir, "history.csv")
    summary_file = os.path.join(args.run_dir, "summary.json")
    try:
        history = read_history(history_file)
        with open(summary_file) as f:
            quantities = json.load(f).get("quantities", {})
    except (OSError, ValueError) as e:
        print(f"periodic_forces.py: cannot read the run in {args.run_dir}: {e}", file=sys.stderr)
        return 1
    missing = [c for c in ("time", "drag", "lift") if c not in history]
    if missing:
        print(f"periodic_forces.py: {history_file} has no column {', '.join(missing)}", file=sys.stderr)
        return 1

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for ax, name in zip(axes, ("drag", "lift")):
        quantity = quantities.get(name, {})
        ax.plot(history["time"], history[name], lw=0.8, color="k", label=name)
        reference_band(ax, quantity.get("reference"))
        ax.set_ylabel(name)
        ax.set_title(statistics(quantity) or name, fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    output = args.output or os.path.join(args.run_dir, "forces.png")
    fig.savefig(output, dpi=110)
    plt.close(fig)
    print(f"periodic_forces.py: wrote {output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
