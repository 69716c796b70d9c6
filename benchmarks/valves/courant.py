#!/usr/bin/python3
"""The Courant number a valve run stepped at: per field output, CFL = max over cells of
k |u|_K / h_K, with |u|_K the largest nodal speed of cell K, h_K its longest edge (the cell
diameter the stabilization uses), on the moved mesh, and k the run's time step. The paper
(seeds/000, §5) steps at CFL 0.5 and cuts to 0.01 in the fastest leaflet motion; this puts a
fixed-step run's number beside those. A markdown table goes to stdout.

Usage: courant.py RUN_DIR

RUN_DIR holds the run's summary.json (the time step, settings.time.dt) and fields.xdmf.
"""
import itertools
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "charts"))
import numpy as np  # noqa: E402
import valve_summary  # noqa: E402
import xdmf_series  # noqa: E402


def time_step(directory):
    path = os.path.join(directory, "summary.json")
    try:
        dt = valve_summary.read(path)["settings"]["time"]["dt"]
    except valve_summary.SummaryError as error:
        raise xdmf_series.XdmfError(str(error))
    except (KeyError, TypeError) as error:
        raise xdmf_series.XdmfError(f"{path}: no time step settings.time.dt ({error})")
    if not isinstance(dt, (int, float)) or dt <= 0:
        raise xdmf_series.XdmfError(f"{path}: settings.time.dt is {dt!r}, expected a positive number")
    return float(dt)


def courant(step, series, k):
    cells = step.topology()
    x = series.moved_coordinates(step, dim=step.geometry().shape[1])
    speed = np.linalg.norm(step.field("velocity", "Node"), axis=1)
    corners = cells.shape[1]
    h = np.zeros(len(cells))
    for a, b in itertools.combinations(range(corners), 2):
        h = np.maximum(h, np.linalg.norm(x[cells[:, a]] - x[cells[:, b]], axis=1))
    u = speed[cells].max(axis=1)
    cfl = k * u / h
    worst = int(np.argmax(cfl))
    return cfl[worst], speed.max(), h[worst]


def main(argv):
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    directory = argv[0]
    try:
        k = time_step(directory)
        series = xdmf_series.Series(os.path.join(directory, "fields.xdmf"))
        rows = [(s.time, *courant(s, series, k)) for s in series.steps]
    except xdmf_series.XdmfError as error:
        print(f"courant.py: {error}", file=sys.stderr)
        return 1
    print(f"time step {k:g} s")
    print("| t [s] | CFL | max speed [m/s] | h of the worst cell [mm] |")
    print("|---:|---:|---:|---:|")
    for t, cfl, umax, h in rows:
        print(f"| {t:.3f} | {cfl:.3f} | {umax:.3f} | {1e3 * h:.2f} |")
    print(f"largest CFL {max(r[1] for r in rows):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
