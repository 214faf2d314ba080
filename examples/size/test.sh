#!/usr/bin/env bash
# ctest example_size: the size series shortened: r = 0.25 and 1.5 um, T_hold = 100
# and 110 C, 300 particles, 20 s hold, one indentation site, two cases at a time;
# the checks of check_size.py; a second call reuses every state (no LAMMPS run);
# a film dried from a dispersion with every option of the cooled test (check_size.py
# --dried); bad settings end in an ERROR.
# usage: test.sh LMP OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
short=(--lmp "$lmp" --out "$out/series" --radii "0.25 1.5" --temps "100 110" --natoms 300
  --sites 1 --hold 20 --jobs 2)
bash "$here/run.sh" "${short[@]}" | tee "$out/first.txt"
/usr/bin/python3 "$here/check_size.py" "$out/series" --hold 20

# everything exists: the second call only summarises
bash "$here/run.sh" "${short[@]}" > "$out/second.txt"
if grep -q "start:" "$out/second.txt"; then
  echo "FAIL: the second call ran cases again"; cat "$out/second.txt"; exit 1
fi
echo "ok: the second call reused every state"

# a film dried from a dispersion, cooled on the substrate, healed, each contact at its
# own yield pressure: r = 1.5 um at 100 C beside the poured one above
dried=(--lmp "$lmp" --out "$out/dried" --radii 1.5 --temps 100 --natoms 300 --sites 1 --hold 20
  --jobs 2 --press capillary --cool-strain 4.5e-3 --heal --yield cavity)
bash "$here/run.sh" "${dried[@]}" > "$out/dried.txt" || { cat "$out/dried.txt"; exit 1; }
/usr/bin/python3 "$here/check_size.py" "$out/dried" --dried "$out/series"

# bad settings
while IFS='|' read -r bad message; do
  case $bad in --out*) ;; *) bad="--out $out/bad $bad" ;; esac
  if bash "$here/run.sh" --lmp "$lmp" $bad > "$out/bad.log" 2>&1; then
    echo "FAIL $bad: run.sh did not stop"; exit 1
  fi
  grep -qF "$message" "$out/bad.log" || { echo "FAIL $bad: no '$message'"; cat "$out/bad.log"; exit 1; }
  echo "ok: $bad -> $message"
done <<CASES
--out $out/series --heal|ERROR: run.sh: $out/series holds cases made with other settings
--sites 4|ERROR: run.sh: --sites must be 1, 2 or 3
--bogus 1|ERROR: run.sh: unknown option --bogus
--limit volume|ERROR: run.sh: --limit volume needs radii that grow (--model growth)
--model fast|ERROR: run.sh: --model sinter or growth, --limit phi or volume (got fast, phi)
--temps 40|must be above T_g - C2_g
--radii -1|radius -1um: must be > 0
--split no|ERROR: run.sh: --split no needs --heat-only
--split maybe --heat-only|ERROR: run.sh: --split must be yes or no, not maybe
--press -1|ERROR: run.sh: --press must be 'capillary' or a number in [0, 1e12), not '-1'
--press dry|ERROR: run.sh: --press must be 'capillary' or a number in [0, 1e12), not 'dry'
--cool-strain 0.05|ERROR: run.sh: --cool-strain must be a number in [0, 0.05), not '0.05'
--yield soft|ERROR: run.sh: --yield is fixed or cavity, not 'soft'
--steps-per-tc 2|ERROR: run.sh: --steps-per-tc must be a number in [4, 1001), not '2'
--out $out/series --steps-per-tc 10|ERROR: run.sh: $out/series holds cases made with other settings
CASES
echo "example_size: all checks passed"
