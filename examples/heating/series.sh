#!/usr/bin/env bash
# The experiment's temperature series on the layer: T_hold = 90, 95, 100, 105 and
# 110 C, heated at 15 C/min from 90 C, held 180 s with quench runs branching off
# after 20 and 60 s (run.sh), two 1-rank cases at a time; then the table and the
# plot (tools/heating_series.py). A case whose three quenched CSVs are complete is
# not run again (--force: run all).
# usage: series.sh [--lmp PATH] [--out DIR] [--jobs N] [--force] [--temperatures "T..."]
#                  [-- extra LAMMPS -var settings for every case, e.g. -var dt 2e-4]
# Writes OUT/heating_T<T>*.csv, OUT/series.csv (table), OUT/series.png. OUT/series_settings
# records the time step and the extra settings: cases made with others are not mixed in.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
lmp=$top/build/lmp out=$here/out jobs=2 force=0 temps="110 105 100 95 90" extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --lmp) lmp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --force) force=1; shift ;;
    --temperatures) temps=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "ERROR: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
# the settings of these cases: in.heating's time step and the extra settings
stamp="dt $(awk '$1 == "variable" && $2 == "dt" {print $4}' "$here/in.heating") | ${extra[*]}"
if [ "$force" = 0 ] && ls "$out"/heating_T*.csv > /dev/null 2>&1 &&
   [ "$(cat "$out/series_settings" 2> /dev/null)" != "$stamp" ]; then
  echo "ERROR: series.sh: $out holds cases made with other settings" \
    "($(cat "$out/series_settings" 2> /dev/null || echo unrecorded)): use another --out, or --force" >&2
  exit 2
fi
echo "$stamp" > "$out/series_settings"
# the packing first (once), so that concurrent cases do not both deposit it
bash "$top/examples/layer/run.sh" --lmp "$lmp" --np "$jobs" --deposit-only
complete() {    # the quench of the main run and of both branches reached 50 C
  for f in "$out/heating_T$1.csv" "$out/heating_T$1_hold20.csv" "$out/heating_T$1_hold60.csv"; do
    [ -f "$f" ] && tail -1 "$f" | awk -F, '{exit !($2 < 50.01)}' || return 1
  done
}
todo=()
for T in $temps; do
  if [ "$force" = 0 ] && complete "$T"; then echo "[series] T_hold = $T C: done before, kept"
  else todo+=("$T"); fi
done
begin=$(date +%s)
if [ ${#todo[@]} -gt 0 ]; then
  echo "[series] running T_hold = ${todo[*]} C, $jobs at a time (progress: thermo lines)"
  printf '%s\n' "${todo[@]}" |
    xargs -P "$jobs" -I{} bash "$here/run.sh" --lmp "$lmp" --out "$out" --np 1 --T-hold {} -- "${extra[@]}"
fi
echo "[series] cases: $(($(date +%s) - begin)) s wall time"
/usr/bin/python3 "$top/tools/heating_series.py" --dir "$out" --out "$out/series" \
  --layer "$top/examples/layer/reference/layer_n1.csv" $temps
