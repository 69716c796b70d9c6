#!/usr/bin/env bash
# Installs every Debian package fsilab needs. Idempotent and non-interactive:
# packages already present are skipped by apt-get itself.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  trilinos-all-dev libopenmpi-dev openmpi-bin
  libsundials-dev libhdf5-openmpi-dev libeigen3-dev
  libgmsh-dev gmsh
  libgtest-dev googletest
  libcli11-dev libfmt-dev nlohmann-json3-dev libyaml-cpp-dev libmetis-dev libsuitesparse-dev libopenblas0-serial
  python3 python3-matplotlib python3-h5py python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
