#!/usr/bin/env bash
# Configure (first time) and build LAMMPS with the sinter package into build/.
# Extra arguments go to the first cmake call, e.g. -DLAMMPS_SOURCE_DIR=/path/to/lammps
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
if [ ! -f build/CMakeCache.txt ] || [ $# -gt 0 ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
fi
cmake --build build -j"$(nproc)"
