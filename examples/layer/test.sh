#!/usr/bin/env bash
# ctest example_layer: a shortened layer (300 particles in a 22 um box, about
# 5 diameters thick, 20 s of sintering, n = 1 and n = 3, 2 MPI ranks) and the
# checks of check_layer.py.  usage: test.sh LMP OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$1 out=$2
rm -rf "$out"
for n in 1 3; do
  bash "$here/run.sh" --lmp "$lmp" --out "$out" --np 2 --natoms 300 --L 22e-6 --n $n --t-end 20 \
    -- -var every 2 -var dump_every 20
done
/usr/bin/python3 "$here/check_layer.py" "$out/layer_n1.csv" "$out/layer_n1.dump" "$out/layer_n3.csv"
