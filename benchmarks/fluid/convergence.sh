#!/usr/bin/env bash
# Mesh-convergence table of the fluid solver (issue 3): runs each case on each mesh level and
# prints one markdown table (quantities, errors against the reference, DOFs, steps, Newton
# iterations, wall time with its assembly/solve split, time per step per DOF).
#   benchmarks/fluid/convergence.sh BUILD_DIR OUT_DIR "case:levels" ...
# e.g.
#   benchmarks/fluid/convergence.sh build-fluid /tmp/fluid-conv \
#       turek-hron/cfd1:0,1,2,3 turek-hron/cfd2:0,1,2,3 schaefer-turek/2d-1:0,1,2,3
# Extra --set options for every run go in FSILAB_SET (e.g. FSILAB_SET="--set time.end=4").
set -euo pipefail
build=$1; out=$2; shift 2
here=$(cd "$(dirname "$0")" && pwd)
for spec in "$@"; do
  name=${spec%%:*}; levels=${spec#*:}
  for level in ${levels//,/ }; do
    dir="$out/${name//\//_}_L$level"
    # shellcheck disable=SC2086
    "$build/fsilab" run "$name" --level "$level" -o "$dir" --set output.fields=false ${FSILAB_SET:-} \
      > "$dir.log" 2>&1 || echo "  ($name level $level: exit $?, see $dir.log)" >&2
  done
done
/usr/bin/python3 "$here/table.py" "$out"
