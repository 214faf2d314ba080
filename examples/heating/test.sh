#!/usr/bin/env bash
# ctest example_heating: the heating protocol on a 300-particle layer (22 um box,
# 1 rank each): 105 -> 110 C and 100 -> 105 C at 0.25 K/s, 6 s hold, quench at
# 5 K/s to 50 C, a quench branching off after 2 s of holding; the same 110 C
# protocol with conduction from the base wall (heat capacity x 300, so that the
# layer lags visibly); the 110 C protocol with radii that grow and the volume rule;
# then the checks of check_heating.py and the bad settings.
# usage: test.sh LMP OUTDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$1 out=$2
rm -rf "$out"
small=(--lmp "$lmp" --out "$out" --packing "$out" --natoms 300 --L 22e-6 --hold 6)
bash "$here/run.sh" "${small[@]}" --T-hold 110 --start 105 --branches 2 --name s110 \
  -- -var every 1 -var thermo_every 5
bash "$here/run.sh" "${small[@]}" --T-hold 105 --start 100 --branches "" --name s105 \
  -- -var every 1 -var thermo_every 5
bash "$here/run.sh" "${small[@]}" --T-hold 110 --start 105 --branches "" --name c110 \
  --mode conduction --heat-scale 300 -- -var every 1 -var thermo_every 5
bash "$here/run.sh" "${small[@]}" --T-hold 110 --start 105 --branches "" --name g110 \
  --model growth --limit volume -- -var every 1 -var thermo_every 5 -var grow_every 2
/usr/bin/python3 "$here/check_heating.py" "$out"

# bad settings end in an ERROR that names them
while IFS='|' read -r bad message; do
  if "$lmp" -in "$here/in.heating" -log none -var potentials "$here/../../potentials" \
       -var restart "$out/layer_300_4271.restart" -var name "$out/bad" $bad > "$out/bad.log" 2>&1; then
    echo "FAIL $bad: in.heating did not stop"; exit 1
  fi
  grep "^$message" "$out/bad.log" || { echo "FAIL $bad: no '$message'"; cat "$out/bad.log"; exit 1; }
done <<'CASES'
-var mode hot|ERROR: in.heating: mode must be stage or conduction
-var phase later|ERROR: in.heating: phase must be all or quench
-var T_hold 350|ERROR: in.heating: need T_start <= T_hold
-var rate 0|ERROR: in.heating: need T_start <= T_hold
-var growth maybe|ERROR: in.heating: growth must be yes or no
-var limit volume|ERROR: in.heating: growth must be yes or no, limit phi or volume, and volume needs growth yes
-var growth yes -var limit cap|ERROR: in.heating: growth must be yes or no, limit phi or volume
CASES
while IFS='|' read -r bad message; do
  if bash "$here/run.sh" "${small[@]}" $bad > "$out/bad.log" 2>&1; then
    echo "FAIL run.sh $bad did not stop"; exit 1
  fi
  grep "^$message" "$out/bad.log" || { echo "FAIL run.sh $bad: no '$message'"; cat "$out/bad.log"; exit 1; }
done <<'CASES'
--mode hot|ERROR: unknown --mode hot
--branches 7|ERROR: --branches: 7 must lie between 0 and --hold 6
--branches 1 2 3|ERROR: unknown option 2
--model fast|ERROR: unknown --model fast
--limit volume|ERROR: --limit volume needs radii that grow
--model growth --limit cap|ERROR: unknown --limit cap
CASES
# series.sh does not mix cases of other settings into a folder (before it runs anything)
mkdir -p "$out/mixed"
cp "$out/s110.csv" "$out/mixed/heating_T110.csv"
for settings in "" "dt 5e-4 | -var dt 2e-4"; do
  if [ -n "$settings" ]; then echo "$settings" > "$out/mixed/series_settings"; fi
  if bash "$here/series.sh" --lmp "$lmp" --out "$out/mixed" --temperatures 110 > "$out/bad.log" 2>&1; then
    echo "FAIL series.sh ran on a folder of other settings ($settings)"; exit 1
  fi
  grep "^ERROR: series.sh: .* holds cases made with other settings" "$out/bad.log" ||
    { echo "FAIL series.sh: no ERROR for other settings"; cat "$out/bad.log"; exit 1; }
done
echo "ok   bad heating settings end in an ERROR"
