#!/usr/bin/env bash
# ctest example_layer: a shortened layer (300 particles in a 22 um box, about
# 5 diameters thick, 20 s of sintering, 2 MPI ranks) on one packing: n = 1 and
# n = 3 in the default (free) set-up, and n = 1 as a film held by its substrate
# and with a stress-free box but friction; then the checks of check_layer.py.
# usage: test.sh LMP OUTDIR
set -euo pipefail
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
here=$(cd "$(dirname "$0")" && pwd)
lmp=$1 out=$2
rm -rf "$out"
for run in "--n 1" "--n 3" "--n 1 --setup substrate" "--n 1 --setup stress-free"; do
  bash "$here/run.sh" --lmp "$lmp" --out "$out" --np 2 --natoms 300 --L 22e-6 --t-end 20 $run \
    -- -var every 2 -var dump_every 20
done
/usr/bin/python3 "$here/check_layer.py" "$out/layer_n1.csv" "$out/layer_n1.dump" "$out/layer_n3.csv" \
  --constrained "$out/layer_n1_substrate.csv" --stress-free "$out/layer_n1_stress-free.csv" \
  "$out/layer_n1.csv"

# bad set-up settings end in an ERROR that names them
for bad in "lateral loose" "friction maybe" "lateral_tau 0" "lateral_modulus -5"; do
  if "$lmp" -in "$here/in.sinter" -log none -var potentials "$here/../../potentials" \
       -var restart "$out/layer_300_4271.restart" -var name "$out/bad" \
       -var $bad > "$out/bad.log" 2>&1; then
    echo "FAIL -var $bad: in.sinter did not stop"; exit 1
  fi
  grep "^ERROR: in.sinter" "$out/bad.log" || { echo "FAIL -var $bad: no ERROR line"; cat "$out/bad.log"; exit 1; }
done
if bash "$here/run.sh" --lmp "$lmp" --out "$out" --setup loose > "$out/bad.log" 2>&1; then
  echo "FAIL run.sh --setup loose did not stop"; exit 1
fi
grep "^ERROR: unknown --setup" "$out/bad.log" || { echo "FAIL run.sh --setup: no ERROR line"; exit 1; }
# an unstable barostat (time constant far too short) stops the run with an ERROR
if "$lmp" -in "$here/in.sinter" -log none -var potentials "$here/../../potentials" \
     -var restart "$out/layer_300_4271.restart" -var name "$out/bad" \
     -var lateral_tau 0.0005 -var t_end 1 > "$out/bad.log" 2>&1; then
  echo "FAIL lateral_tau 0.0005: the unstable barostat did not stop the run"; exit 1
fi
grep "^ERROR: Fix halt condition for fix-id barostat_unstable" "$out/bad.log" ||
  { echo "FAIL lateral_tau 0.0005: no ERROR line"; cat "$out/bad.log"; exit 1; }
echo "ok   bad set-up settings end in an ERROR"
