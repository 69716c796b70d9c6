#!/usr/bin/env bash
# Installs the Debian packages of the side-by-side benchmark against legacy FEniCS
# (benchmarks/fenics/): dolfin 2019.2 with its Python interface, meshio to hand it the gmsh
# mesh as XDMF, and gmsh's Python API so that the mesh is generated and refined by the same
# gmsh calls fsilab makes. Benchmark-only: neither CI nor scripts/build.sh calls it.
# Idempotent and non-interactive, like scripts/install-deps.sh.
set -euo pipefail

packages=(python3-dolfin python3-meshio python3-gmsh)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-benchmark-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "install-benchmark-deps: installing ${missing[*]}"
$SUDO apt-get update -q
$SUDO apt-get install -y -q "${missing[@]}"
