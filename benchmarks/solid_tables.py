#!/usr/bin/env python3
"""Turek-Hron CSM1-3 with the solid solver: mesh and time-step convergence, and P1 against P2
at equal DOFs. Runs `fsilab run` for each configuration (outputs under runs/solid/) and
prints the Markdown tables of benchmarks/RESULTS.md.

    python3 benchmarks/solid_tables.py [--fsilab build/fsilab] [--quick]

--quick skips the CSM3 runs at dt = 0.0025 and on level 1 (about 7 minutes on 2 cores)."""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(fsilab, case, level, degree, dt=None, tag="", extra=()):
    out = os.path.join(ROOT, "runs", "solid", f"{case}_p{degree}_l{level}{tag}")
    cmd = [fsilab, "run", f"turek-hron/{case}", "--level", str(level), "--set", f"fem.degree={degree}",
           "--set", "output.fields=false", "-o", out]
    if dt is not None:
        cmd += ["--dt", str(dt)]
    for e in extra:
        cmd += ["--set", e]
    subprocess.run(cmd, stdout=subprocess.DEVNULL)  # a diverged run still leaves its summary
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def static_row(s):
    q = s["quantities"]
    return (f"| P{s['settings']['fem']['degree']} | {s['settings']['geometry']['level']} | {s['mesh']['dofs']['displacement']} "
            f"| {q['ux_A']['value'] * 1e3:.4f} | {100 * q['ux_A']['error']['relative']:+.2f} % "
            f"| {q['uy_A']['value'] * 1e3:.4f} | {100 * q['uy_A']['error']['relative']:+.2f} % "
            f"| {s['iterations']['nonlinear']['total']} | {s['cost']['wall_seconds']:.1f} |")


def dynamic_row(s):
    solid = s["settings"]["solid"]
    scheme = solid["scheme"] + (f" {solid['rho_infinity']}" if solid["scheme"] == "generalized-alpha" else "")
    if s["status"] != "completed":
        return (f"| {scheme} | P{s['settings']['fem']['degree']} | {s['settings']['geometry']['level']} | {s['settings']['time']['dt']} "
                f"| {s['mesh'].get('dofs', {}).get('displacement', '')} | {s['status']}: {s['reason'][:60]}... | | | | {s['cost']['wall_seconds']:.0f} |")
    q = s["quantities"]["uy_A"]
    e = q["error"]
    return (f"| {scheme} | P{s['settings']['fem']['degree']} | {s['settings']['geometry']['level']} | {s['settings']['time']['dt']} "
            f"| {s['mesh']['dofs']['displacement']} | {q['mean'] * 1e3:.3f} ({100 * e['mean']:+.2f} %) "
            f"| {q['amplitude'] * 1e3:.3f} ({100 * e['amplitude']:+.2f} %) | {q['frequency']:.4f} ({100 * e['frequency']:+.2f} %) "
            f"| {s['iterations']['nonlinear']['mean']:.2f} | {s['cost']['wall_seconds']:.0f} |")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fsilab", default=os.path.join(ROOT, "build", "fsilab"))
    p.add_argument("--quick", action="store_true")
    p.add_argument("--skip-static", action="store_true", help="only the CSM3 table")
    a = p.parse_args()
    header = ("| element | level | DOFs | ux_A [mm] | error | uy_A [mm] | error | Newton its | wall [s] |\n"
              "|---|---|---|---|---|---|---|---|---|")
    if not a.skip_static:
        for case, ref in (("csm1", "ux_A -7.187, uy_A -66.10 mm"), ("csm2", "ux_A -0.4690, uy_A -16.97 mm")):
            print(f"\n**{case.upper()}** (reference {ref}; St. Venant-Kirchhoff, 2 load steps for CSM1, 1 for CSM2)\n")
            print(header)
            for degree, levels in ((2, range(4)), (1, range(5))):
                for level in levels:
                    print(static_row(run(a.fsilab, case, level, degree)))
            sys.stdout.flush()
    print("\n**CSM3** (reference uy_A -63.607 +- 65.160 mm, 1.0995 Hz; t in [0, 10] s, last period)\n")
    print("| scheme | element | level | dt [s] | DOFs | uy_A mean [mm] | amplitude [mm] | frequency [Hz] | Newton its/step | wall [s] |\n"
          "|---|---|---|---|---|---|---|---|---|---|")
    newmark = ("solid.scheme=newmark",)
    configs = [(0, 0.01, ()), (0, 0.005, ()), (0, 0.01, newmark), (0, 0.005, newmark)]
    configs += [] if a.quick else [(0, 0.0025, ()), (1, 0.005, ()), (2, 0.005, ())]
    for level, dt, extra in configs:
        tag = f"_dt{dt}" + ("_newmark" if extra else "")
        print(dynamic_row(run(a.fsilab, "csm3", level, 2, dt, tag=tag, extra=extra)))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
