#!/usr/bin/env bash
# Install what the build, the tests and the tools need, from Debian's archive:
# compilers and CMake, Open MPI, FFTW3, GoogleTest, voro++, Python 3 with numpy and
# matplotlib, xz/dpkg-dev for fetching the LAMMPS source with apt, and patch for
# applying cmake/patches to the staged LAMMPS. Idempotent; as root.
set -euo pipefail
pkgs=(build-essential cmake git ca-certificates xz-utils dpkg-dev
  libopenmpi-dev openmpi-bin libfftw3-dev libgtest-dev
  libpng-dev libjpeg-dev zlib1g-dev
  voro++-dev    # the radical Voronoi cells of fix sinter/grow's volume rule (LAMMPS's VORONOI package)
  libyaml-dev libgmock-dev    # LAMMPS's unittest/granular DEM driver (tests/granular) reads YAML cases and uses GMock
  python3 python3-numpy python3-matplotlib
  patch)    # GNU patch applies cmake/patches/*.patch to the staged LAMMPS (cmake/patch-lammps.cmake)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[install-deps] installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[install-deps] all packages present"
fi
