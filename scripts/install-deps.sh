#!/usr/bin/env bash
# Installs every Debian package fsilab needs. Idempotent and non-interactive:
# packages already present are skipped.
#
#   scripts/install-deps.sh               # build, tests and charts (what CI and build.sh run)
#   scripts/install-deps.sh --benchmarks  # also the side-by-side benchmark against legacy
#                                         # FEniCS (benchmarks/fenics/): dolfin 2019.2, meshio
#                                         # to hand it the mesh, gmsh's Python API
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  trilinos-all-dev libopenmpi-dev openmpi-bin
  libsundials-dev libhdf5-openmpi-dev libeigen3-dev
  libgmsh-dev gmsh
  libgtest-dev googletest
  libcli11-dev libfmt-dev nlohmann-json3-dev libyaml-cpp-dev libmetis-dev libsuitesparse-dev libmumps-dev
  libopenblas0-serial libmuparser-dev libnanoflann-dev
  python3 python3-matplotlib python3-h5py python3-numpy
)
benchmark_packages=(python3-dolfin python3-meshio python3-gmsh)

# install_missing LABEL "APT OPTIONS" PACKAGE...: apt-get for those not installed yet.
install_missing() {
  local label=$1 options=$2
  shift 2
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all $# $label packages already installed"
    return
  fi
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "install-deps: installing ${missing[*]}"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  # shellcheck disable=SC2086  # the options are words
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q $options "${missing[@]}"
}

benchmarks=false
case "${1:-}" in
  "") ;;
  --benchmarks) benchmarks=true ;;
  *) echo "install-deps: unknown option '$1' (expected --benchmarks)" >&2; exit 1 ;;
esac

install_missing build --no-install-recommends "${packages[@]}"
if $benchmarks; then
  install_missing benchmark "" "${benchmark_packages[@]}"  # dolfin wants its recommends
fi
