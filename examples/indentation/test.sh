#!/usr/bin/env bash
# ctest example_indentation: a shortened indentation. A 300-particle layer in a
# 22 um box (about 5 diameters thick) sintered for 10 and 40 s (n = 1), a 20 um
# tip at 0.5 um/s to 1 um depth and back, 2 MPI ranks; then check_indentation.py.
# usage: test.sh LMP OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$1 out=$2
rm -rf "$out"
bash "$here/run.sh" --lmp "$lmp" --out "$out" --np 2 --natoms 300 --L 22e-6 --ts "10 40" \
  --radius 20e-6 --speed 0.5e-6 --depth 1e-6
/usr/bin/python3 "$here/check_indentation.py" "$out" 10 40
