#!/usr/bin/env bash
# Side-by-side cost of fsilab's fluid solver and legacy FEniCS on Turek-Hron CFD1 (fluid
# issue: "faster than legacy FEniCS ... at the same accuracy — measure it side by side in one
# run and record the ratio").
#   benchmarks/fenics/compare_cfd1.sh [FSILAB] [LEVELS] [DOLFIN_LEVELS]
#   e.g. benchmarks/fenics/compare_cfd1.sh build/fsilab "0 1 2"
# FSILAB defaults to build/fsilab, LEVELS to "0 1 2", DOLFIN_LEVELS (the levels dolfin runs,
# to skip one that would take too long) to LEVELS; raw runs go to $OUT (default
# out/fenics-cfd1, emptied first), the table to $TABLE (default
# benchmarks/fenics/cfd1_comparison.md).
# Needs scripts/install-deps.sh --benchmarks (python3-dolfin, python3-meshio, python3-gmsh).
#
# Per level, one after the other so that both see the same machine load:
#   1. fsilab run turek-hron/cfd1 --level L (field output off: dolfin writes none either);
#   2. dolfin, first run: generates the mesh (gmsh + meshio, timed); on the first level it
#      also solves, compiling the forms into an empty cache (the one-time JIT cost, reported
#      apart; the forms do not depend on the mesh, so later levels find them compiled);
#   3. dolfin, second run: the warm one, compared.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
fsilab=${1:-$root/build/fsilab}
levels=${2:-0 1 2}
dolfin_levels=${3:-$levels}
out=${OUT:-$root/out/fenics-cfd1}
table=${TABLE:-$here/cfd1_comparison.md}
py=/usr/bin/python3   # Debian's dolfin is installed for the system Python only

fsilab=$(realpath "$fsilab")   # before the cd below
cd "$root"   # fsilab finds turek-hron/cfd1 under benchmarks/cases
rm -rf "$out"
mkdir -p "$out"
export DIJITSO_CACHE_DIR="$out/dijitso-cache"   # empty: the first dolfin run pays the JIT

now() { date +%s.%N; }
# Runs a command, stdout to $1.json-ish files, and records its wall seconds in $1.command.json.
timed() {
  local name=$1; shift
  local t0 t1
  t0=$(now)
  "$@" > "$out/$name.out" 2> "$out/$name.err" || echo "compare_cfd1: $name failed (exit $?), see $out/$name.err" >&2
  t1=$(now)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "{\"command_seconds\": %.3f}\n", b - a }' > "$out/$name.command.json"
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u +%Y-%m-%dT%H:%MZ)
for L in $levels; do
  echo "compare_cfd1: level $L: fsilab" >&2
  timed "fsilab_L$L" "$fsilab" run turek-hron/cfd1 --level "$L" -o "$out/fsilab_L$L" --set output.fields=false
  mv "$out/fsilab_L$L.out" "$out/fsilab_L$L.log"
  case " $dolfin_levels " in *" $L "*) ;; *) continue ;; esac
  echo "compare_cfd1: level $L: dolfin (mesh [+ JIT] run, then the warm run)" >&2
  mesh_only=(--mesh-only)
  [ -d "$DIJITSO_CACHE_DIR" ] || mesh_only=()   # the first dolfin run: cold JIT
  timed "dolfin_L$L.first" "$py" "$here/cfd1_dolfin.py" --level "$L" --work "$out/meshes" "${mesh_only[@]}"
  mv "$out/dolfin_L$L.first.out" "$out/dolfin_L$L.first.json"
  timed "dolfin_L$L" "$py" "$here/cfd1_dolfin.py" --level "$L" --work "$out/meshes"
  mv "$out/dolfin_L$L.out" "$out/dolfin_L$L.json"
  if ! grep -q '^{' "$out/dolfin_L$L.json"; then
    # PETSc's UMFPACK (32-bit indices) runs out of memory from about 700k P2-P1 DOFs (level
    # 3): keep its error and rerun with MUMPS, which a dolfin user would switch to.
    echo "compare_cfd1: level $L: dolfin's default LU failed; rerunning with --lu mumps" >&2
    mv "$out/dolfin_L$L.err" "$out/dolfin_L$L.default-lu.err"
    mv "$out/dolfin_L$L.json" "$out/dolfin_L$L.default-lu.out"   # UMFPACK reports on stdout
    timed "dolfin_L$L" "$py" "$here/cfd1_dolfin.py" --level "$L" --work "$out/meshes" --lu mumps
    mv "$out/dolfin_L$L.out" "$out/dolfin_L$L.json"
  fi
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

cat > "$out/machine.json" <<JSON
{"cpus": $(nproc), "cpu": "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')",
 "load_before": "$load_before", "load_after": "$load_after", "date": "$started"}
JSON
"$py" "$here/table.py" "$out" > "$table"
echo "compare_cfd1: table in $table" >&2
cat "$table"
