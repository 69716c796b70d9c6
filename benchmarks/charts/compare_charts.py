#!/usr/bin/python3
"""The charts of a sweep, drawn from the table and runs that `fsilab compare` left in DIR:

* accuracy_vs_cost.png: every quantity's relative error against CPU seconds, one curve per
  strategy, the Pareto front marked (accuracy_cost.py);
* timeseries_<quantity>.png and coupling_iterations.png, for runs with a history of several
  steps (time_series.py);
* stability_dt.png (or stability_density_ratio.png) when the sweep varied that parameter,
  and stability_density_ratio_dt.png, one panel per strategy, when it varied both
  (stability_map.py; run that script by hand to map over any other column or --set key).

Usage: compare_charts.py DIR
"""
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only; these are small
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import accuracy_cost  # noqa: E402
import stability_map  # noqa: E402
import table  # noqa: E402
import time_series  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: compare_charts.py DIR (the output directory of fsilab compare)")
    directory = sys.argv[1]
    try:
        rows = table.read(os.path.join(directory, "table.csv"))
    except OSError as error:
        sys.exit(f"compare_charts.py: {error}")

    written = []
    path = os.path.join(directory, "accuracy_vs_cost.png")
    if accuracy_cost.draw(rows, path):
        written.append(path)
    else:
        print("compare_charts.py: no completed run has a relative error: no accuracy chart")
    written += time_series.draw(rows, directory)
    varied = [x for x in ("density_ratio", "dt")
              if len({table.column_or_setting(r, x) for r in rows} - {None}) > 1]
    for x in varied:
        path = os.path.join(directory, f"stability_{x}.png")
        if stability_map.draw(rows, x, path):
            written.append(path)
    if len(varied) == 2:  # both: the map over the plane, one panel per strategy
        path = os.path.join(directory, "stability_density_ratio_dt.png")
        if stability_map.draw_grid(rows, "density_ratio", "dt", path):
            written.append(path)
    for path in written:
        print(f"compare_charts.py: wrote {path}")


if __name__ == "__main__":
    main()
