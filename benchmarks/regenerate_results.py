#!/usr/bin/python3
"""Regenerates the recorded-sweep tables of benchmarks/RESULTS.md and their charts from the
runs kept under benchmarks/recorded/ (benchmarks/record.py puts them there).

Usage: regenerate_results.py [FSILAB]   (default: build/fsilab)

For every benchmarks/recorded/NAME/: `FSILAB compare --tabulate` rewrites its table.csv,
table.md and charts; then the block between the lines
    <!-- recorded:NAME -->  and  <!-- /recorded:NAME -->
of RESULTS.md becomes a narrow table of those runs: strategy, level, dt, the --set variant,
status, steps, iterations per step, CPU seconds, and each relative error the runs report.
A NAME/columns.txt, one column name per line, picks the columns instead. The variant column
shows only the settings in which the runs differ; those every run shares head the table.
"""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(HERE, "charts"))
import table  # noqa: E402

DEFAULT_COLUMNS = ["strategy", "level", "dt", "variant", "status", "steps", "coupling_per_step",
                   "nonlinear_per_step", "cpu_seconds"]


def cell(value):
    if value is None:
        return "–"
    if isinstance(value, float):
        return "%.4g" % value
    return str(value).replace("|", "\\|")


def markdown(rows, columns):
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(cell(r.get(c)) for c in columns) + " |" for r in rows]
    return "\n".join(lines)


def columns_of(directory, rows):
    chosen = os.path.join(directory, "columns.txt")
    if os.path.isfile(chosen):
        with open(chosen) as f:
            return [line.strip() for line in f if line.strip()]
    errors = sorted({c for r in rows for c in r if c.endswith(".rel_error") and r[c] is not None})
    present = [c for c in DEFAULT_COLUMNS if any(r.get(c) not in (None, "") for r in rows)]
    return present + errors


def order(rows):
    def key(r):
        s = r.get("strategy")
        rank = table.STRATEGIES.index(s) if s in table.STRATEGIES else len(table.STRATEGIES)
        return (rank, r.get("variant") or "", table.number(r.get("level")) or 0, -(table.number(r.get("dt")) or 0))
    return sorted(rows, key=key)


def shared_settings(rows):
    """Strips from each row's variant the --set words every row has; returns those words."""
    words = [set((r.get("variant") or "").split()) for r in rows]
    shared = set.intersection(*words) if words and len(rows) > 1 else set()
    for r in rows:
        if r.get("variant") is not None:
            r["variant"] = " ".join(w for w in r["variant"].split() if w not in shared) or None
    return sorted(shared)


def main():
    fsilab = sys.argv[1] if len(sys.argv) > 1 else "build/fsilab"
    results = os.path.join(HERE, "RESULTS.md")
    with open(results) as f:
        text = f.read()
    recorded = os.path.join(HERE, "recorded")
    for name in sorted(os.listdir(recorded)):
        directory = os.path.join(recorded, name)
        if not os.path.isdir(os.path.join(directory, "runs")):
            continue
        subprocess.run([fsilab, "compare", "--tabulate", directory], check=True, stdout=subprocess.DEVNULL)
        rows = order(table.read(os.path.join(directory, "table.csv")))
        shared = shared_settings(rows)
        block = markdown(rows, columns_of(directory, rows))
        if shared:
            block = "Every run: `" + " ".join(shared) + "`.\n\n" + block
        pattern = re.compile(r"(<!-- recorded:%s -->\n)(?:.*?\n)?(<!-- /recorded:%s -->)" % (re.escape(name), re.escape(name)), re.S)
        if not pattern.search(text):
            print(f"regenerate_results.py: {name}: charts and tables redrawn (RESULTS.md has no block for it)")
            continue
        text = pattern.sub(lambda m: m.group(1) + block + "\n" + m.group(2), text)
        print(f"regenerate_results.py: {name}: {len(rows)} runs")
    with open(results, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
