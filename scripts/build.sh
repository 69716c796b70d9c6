#!/usr/bin/env bash
# Installs the dependencies (if missing) and builds fsilab in ./build (Release).
# Usage: scripts/build.sh [extra cmake configure arguments]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install-deps.sh"
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$top/build" -j"$(nproc)"
