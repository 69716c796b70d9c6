#!/usr/bin/python3
"""Markdown tables of benchmarks/fenics/compare_cfd1.sh's runs: fsilab (P1-P1 GLS) against
legacy FEniCS (dolfin P2-P1) on Turek-Hron CFD1, per level, and the cost ratios
dolfin / fsilab on the same mesh and at equal accuracy.

    /usr/bin/python3 benchmarks/fenics/table.py OUT_DIR > benchmarks/fenics/cfd1_comparison.md

OUT_DIR holds, per level L: fsilab_L<L>/summary.json, fsilab_L<L>.command.json (the
command's wall seconds, measured by the shell), dolfin_L<L>.first.json (the first dolfin
run: mesh generation, and at the first level the cold JIT) and dolfin_L<L>.json (the warm
run, the one compared), and machine.json.
"""
import glob
import json
import os
import re
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def last_json_line(path):
    """The JSON line cfd1_dolfin.py prints last on stdout."""
    with open(path) as f:
        lines = [l for l in f if l.startswith("{")]
    if not lines:
        raise RuntimeError(f"{path}: no JSON line (see the .err file beside it)")
    return json.loads(lines[-1])


def pct(x):
    return f"{100 * x:+.2f} %"


def secs(x):
    return f"{x:.2f}" if x < 10 else f"{x:.1f}"


def faster(ratio):
    """Which solver is faster at a ratio dolfin / fsilab."""
    return "fsilab" if ratio > 1 else "dolfin"


def read_runs(out):
    runs = {}
    for path in sorted(glob.glob(os.path.join(out, "fsilab_L*", "summary.json"))):
        level = int(re.search(r"fsilab_L(\d+)", path).group(1))
        s = load(path)
        q, cost = s["quantities"], s["cost"]
        phases = cost["phases"]
        fs = {
            "level": level,
            "status": s["status"],
            "cells": s["mesh"]["cells"],
            "dofs": sum(s["mesh"]["dofs"].values()),
            "newton": q["nonlinear_iterations"]["value"],
            "drag": q["drag"]["value"], "drag_error": q["drag"]["error"]["relative"],
            "lift": q["lift"]["value"], "lift_error": q["lift"]["error"]["relative"],
            "command": load(os.path.join(out, f"fsilab_L{level}.command.json"))["command_seconds"],
            "in_process": cost["wall_seconds"],
            "mesh": phases["mesh"]["wall_seconds"],
            "assembly": phases["assembly"]["wall_seconds"],
            "lu": phases["solve"]["wall_seconds"],
        }
        fs["solve_only"] = fs["assembly"] + fs["lu"]
        with open(os.path.join(out, f"fsilab_L{level}.log")) as f:  # "... dofs, direct UMFPACK"
            described = [l.rsplit(",", 1)[-1].strip() for l in f if "dofs," in l]
        fs["linear_solver"] = described[0] if described else "?"
        fs["total"] = fs["command"]
        runs.setdefault(level, {})["fsilab"] = fs
    for path in sorted(glob.glob(os.path.join(out, "dolfin_L*.json"))):
        m = re.search(r"dolfin_L(\d+)\.json$", path)
        if not m:
            continue
        level = int(m.group(1))
        d = last_json_line(path)
        first = last_json_line(os.path.join(out, f"dolfin_L{level}.first.json"))
        sec = d["seconds"]
        df = {
            "level": level,
            "status": "completed" if d["converged"] else "not converged",
            "cells": d["cells"], "dofs": d["dofs"], "newton": d["newton_iterations"],
            "drag": d["drag"], "drag_error": d["drag_error"],
            "lift": d["lift"], "lift_error": d["lift_error"],
            "drag_surface": d["drag_surface"], "lift_surface": d["lift_surface"],
            "command": load(os.path.join(out, f"dolfin_L{level}.command.json"))["command_seconds"],
            "in_process": sec["total_in_process"],
            "mesh": first["seconds"]["mesh_generation"],
            "mesh_read": sec["mesh_read"],
            "import": sec["import_dolfin"],
            "setup": sec["function_space"] + sec["form_compilation"],
            # Only the first level's first run solved (cold JIT); later ones only meshed.
            "setup_first": (first["seconds"]["function_space"] + first["seconds"]["form_compilation"]
                            if "function_space" in first["seconds"] else None),
            "assembly": sec["solve_assembly"], "lu": sec["solve_lu"],
            "solve_only": sec["solve"],
            "lu_backend": d["lu_backend"], "viscous_form": d["viscous_form"], "dolfin": d["dolfin"],
        }
        # The warm run read the XDMF mesh the first run made: add that gmsh + meshio time,
        # so that both totals start from the .geo file.
        df["total"] = df["command"] + df["mesh"]
        failed = os.path.join(out, f"dolfin_L{level}.default-lu")
        df["default_lu_error"] = None
        if os.path.exists(failed + ".err"):  # the default LU failed; the run was repeated with MUMPS
            lines = []
            for ext in (".out", ".err"):  # UMFPACK's own message is on stdout, dolfin's on stderr
                if os.path.exists(failed + ext):
                    with open(failed + ext) as f:
                        lines += [l.strip(" *\n") for l in f]
            reason = [l for l in lines if "UMFPACK" in l] + [l for l in lines if l.startswith("Reason")]
            df["default_lu_error"] = reason[0] if reason else "see " + os.path.basename(failed) + ".err"
        runs.setdefault(level, {})["dolfin"] = df
    return runs


def main():
    out = sys.argv[1]
    runs = read_runs(out)
    machine = load(os.path.join(out, "machine.json")) if os.path.exists(os.path.join(out, "machine.json")) else {}
    fsl = {L: r["fsilab"] for L, r in runs.items() if "fsilab" in r}
    dfl = {L: r["dolfin"] for L, r in runs.items() if "dolfin" in r}
    p = print

    p("# CFD1: fsilab against legacy FEniCS, side by side\n")
    p("Generated by `benchmarks/fenics/compare_cfd1.sh` (both solvers, one after the other per "
      "level, in one run of the script); regenerate the table with "
      f"`/usr/bin/python3 benchmarks/fenics/table.py {out}`.\n")
    if machine:
        p(f"Machine: {machine.get('cpus', '?')} cores, {machine.get('cpu', '?')}; load average "
          f"{machine.get('load_before', '?')} before the runs, {machine.get('load_after', '?')} after; "
          f"started {machine.get('date', '?')}.\n")
    lu = next((d["lu_backend"] for d in dfl.values() if not d["default_lu_error"]), "?")
    visc = next((d["viscous_form"] for d in dfl.values()), "?")
    p(f"* fsilab: P1–P1 GLS, Newton, linear solver \"{next(iter(fsl.values()))['linear_solver']}\" "
      f"(its own SuiteSparse UMFPACK interface; `fsilab_L*.log`), one MPI rank.")
    p(f"* dolfin {next(iter(dfl.values()), {}).get('dolfin', '2019.2')}: Taylor–Hood P2–P1, "
      f"Newton (NonlinearVariationalSolver), default LU = {lu}; viscous term {visc}, as fsilab's.")
    p("* Same mesh: the case's .geo, gmsh, level L = level 0 refined L times; the cell counts "
      "below come from each solver's own output.")
    p("* Drag and lift on cylinder + flag by the residual (volume) form in both; reference "
      "14.29 / 1.119 N/m.")
    p("* total = the whole command from the .geo to the forces, measured by the shell (dolfin: "
      "the warm run, forms already compiled, plus its gmsh + meshio step); solve-only = the "
      "Newton solve (assembly + LU) inside it.\n")

    p("| level | solver | cells | DOFs | Newton its | drag (error) | lift (error) | total [s] | solve-only [s] | assembly / LU [s] |")
    p("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for L in sorted(runs):
        for name, r, label in (("fsilab", fsl.get(L), "fsilab P1–P1 GLS"), ("dolfin", dfl.get(L), "dolfin P2–P1")):
            if r is None:
                continue
            status = "" if r["status"] == "completed" else f" ({r['status']})"
            if name == "dolfin" and r["default_lu_error"]:
                status += f" ({r['lu_backend'].split()[-1].upper()}: the default LU failed¹)"
            p(f"| {L} | {label}{status} | {r['cells']} | {r['dofs']} | {r['newton']} | "
              f"{r['drag']:.4f} ({pct(r['drag_error'])}) | {r['lift']:.4f} ({pct(r['lift_error'])}) | "
              f"{secs(r['total'])} | {secs(r['solve_only'])} | {secs(r['assembly'])} / {secs(r['lu'])} |")
    for L, d in sorted(dfl.items()):
        if d["default_lu_error"]:
            p(f"\n¹ Level {L}: dolfin's default LU ({lu}) stopped with \"{d['default_lu_error']}\" "
              f"(`dolfin_L{L}.default-lu.out`, `.err`); the row is the rerun with `--lu mumps`.")
    mismatch = [L for L in runs if L in fsl and L in dfl and fsl[L]["cells"] != dfl[L]["cells"]]
    if mismatch:
        p(f"\n**Cell counts differ on levels {mismatch}: not the same mesh.**")

    p("\n## (a) Same mesh: dolfin / fsilab\n")
    p("| level | cells | DOFs ratio | drag error (abs.) fsilab / dolfin | lift error (abs.) fsilab / dolfin | total ratio | solve-only ratio |")
    p("|---:|---:|---:|---:|---:|---:|---:|")
    for L in sorted(set(fsl) & set(dfl)):
        f, d = fsl[L], dfl[L]
        p(f"| {L} | {f['cells']} | {d['dofs'] / f['dofs']:.2f} | {abs(100 * f['drag_error']):.2f} % / "
          f"{abs(100 * d['drag_error']):.2f} % | {abs(100 * f['lift_error']):.2f} % / {abs(100 * d['lift_error']):.2f} % | "
          f"{d['total'] / f['total']:.2f} | {d['solve_only'] / f['solve_only']:.2f} |")

    p("\n## (b) Equal accuracy: dolfin / fsilab\n")
    p("Each fsilab level is paired with the coarsest dolfin level whose |drag error| is at most "
      "fsilab's (\"≤\"), i.e. the cheapest dolfin run at least as accurate in drag; where no dolfin level run is that accurate, with the dolfin level whose "
      "|drag error| is closest (\"closest\"). Lift errors are shown for the same pairs.\n")
    p("| fsilab level | drag error (abs.) | lift error (abs.) | dolfin level | pairing | dolfin drag error (abs.) | dolfin lift error (abs.) | total ratio | solve-only ratio | faster (total / solve-only) |")
    p("|---:|---:|---:|---:|---|---:|---:|---:|---:|---|")
    for L in sorted(fsl):
        f = fsl[L]
        if not dfl:
            break
        target = abs(f["drag_error"])
        better = [M for M in sorted(dfl) if abs(dfl[M]["drag_error"]) <= target]
        if better:
            M, how = better[0], "≤"
            if M == min(dfl) and abs(dfl[M]["drag_error"]) < 0.5 * target:
                how += " (dolfin's coarsest run, far more accurate)"
        else:
            M, how = min(dfl, key=lambda M: abs(abs(dfl[M]["drag_error"]) - target)), "closest"
        d = dfl[M]
        p(f"| {L} | {100 * target:.2f} % | {abs(100 * f['lift_error']):.2f} % | {M} | {how} | "
          f"{abs(100 * d['drag_error']):.2f} % | {abs(100 * d['lift_error']):.2f} % | "
          f"{d['total'] / f['total']:.2f} | {d['solve_only'] / f['solve_only']:.2f} | "
          f"{faster(d['total'] / f['total'])} / {faster(d['solve_only'] / f['solve_only'])} |")

    p("\n## Phases [s]\n")
    p("fsilab: `mesh` (gmsh generation + refinement + distribution), assembly, LU, in-process "
      "wall (summary.json `cost.wall_seconds`), command. dolfin (warm run): import of dolfin, "
      "mesh read (XDMF), function space + form compilation (warm: cache look-ups; the first "
      "run's value beside it), Newton solve, in-process wall, command; gmsh + meshio from the "
      "first run.\n")
    p("| level | solver | mesh generation | import | mesh read | space + forms (first run) | assembly | LU | in-process | command |")
    p("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for L in sorted(runs):
        if L in fsl:
            f = fsl[L]
            p(f"| {L} | fsilab | {secs(f['mesh'])} | – | – | – | {secs(f['assembly'])} | {secs(f['lu'])} | "
              f"{secs(f['in_process'])} | {secs(f['command'])} |")
        if L in dfl:
            d = dfl[L]
            setup = secs(d["setup"]) + ("" if d["setup_first"] is None else f" ({secs(d['setup_first'])})")
            p(f"| {L} | dolfin | {secs(d['mesh'])} | {secs(d['import'])} | {secs(d['mesh_read'])} | "
              f"{setup} | {secs(d['assembly'])} | {secs(d['lu'])} | "
              f"{secs(d['in_process'])} | {secs(d['command'])} |")
    p("\nThe first dolfin run of the script starts with an empty FFC/dijitso cache "
      "(`DIJITSO_CACHE_DIR`), so its \"space + forms\" is the one-time JIT cost; the forms do "
      "not depend on the mesh, so every later run finds them compiled.")
    p("\nCheck of the residual-form forces: dolfin's surface integral of the traction, "
      + ", ".join(f"level {L}: drag {d['drag_surface']:.4f}, lift {d['lift_surface']:.4f}"
                  for L, d in sorted(dfl.items())) + ".")


if __name__ == "__main__":
    main()
