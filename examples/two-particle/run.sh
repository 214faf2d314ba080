#!/usr/bin/env bash
# Run the two-particle example, viscous (n = 1, tau_s = 666 s) and surface
# (n = 3, tau_s = 110 h) sintering, and check both against the closed form; then
# the pair with radius growth (in.pokluda) against the modified Frenkel curve.
# usage: run.sh [LMP] [OUTDIR] [PYTHON]   (defaults: build/lmp, examples/two-particle/out)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${1:-$here/../../build/lmp}
out=${2:-$here/out}
python=${3:-/usr/bin/python3}
mkdir -p "$out"
cd "$out"
for case in "1 666" "3 396000"; do
  set -- $case
  name=two-particle.n$1
  "$lmp" -in "$here/in.two-particle" -log log.$name -screen none -var n "$1" -var tau_s "$2" \
    -var out $name.dat
  tail -n 4 log.$name | head -n 1
  "$python" "$here/compare.py" $name.dat --n "$1" --tau-s "$2" --png $name.png
done
# radius growth at constant volume: the modified Frenkel curve (Pokluda), and the
# control without growth
for case in "1 yes pokluda" "0 no pokluda_control"; do
  set -- $case
  "$lmp" -in "$here/in.pokluda" -log log.$3 -screen none -var growth "$1" -var grow "$2" -var out $3.dat
  tail -n 4 log.$3 | head -n 1
done
"$python" "$here/pokluda.py" pokluda.dat --control pokluda_control.dat --png pokluda.png
echo "results in $out: two-particle.n1.dat/.png/log (n = 1), two-particle.n3.* (n = 3), pokluda.* (growth)"
