#!/usr/bin/python3
"""Turek-Hron CFD1 with legacy FEniCS (dolfin 2019.2): the reference solver of the fluid
issue's side-by-side cost comparison (benchmarks/fenics/compare_cfd1.sh).

Steady incompressible Navier-Stokes, Taylor-Hood P2-P1, Newton with dolfin's default direct
LU (PETSc's UMFPACK on Debian, printed as "lu_backend"), on the same mesh as fsilab: the
case's .geo meshed by gmsh with the case's parameters and refined uniformly `level` times
by the same gmsh API calls as core/gmsh_io.cpp, fluid region only. Drag and lift on the
body by the residual (volume) form, as fsilab computes them; the surface integral of the
traction is printed beside them as a check.

    /usr/bin/python3 benchmarks/fenics/cfd1_dolfin.py --level 1 --work /tmp/dolfin-cfd1

prints one JSON line: level, cells, dofs, Newton iterations, drag/lift with relative errors,
and the wall seconds of each phase. Run it twice: the first run compiles the forms (FFC/
dijitso JIT, cached in $DIJITSO_CACHE_DIR or ~/.cache/dijitso), the second is the warm one.
Use /usr/bin/python3: Debian's dolfin is installed for the system Python only.
"""
import time

T_START = time.perf_counter()  # before the imports: importing dolfin costs about a second

import argparse
import json
import os
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_CASE = os.path.join(HERE, "..", "cases", "turek-hron", "cfd1.yaml")
FACET_GROUPS = ("inlet", "outlet", "walls", "cylinder", "interface")  # of turek_hron.geo


def read_case(path):
    """The case file's geometry and fluid settings (the ones this solver uses)."""
    with open(path) as f:
        case = yaml.safe_load(f)
    geometry, fluid = case["geometry"], case["fluid"]
    geometry["file"] = os.path.normpath(os.path.join(os.path.dirname(path), geometry["file"]))
    return geometry, fluid


def make_mesh(geometry, level, work):
    """gmsh -> meshio -> XDMF: the fluid cells and the marked boundary facets.

    Same calls as fsilab (core/gmsh_io.cpp mesh_geo): onelab parameters, open the .geo,
    generate, refine `level` times in the same gmsh session (so that new boundary nodes
    are placed on the CAD curves, as in fsilab), then keep the cells of geometry.regions.
    """
    import gmsh
    import meshio

    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        for name, value in geometry.get("parameters", {}).items():
            gmsh.onelab.setNumber("Parameters/" + name, [float(value)])
        gmsh.open(geometry["file"])
        gmsh.model.mesh.generate(2)
        for _ in range(level):
            gmsh.model.mesh.refine()

        node_tags, coords, _ = gmsh.model.mesh.getNodes()
        xy = coords.reshape(-1, 3)[:, :2]
        row = np.zeros(int(node_tags.max()) + 1, dtype=np.int64)
        row[node_tags] = np.arange(len(node_tags))

        groups = {}  # (dim, name) -> physical tag
        for dim, tag in gmsh.model.getPhysicalGroups():
            groups[(dim, gmsh.model.getPhysicalName(dim, tag))] = tag

        def elements(dim, tag, gmsh_type):
            nodes = []
            for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
                types, _, conn = gmsh.model.mesh.getElements(dim, entity)
                for t, c in zip(types, conn):
                    if t != gmsh_type:
                        raise RuntimeError(f"gmsh element type {t} in group {tag}: need simplices")
                    nodes.append(row[c.astype(np.int64)].reshape(-1, dim + 1))
            return np.vstack(nodes)

        regions = geometry.get("regions") or [n for (d, n) in groups if d == 2]
        cells = np.vstack([elements(2, groups[(2, r)], 2) for r in regions])
        facets, markers = [], []
        for name in FACET_GROUPS:
            f = elements(1, groups[(1, name)], 1)
            facets.append(f)
            markers.append(np.full(len(f), groups[(1, name)], dtype=np.int64))
        facet_ids = {name: groups[(1, name)] for name in FACET_GROUPS}
    finally:
        gmsh.finalize()

    # Only the vertices of the kept cells (as fsilab's restrict_to_regions).
    used = np.unique(cells)
    compact = -np.ones(len(xy), dtype=np.int64)
    compact[used] = np.arange(len(used))
    facets, markers = np.vstack(facets), np.concatenate(markers)
    keep = (compact[facets] >= 0).all(axis=1)
    points = xy[used]
    os.makedirs(work, exist_ok=True)
    meshio.write(os.path.join(work, "mesh.xdmf"), meshio.Mesh(points, [("triangle", compact[cells])]))
    meshio.write(os.path.join(work, "facets.xdmf"),
                 meshio.Mesh(points, [("line", compact[facets[keep]])],
                             cell_data={"facet": [markers[keep]]}))
    with open(os.path.join(work, "facet_ids.json"), "w") as f:
        json.dump(facet_ids, f)


def dolfin_timer(names):
    """Wall seconds dolfin's own timers recorded under any of `names` (0 when absent)."""
    import dolfin
    total = 0.0
    for name in names:
        try:
            total += dolfin.timing(name, dolfin.TimingClear.keep)[1]
        except RuntimeError:
            pass
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--level", type=int, default=0, help="uniform refinements of the level-0 mesh")
    ap.add_argument("--case", default=DEFAULT_CASE, help="fsilab case file (geometry, fluid)")
    ap.add_argument("--work", default="/tmp/dolfin-cfd1", help="mesh cache (XDMF) directory")
    ap.add_argument("--viscous", choices=["symmetric", "gradient"], default=None,
                    help="viscous term: mu (grad u + grad u^T) (fsilab's default, fluid.viscous_form)"
                         " or mu grad u (the classical do-nothing outflow); default: the case's")
    ap.add_argument("--tolerance", type=float, default=1e-8,
                    help="Newton: relative size of the increment, as fsilab's fluid.nonlinear")
    ap.add_argument("--lu", default="default",
                    help="dolfin LU method (default: dolfin's choice, UMFPACK via PETSc; mumps, ...)")
    ap.add_argument("--mesh-only", action="store_true",
                    help="only generate the XDMF mesh of the level (timed) and exit")
    args = ap.parse_args()

    geometry, fluid = read_case(args.case)
    seconds = {}
    work = os.path.join(args.work, f"level{args.level}")
    seconds["mesh_generation"] = 0.0  # 0: the XDMF files of an earlier run were reused
    if not os.path.exists(os.path.join(work, "facet_ids.json")):
        t = time.perf_counter()
        make_mesh(geometry, args.level, work)
        seconds["mesh_generation"] = time.perf_counter() - t
    if args.mesh_only:
        print(json.dumps({"level": args.level, "seconds": seconds}))
        return 0

    t = time.perf_counter()
    import dolfin as df
    import ufl
    seconds["import_dolfin"] = time.perf_counter() - t
    df.set_log_level(df.LogLevel.WARNING)  # no "Calling FFC just-in-time" lines on stdout
    from petsc4py import PETSc
    PETSc.Sys.pushErrorHandler("traceback")  # PETSc's own reason on stderr (dolfin hides it)

    t = time.perf_counter()
    mesh = df.Mesh()
    with df.XDMFFile(os.path.join(work, "mesh.xdmf")) as f:
        f.read(mesh)
    mvc = df.MeshValueCollection("size_t", mesh, 1)
    with df.XDMFFile(os.path.join(work, "facets.xdmf")) as f:
        f.read(mvc, "facet")
    markers = df.cpp.mesh.MeshFunctionSizet(mesh, mvc)
    with open(os.path.join(work, "facet_ids.json")) as f:
        ids = json.load(f)
    seconds["mesh_read"] = time.perf_counter() - t

    # Function space: FFC compiles the element and dofmap (JIT) and dolfin builds the dofmap.
    t = time.perf_counter()
    W = df.FunctionSpace(mesh, ufl.MixedElement([ufl.VectorElement("P", mesh.ufl_cell(), 2),
                                                 ufl.FiniteElement("P", mesh.ufl_cell(), 1)]))
    seconds["function_space"] = time.perf_counter() - t

    rho, mu = float(fluid["rho"]), float(fluid["mu"])
    viscous = args.viscous or fluid.get("viscous_form", "symmetric")
    w = df.Function(W)
    u, p = ufl.split(w)
    v, q = df.TestFunctions(W)
    grad_u = ufl.grad(u) + ufl.grad(u).T if viscous == "symmetric" else ufl.grad(u)
    sigma = -p * ufl.Identity(2) + mu * grad_u
    # Natural outflow: sigma n = 0 (do-nothing for the chosen viscous form).
    F = (rho * ufl.inner(ufl.grad(u) * u, v) + ufl.inner(sigma, ufl.grad(v)) - q * ufl.div(u)) * ufl.dx

    # Parabolic inflow with the case's mean velocity across the inlet's height.
    inlet_y = mesh.coordinates()[np.unique(np.concatenate(
        [df.Facet(mesh, i).entities(0) for i in np.where(markers.array() == ids["inlet"])[0]]))][:, 1]
    y0, y1 = float(inlet_y.min()), float(inlet_y.max())
    bcs = []
    for name in fluid["inflow"]["boundaries"]:
        profile = df.Expression(("6.0*U*(x[1]-y0)*(y1-x[1])/((y1-y0)*(y1-y0))", "0.0"), degree=2,
                                U=float(fluid["inflow"]["mean_velocity"]), y0=y0, y1=y1)
        bcs.append(df.DirichletBC(W.sub(0), profile, markers, ids[name]))
    for name in fluid["no_slip"]:
        bcs.append(df.DirichletBC(W.sub(0), df.Constant((0.0, 0.0)), markers, ids[name]))

    # Residual-form forces: F(w; phi) with phi = e_i on the body, 0 elsewhere, is the
    # integral of sigma n . e_i over the body with n out of the fluid, i.e. minus the force
    # on the body; it converges faster than the surface integral (which only checks it).
    unit = []
    for direction in ((1.0, 0.0), (0.0, 1.0)):
        phi = df.Function(W)
        for name in fluid["body"]:
            df.DirichletBC(W.sub(0), df.Constant(direction), markers, ids[name]).apply(phi.vector())
        unit.append(phi)
    ds = ufl.Measure("ds", domain=mesh, subdomain_data=markers)
    ds_body = sum((ds(ids[name]) for name in fluid["body"][1:]), ds(ids[fluid["body"][0]]))
    traction = -ufl.dot(sigma, ufl.FacetNormal(mesh))  # on the body, n pointing into it

    # Form compilation (FFC JIT; a cache look-up on a warm run): F, its Jacobian, the forces.
    t = time.perf_counter()
    problem = df.NonlinearVariationalProblem(F, w, bcs, ufl.derivative(F, w))
    force_forms = [df.Form(ufl.action(F, phi)) for phi in unit]
    surface_forms = [df.Form(traction[i] * ds_body) for i in range(2)]
    seconds["form_compilation"] = time.perf_counter() - t

    solver = df.NonlinearVariationalSolver(problem)
    newton = solver.parameters["newton_solver"]
    newton["linear_solver"] = args.lu  # "default": dolfin's default direct LU
    newton["convergence_criterion"] = "incremental"
    newton["relative_tolerance"] = args.tolerance
    newton["absolute_tolerance"] = 1e-14
    newton["maximum_iterations"] = 25
    newton["error_on_nonconvergence"] = False

    df.timings(df.TimingClear.clear, [df.TimingType.wall])  # dolfin's timers: the solve only
    t = time.perf_counter()
    iterations, converged = solver.solve()
    seconds["solve"] = time.perf_counter() - t
    # The split of the Newton solve by dolfin's own timers.
    # (Names as list_timings prints them; "LU solver" wraps "PETSc Krylov solver", the
    # KSPSolve of the factorization, so only the inner one is counted.)
    seconds["solve_assembly"] = dolfin_timer(["Assemble system", "Build sparsity", "Init tensor"])
    seconds["solve_lu"] = dolfin_timer(["PETSc Krylov solver"])

    t = time.perf_counter()
    drag, lift = (-df.assemble(f) for f in force_forms)
    drag_surface, lift_surface = (df.assemble(f) for f in surface_forms)
    seconds["forces"] = time.perf_counter() - t
    seconds["total_in_process"] = time.perf_counter() - T_START

    # Which package the method resolves to: dolfin's NewtonSolver builds the same
    # PETScLUSolver(comm, method).
    lu_backend = df.PETScLUSolver(mesh.mpi_comm(), args.lu).ksp().getPC().getFactorSolverType()

    ref = fluid["reference"]
    out = {
        "solver": "dolfin P2-P1 Newton",
        "level": args.level,
        "cells": mesh.num_cells(),
        "vertices": mesh.num_vertices(),
        "dofs": W.dim(),
        "dofs_u": W.sub(0).dim(),
        "dofs_p": W.sub(1).dim(),
        "newton_iterations": int(iterations),
        "converged": bool(converged),
        "viscous_form": viscous,
        "drag": drag,
        "lift": lift,
        "drag_error": drag / ref["drag"] - 1.0,
        "lift_error": lift / ref["lift"] - 1.0,
        "drag_surface": drag_surface,
        "lift_surface": lift_surface,
        "lu_backend": "PETSc " + str(lu_backend),
        "dolfin": df.__version__,
        "seconds": {k: round(s, 4) for k, s in seconds.items()},
    }
    print(json.dumps(out))
    return 0 if converged else 1


if __name__ == "__main__":
    sys.exit(main())
