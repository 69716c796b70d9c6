#!/bin/sh
# The native root in 3D through the first systole (issue 23): valves/native-3d under the
# unified solver on two meshes, the quick one (about 11k vertices) on one rank and the case's
# default (about 33k; the paper's coarsest is 37,631) on two, each to END seconds; then the
# history chart and the snapshots of each run, and the mesh study's table of the contact time
# and the phases (benchmarks/valves/mesh_study.py, stdout). Further options go to both runs
# (the case's leaflets are 20 kPa with their cells' volume held; at 100 kPa they then never
# close: benchmarks/RESULTS.md, "The leaflets keep their volume").
# A stopped run resumes from its last checkpoint: rerun with RESUME=1.
#
#   benchmarks/valves/native_3d_systole.sh [FSILAB] [DIR] [END] [--set KEY=VALUE ...]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/valves/native-3d-systole}
end=${3:-0.5}
shift $(($# < 3 ? $# : 3))
charts=$(dirname "$0")/../charts
quick="--set geometry.parameters.h=0.006 --set geometry.parameters.h_valve=0.0025 --set geometry.parameters.h_leaflet=0.0012"

run() {  # run NAME RANKS ARGS...
  name=$1 ranks=$2
  shift 2
  resume=""
  if [ "${RESUME:-0}" = 1 ] && [ -f "$dir/$name/checkpoint.h5" ]; then
    resume="--set unified.restart=$dir/$name/checkpoint.h5"
  fi
  # shellcheck disable=SC2086  # the option lists split on purpose
  mpirun --allow-run-as-root --oversubscribe -np "$ranks" "$fsilab" run valves/native-3d "$@" $resume \
    --set time.end="$end" -o "$dir/$name" || true  # a run that stops still gets its pictures
  /usr/bin/python3 "$charts/valve_history.py" "$dir/$name"
  /usr/bin/python3 "$charts/valve_snapshots_3d.py" "$dir/$name" --phases
}

# shellcheck disable=SC2086
run quick 1 $quick "$@"
run default 2 "$@"
/usr/bin/python3 "$(dirname "$0")/mesh_study.py" "$dir/quick" "$dir/default"
