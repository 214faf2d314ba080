#!/usr/bin/env bash
# Check that the package compiles against LAMMPS "4 Jul 2026" (Debian sid's
# lammps 20260704+dfsg), whose GRANULAR API differs from "4 Feb 2025"
# (namespace LAMMPS_NS::Granular_NS, allow_synchronization, numbered
# neighbor-history fix IDs, no atom2cut/radii2cut).
#
#   cmake/check-lammps-newer.sh          compile this package's sources against
#                                        the newer headers, apply cmake/patches
#                                        to the newer tree's files and compile
#                                        those (about a minute)
#   cmake/check-lammps-newer.sh --full   complete build in build-lammps2026/
#                                        and the test suite there
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cache="${LAMMPS_SOURCE_CACHE:-$HOME/.cache/lammps-sinter}"
tree=$(bash "$top/cmake/get-lammps-source.sh" "$cache" "20260704+dfsg" sid \
  "lammps_20260704+dfsg.orig.tar.gz" cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62)
grep -q '"4 Jul 2026"' "$tree/src/version.h" || { echo "unexpected LAMMPS version in $tree"; exit 1; }

if [ "${1:-}" = "--full" ]; then
  cmake -S "$top" -B "$top/build-lammps2026" -DCMAKE_BUILD_TYPE=Release -DLAMMPS_SOURCE_DIR="$tree"
  cmake --build "$top/build-lammps2026" -j"$(nproc)"
  ctest --test-dir "$top/build-lammps2026" --output-on-failure
  exit 0
fi

# headers only: the package's translation units against the newer tree, with
# the generated style headers this needs made empty
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/styles"
for s in gran_sub_mod; do : > "$work/styles/style_$s.h"; done
mpiflags=$(mpicxx --showme:compile)
status=0
for f in "$top"/src/*.cpp; do
  echo "compiling $(basename "$f") against LAMMPS 4 Jul 2026"
  c++ -std=c++17 -fsyntax-only -Wall -Wextra -DLAMMPS_SMALLBIG -DOMPI_SKIP_MPICXX -DMPICH_SKIP_MPICXX $mpiflags \
    -I"$top/src" -I"$tree/src" -I"$tree/src/GRANULAR" -I"$work/styles" "$f" || status=1
done
# the patches of cmake/patches apply to the newer tree: the files they change are
# copied to a stage and patched there by cmake/patch-lammps.cmake (as the build
# does), then compiled against the newer headers
files=$(sed -n 's|^+++ b/\([^[:space:]]*\).*|\1|p' "$top"/cmake/patches/*.patch | sort -u)
for f in $files; do
  mkdir -p "$work/stage/$(dirname "$f")"
  cp "$tree/$f" "$work/stage/$f"
done
if ! out=$(cmake -DLAMMPS_STAGE_DIR="$work/stage" -P "$top/cmake/patch-lammps.cmake" 2>&1); then
  echo "$out"; status=1
fi
if echo "$out" | grep -A8 "Warning"; then
  echo "a staging patch does not apply to LAMMPS 4 Jul 2026"; status=1
else
  echo "the staging patches apply to LAMMPS 4 Jul 2026"
  # granular_model.cpp instantiates every sub-model: its style header lists them
  mkdir -p "$work/styles-patched"
  grep -l '^GranSubModStyle(' "$tree"/src/GRANULAR/gran_sub_mod*.h | sed 's|.*/\(.*\)|#include "\1"|' \
    > "$work/styles-patched/style_gran_sub_mod.h"
  for f in $files; do
    case "$f" in *.cpp) ;; *) continue ;; esac
    echo "compiling patched $f against LAMMPS 4 Jul 2026"
    c++ -std=c++17 -fsyntax-only -DLAMMPS_SMALLBIG -DOMPI_SKIP_MPICXX -DMPICH_SKIP_MPICXX $mpiflags \
      -I"$work/stage/src" -I"$work/stage/src/GRANULAR" -I"$tree/src" -I"$tree/src/GRANULAR" \
      -I"$work/styles-patched" "$work/stage/$f" || status=1
  done
fi
[ $status -eq 0 ] && echo "OK: the package compiles against LAMMPS 4 Jul 2026, and cmake/patches apply to it"
exit $status
