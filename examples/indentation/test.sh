#!/usr/bin/env bash
# ctest example_indentation: a shortened indentation. A 300-particle layer in a
# 22 um box (about 5 diameters thick) sintered for 10 and 40 s (n = 1), a 20 um
# tip at 0.5 um/s to 1 um depth and back, 2 MPI ranks; then check_indentation.py.
# Bad settings of in.indent must end in an ERROR.
# usage: test.sh LMP OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$1 out=$2
rm -rf "$out"
bash "$here/run.sh" --lmp "$lmp" --out "$out" --np 2 --natoms 300 --L 22e-6 --ts "10 40" \
  --radius 20e-6 --speed 0.5e-6 --depth 1e-6
/usr/bin/python3 "$here/check_indentation.py" "$out" 10 40

# bad settings end in an ERROR that names them
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for bad in "speed -1e-6" "depth 0" "speed 1e-3"; do
  if "$lmp" -in "$here/in.indent" -log none -var potentials "$here/../../potentials" \
       -var restart "$out/layer/ts_50000.restart" -var name "$out/bad" -var $bad > "$out/bad.log" 2>&1; then
    echo "FAIL -var $bad: in.indent did not stop"; exit 1
  fi
  grep "^ERROR: in.indent" "$out/bad.log" || { echo "FAIL -var $bad: no ERROR line"; cat "$out/bad.log"; exit 1; }
done
echo "ok   bad settings end in an ERROR"
