"""Markdown table of fluid runs: one row per summary.json under the given directory."""
import json
import pathlib
import sys

KEYS = ["drag", "lift", "c_D", "c_L", "dp", "St"]


def describe(q):
    """'14.314 (+0.17 %)' for a steady value; 'mean/amp/freq (errors)' or max for transient."""
    err = q.get("error", {})
    if "value" in q:
        rel = err.get("relative")
        return f"{q['value']:.5g}" + (f" ({100 * rel:+.2f} %)" if rel is not None else "")
    parts = []
    for k in ("mean", "amplitude", "frequency", "max", "t_max", "final"):
        if k in q and (k in err or k in ("mean", "amplitude", "frequency")):
            e = f" ({100 * err[k]:+.1f} %)" if k in err else ""
            parts.append(f"{k} {q[k]:.4g}{e}")
    if "mean" not in q and "final" in q and "final" not in err:  # no period found: say where it ended
        parts.append(f"no period; final {q['final']:.4g}")
    return "; ".join(parts)


def main(root):
    rows = []
    for path in sorted(pathlib.Path(root).glob("*/summary.json")):
        s = json.loads(path.read_text())
        q = s.get("quantities", {})
        cost = s.get("cost", {})
        ph = cost.get("phases", {})
        dofs = sum(s.get("mesh", {}).get("dofs", {}).values())
        steps = cost.get("steps", 0) or 1
        wall = cost.get("wall_seconds", 0.0)
        asm = ph.get("assembly", {}).get("wall_seconds", 0.0)
        sol = ph.get("solve", {}).get("wall_seconds", 0.0)
        level = s.get("settings", {}).get("geometry", {}).get("level", "?")
        it = s.get("iterations", {}).get("nonlinear", {})
        values = "<br>".join(f"{k}: {describe(q[k])}" for k in KEYS if k in q)
        rows.append(
            f"| {s.get('case', path.parent.name)} | {level} | {dofs} | {cost.get('steps', '')} | "
            f"{it.get('total', '')} | {values} | {wall:.1f} | {asm:.1f} / {sol:.1f} | "
            f"{1e6 * (asm + sol) / steps / max(dofs, 1):.2f} | {s.get('status')} |")
    print("| case | level | DOFs | steps | Newton its | quantities (error vs reference) | wall s | "
          "assembly / solve s | µs per step per DOF | status |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main(sys.argv[1])
