#!/bin/sh
# The partitioned strategies on the native root in 3D (issue 23): valves/native-3d on its
# 6.8k-vertex mesh over the valve's first milliseconds, where the leaflets start to move and the
# fluid's added mass on them is largest, under every strategy, into one compare directory; then
# its table (the status column says where a strategy stopped and why: summary.json's cause).
# The partitioned solid is P2 (a P1 leaflet one or two cells thick locks in bending, as in 2D)
# and is the compressible neo-Hookean law of nu 0.49 where the unified leaflet is
# incompressible. The fluid's factorization is kept while its iteration contracts, as in the
# soak, and IQN-ILS keeps the last two steps' columns, as in the Turek-Hron cases. END (default 0.02 s) bounds the window: IQN-ILS costs minutes a step here.
#
#   benchmarks/valves/native_3d_partitioned.sh [FSILAB] [DIR] [END]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/compare/native-3d-partitioned}
end=${3:-0.02}
"$fsilab" compare valves/native-3d --strategies unified,explicit,aitken,iqn-ils \
  --set geometry.parameters.h=0.008 --set geometry.parameters.h_valve=0.003 \
  --set geometry.parameters.h_leaflet=0.0015 --set fem.degree=2 \
  --set fluid.nonlinear.refactor_contraction=0.25 --set coupling.iqn-ils.reused_steps=2 \
  --set output.fields=false \
  --set time.end="$end" --no-charts -j "${JOBS:-1}" -o "$dir"
