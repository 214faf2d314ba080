#!/usr/bin/env bash
# ctest example_figure4: the Figure 4 study shortened: 300 particles of 2 um, the
# unsintered film and one held 5 s at 110 C, a 20 um tip to 1 um with a force limit of
# 0.3 mN (the sintered film reaches it first), two runs at a time; the checks of
# check_figure4.py; a second call reuses every state (no LAMMPS run); bad settings
# end in an ERROR that names them.
# usage: test_figure4.sh LMP OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
short=(--lmp "$lmp" --out "$out/study" --films "unsintered 110" --natoms 300 --hold 5
  --depth 1e-6 --force-limit 3e-4 --speed 1e-6 --tip 20e-6 --jobs 2)
bash "$here/figure4.sh" "${short[@]}" | tee "$out/first.txt"
/usr/bin/python3 "$here/check_figure4.py" "$out/study" 1e-6 3e-4 1e-6 unsintered 110
for f in figure4_cuts.png figure4_force_depth.png; do
  [ -s "$out/study/$f" ] || { echo "FAIL: no $f"; exit 1; }
done

bash "$here/figure4.sh" "${short[@]}" > "$out/second.txt"
if grep -q "start:" "$out/second.txt"; then
  echo "FAIL: the second call ran cases again"; cat "$out/second.txt"; exit 1
fi
echo "ok: the second call reused every state"

# extra in.indent settings after '--' reach the test (before the script's own: LAMMPS
# keeps the first -var of a name), and are part of the test's stamp
bash "$here/figure4.sh" "${short[@]}" --films unsintered -- -var tip_yield cavity > "$out/third.txt"
grep -q "made with other settings: redone" "$out/third.txt" ||
  { echo "FAIL: the test with an extra -var was not redone"; cat "$out/third.txt"; exit 1; }
grep -q "extra -var tip_yield cavity" "$out/study/indent_settings" ||
  { echo "FAIL: the stamp does not hold the extra -var"; exit 1; }
grep -q "^fix *tip all wall/gran/region granular sinter/glass/cavity" "$out/study/log.unsintered" ||
  { echo "FAIL: -var tip_yield cavity did not reach the tip's contact law"; grep "^fix *tip" "$out/study/log.unsintered"; exit 1; }
grep -q "^pair_coeff.* sinter/glass " "$out/study/log.unsintered" ||
  { echo "FAIL: the layer's contacts should keep the fixed yield pressure"; exit 1; }
echo "ok: -- -var tip_yield cavity reached the tip's contacts only, and the stamp"

# bad settings; the last one reuses the study's films and fails in in.indent
while IFS='|' read -r bad message; do
  if bash "$here/figure4.sh" --lmp "$lmp" --natoms 300 --hold 5 --tip 20e-6 --jobs 1 $bad > "$out/bad.log" 2>&1; then
    echo "FAIL $bad: figure4.sh did not stop"; exit 1
  fi
  grep -qF "$message" "$out/bad.log" || { echo "FAIL $bad: no '$message'"; cat "$out/bad.log"; exit 1; }
  echo "ok: $bad -> $message"
done <<CASES
--out $out/bad --force-limit 0|ERROR: figure4.sh: --force-limit must be a number > 0, not '0'
--out $out/bad --force-limit -1e-3|ERROR: figure4.sh: --force-limit must be a number > 0, not '-1e-3'
--out $out/bad --depth 0|ERROR: figure4.sh: --depth must be a number > 0, not '0'
--out $out/bad --speed fast|ERROR: figure4.sh: --speed must be a number > 0, not 'fast'
--out $out/bad --films cold|ERROR: figure4.sh: a film is 'unsintered' or a hold temperature in C, not 'cold'
--out $out/bad --bogus 1|ERROR: figure4.sh: unknown option --bogus
--out $out/study --natoms 400|ERROR: figure4.sh: $out/study holds films of other settings
--out $out/study --press capillary|ERROR: figure4.sh: $out/study holds films of other settings
--out $out/bad --press -1|ERROR: figure4.sh: --press must be 'capillary' or a number >= 0, not '-1'
--out $out/study --films unsintered --depth 1e-3|ERROR: in.indent: depth 1e-3 m reaches the base
CASES
echo "example_figure4: all checks passed"
