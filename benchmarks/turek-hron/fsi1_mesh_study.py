#!/usr/bin/env python3
"""FSI1 error per dof: the steady solve (time.steady) on graded meshes of turek_hron.geo.

Runs `fsilab run turek-hron/fsi1` once per mesh setting below (one after the other, one rank,
P1 solid: the unified continuum is P1 throughout) under each strategy named, and writes a
Markdown table and a JSON file of mesh settings, dofs, the errors of ux_A, uy_A, drag and lift
against the refined reference (benchmarks/reference/turek_hron.yaml, `refined`), and the wall
and CPU seconds of each run as its summary.json records them.

    benchmarks/turek-hron/fsi1_mesh_study.py [--fsilab build/fsilab] [--out out/fsi1-mesh-study]
        [--strategy unified] [--only NAME,...]

The CPU seconds are the honest cost on a shared machine; the wall seconds are comparable only
when the machine is otherwise idle (the load average is printed beside them).
"""
import argparse
import json
import os
import subprocess
import sys

REFINED = {"ux_A": 2.270493e-5, "uy_A": 8.208773e-4, "drag": 14.29426, "lift": 0.763746}

# name: geometry.parameters (and level); every other key is the case's.
MESHES = {
    "coarse": {"h": 0.04, "h_body": 0.008},
    "body-2mm": {"h": 0.04, "h_body": 0.002},
    "h20-body1mm": {"h": 0.02, "h_body": 0.001},
    "h20-cyl2-flag1": {"h": 0.02, "h_cylinder": 0.002, "h_flag": 0.001},
    "h20-cyl2-flag1-wake5": {"h": 0.02, "h_cylinder": 0.002, "h_flag": 0.001, "h_wake": 0.005},
    "h20-cyl2-flag2": {"h": 0.02, "h_cylinder": 0.002, "h_flag": 0.002},
    "h20-cyl2-flag2-wake5": {"h": 0.02, "h_cylinder": 0.002, "h_flag": 0.002, "h_wake": 0.005},
    "h30-cyl2-flag1.5-wake6": {"h": 0.03, "h_cylinder": 0.002, "h_flag": 0.0015, "h_wake": 0.006},
    "h20-cyl1-flag1-wake5": {"h": 0.02, "h_cylinder": 0.001, "h_flag": 0.001, "h_wake": 0.005},
    "h20-cyl1-flag2": {"h": 0.02, "h_cylinder": 0.001, "h_flag": 0.002},
    "h20-cyl1-flag1.5": {"h": 0.02, "h_cylinder": 0.001, "h_flag": 0.0015},
    "h20-body1.5mm": {"h": 0.02, "h_body": 0.0015},
    "h20-body1mm-d05": {"h": 0.02, "h_body": 0.001, "body_distance": 0.05},
    "h30-body1mm": {"h": 0.03, "h_body": 0.001},
    "h40-body1mm": {"h": 0.04, "h_body": 0.001},
    "h20-body1mm-level1": {"h": 0.02, "h_body": 0.001, "level": 1},
}


def run(fsilab, out, name, params, strategy, extra):
    directory = os.path.join(out, f"{strategy}-{name}")
    command = [fsilab, "run", "turek-hron/fsi1", "--strategy", strategy, "--set", "fem.degree=1",
               "--set", "time.steady=true", "-o", directory]
    level = params.get("level")
    if level is not None:
        command += ["--level", str(level)]
    for key, value in params.items():
        if key != "level":
            command += ["--set", f"geometry.parameters.{key}={value}"]
    for s in extra:
        command += ["--set", s]
    load = os.getloadavg()[0]
    subprocess.run(command, check=False, stdout=subprocess.DEVNULL)
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    q = summary["quantities"]
    row = {"name": name, "strategy": strategy, "parameters": params, "status": summary["status"],
           "dofs": summary["mesh"]["dofs"], "wall_seconds": summary["cost"]["wall_seconds"],
           "cpu_seconds": summary["cost"].get("cpu_seconds"), "load_before": load}
    for k, ref in REFINED.items():
        if k in q:
            row[k] = q[k]["value"]
            row[k + "_error_percent"] = 100.0 * (q[k]["value"] / ref - 1.0)
    return row


def dof_count(row):
    d = row["dofs"]
    return sum(v for k, v in d.items() if k in ("u", "p", "displacement"))


def table(rows):
    lines = ["| mesh | strategy | dofs | ux_A | uy_A | drag | lift | wall [s] | CPU [s] | load |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        errors = " | ".join(f"{r.get(k + '_error_percent', float('nan')):+.2f} %" for k in REFINED)
        settings = ", ".join(f"{k} {v}" for k, v in r["parameters"].items())
        lines.append(f"| {settings} | {r['strategy']} | {dof_count(r)} | {errors} | {r['wall_seconds']:.1f} | "
                     f"{r['cpu_seconds']:.1f} | {r['load_before']:.1f} |")
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fsilab", default="build/fsilab")
    p.add_argument("--out", default="out/fsi1-mesh-study")
    p.add_argument("--strategy", default="unified", help="comma-separated strategies")
    p.add_argument("--only", default="", help="comma-separated mesh names (default: all)")
    p.add_argument("--set", action="append", default=[], help="another key=value for every run")
    a = p.parse_args()
    names = a.only.split(",") if a.only else list(MESHES)
    rows = []
    for strategy in a.strategy.split(","):
        for name in names:
            rows.append(run(a.fsilab, a.out, name, MESHES[name], strategy, a.set))
            print(table(rows[-1:]).splitlines()[-1], flush=True)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "mesh_study.json"), "w") as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(a.out, "mesh_study.md"), "w") as f:
        f.write(table(rows) + "\n")
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
