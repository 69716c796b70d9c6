#!/bin/sh
# The unified continuum's linear solves: the direct solve against GMRES with ILU(0..2), with
# MueLu and with Teko's SIMPLEC on the (u, p) blocks (GMRES(50), and GMRES(200) for ILU(1)
# and Teko, since restarts cost the long solves most), on the same FSI3 window (level 1, dt 0.001 s, the first 20 steps), one compare
# directory with one variant per solver, then its table (linear_per_step is Krylov
# iterations per step; the summaries also hold the solve phase's seconds).
#
#   benchmarks/unified/linear_solvers.sh [FSILAB] [DIR]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/compare/unified-linear-solvers}
krylov="--set solver.type=krylov --set solver.tolerance=1e-8 --set solver.max_iterations=3000"
for solver in "--set solver.type=direct" \
              "$krylov --set solver.fill_level=0" "$krylov --set solver.fill_level=1" \
              "$krylov --set solver.fill_level=2" "$krylov --set solver.preconditioner=MueLu" \
              "$krylov --set solver.preconditioner=Teko --set solver.fill_level=1" \
              "$krylov --set solver.restart=200 --set solver.fill_level=1" \
              "$krylov --set solver.restart=200 --set solver.preconditioner=Teko --set solver.fill_level=1"; do
  # shellcheck disable=SC2086 # the solver's options are words on purpose
  "$fsilab" compare turek-hron/fsi3 --strategies unified --levels 1 --dt 0.001 \
    --set time.end=0.02 --set fem.degree=1 --set fluid.stabilization.kappa2=0.1 --set output.fields=false \
    $solver --no-charts -o "$dir"
done
"$fsilab" compare --tabulate "$dir" --no-charts
