#!/usr/bin/env bash
# The experiment's heating protocol on the paper's layer: heat at 15 C/min to
# T_hold, hold, quench; from the layer example's deposited packing (deposited
# first if examples/layer has none yet).
# usage: run.sh [options] [-- extra LAMMPS -var settings]
#   --lmp PATH         LAMMPS binary (default: build/lmp of this project)
#   --out DIR          output folder (default: examples/heating/out)
#   --packing DIR      folder of the deposited packing (default: examples/layer/out)
#   --natoms N, --L L, --seed S   the packing (default 2178, 60e-6, 4271: the layer
#                      example's)
#   --np N             MPI ranks (default: 1; the series runs two cases at once)
#   --T-hold C         hold temperature in C (default 110)
#   --hold S           holding time in s (default 180)
#   --branches "H..."  holding times (s, below --hold) at which a restart file is
#                      written and a quench run branches off (default "20 60"; "" none)
#   --start C          start of the heating ramp in C (default 90, README.md says why)
#   --rate R           heating rate in K/s (default 0.25 = 15 C/min)
#   --quench-rate R    cooling rate in K/s (default 5), down to 50 C (no sintering below)
#   --mode M           stage (default: every particle at the stage temperature) or
#                      conduction (heat flows from the base wall through the contacts)
#   --heat-scale S     conduction: heat capacity x S (default 100, README.md)
#   --model M          sinter (default: the radii stay fixed) or growth (radii that
#                      grow at constant volume, fix sinter/grow: the modified Frenkel rate)
#   --limit L          phi (default: every contact stops at phi r_p, the paper's) or
#                      volume (a contact stops once a particle fills its Voronoi cell;
#                      needs --model growth); examples/layer/README.md has both
#   --name NAME        run name (default heating_T<T-hold>[_growth][_volume][_conduction])
# Writes OUT/NAME.csv (the full protocol), OUT/NAME_hold<H>.csv (quench after H s),
# OUT/log.NAME*, OUT/NAME.png (against time and temperature).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
lmp=$top/build/lmp out=$here/out packing=$top/examples/layer/out np=1 T_hold=110 hold=180
natoms=2178 L=60e-6 seed=4271 branches="20 60" start=90 rate=0.25 quench_rate=5 mode=stage heat_scale=100 name="" model=sinter limit=phi
while [ $# -gt 0 ]; do
  case "$1" in
    --lmp) lmp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --packing) packing=$2; shift 2 ;;
    --natoms) natoms=$2; shift 2 ;;
    --L) L=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --T-hold) T_hold=$2; shift 2 ;;
    --hold) hold=$2; shift 2 ;;
    --branches) branches=$2; shift 2 ;;
    --start) start=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --quench-rate) quench_rate=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --heat-scale) heat_scale=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --limit) limit=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    -h | --help) sed -n '2,/^set -euo/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
    --) shift; break ;;
    *) echo "ERROR: unknown option $1" >&2; exit 2 ;;
  esac
done
case $mode in stage | conduction) ;; *) echo "ERROR: unknown --mode $mode (stage or conduction)" >&2; exit 2 ;; esac
case $model in
  sinter) model_vars=(-var growth no) ;;
  growth) model_vars=(-var growth yes) ;;
  *) echo "ERROR: unknown --model $model (sinter or growth)" >&2; exit 2 ;;
esac
case $limit in
  phi) ;;
  volume) [ "$model" = growth ] || { echo "ERROR: --limit volume needs radii that grow (--model growth)" >&2; exit 2; }
    model_vars+=(-var limit volume) ;;
  *) echo "ERROR: unknown --limit $limit (phi or volume)" >&2; exit 2 ;;
esac
nb=0
for h in $branches; do
  awk -v h="$h" -v H="$hold" 'BEGIN {exit !(h > 0 && h < H)}' ||
    { echo "ERROR: --branches: $h must lie between 0 and --hold $hold" >&2; exit 2; }
  nb=$((nb + 1))
done
[ "$nb" -le 2 ] || { echo "ERROR: --branches: at most two holding times" >&2; exit 2; }
read -r h1 h2 _ <<< "$branches 1e9 1e9"
if [ -z "$name" ]; then
  name=heating_T$T_hold
  [ "$model" = sinter ] || name=${name}_$model
  [ "$limit" = phi ] || name=${name}_$limit
  [ "$mode" = stage ] || name=${name}_$mode
fi
python=/usr/bin/python3
case $lmp in */*) lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp") ;; esac
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
run() { if [ "$np" -gt 1 ]; then mpirun -np "$np" "$lmp" "$@"; else "$lmp" "$@"; fi; }
K() { awk -v c="$1" 'BEGIN {printf "%.2f", c + 273.15}'; }

bash "$top/examples/layer/run.sh" --lmp "$lmp" --out "$packing" --np "$np" --deposit-only \
  --natoms "$natoms" --L "$L" --seed "$seed"
mkdir -p "$out"
packing=$(cd "$packing" && pwd)
cd "$out"
common=(-var potentials "$top/potentials" -var mode "$mode" -var T_start "$(K "$start")"
  -var T_hold "$(K "$T_hold")" -var rate "$rate" -var quench_rate "$quench_rate"
  -var heat_scale "$heat_scale" "${model_vars[@]}")
echo "[heating] $name: $mode, $start -> $T_hold C at $rate K/s, hold $hold s, quench at" \
  "$quench_rate K/s, $np rank(s) -> $out/$name.csv (progress: thermo lines)"
begin=$(date +%s)
run -in "$here/in.heating" -log "log.$name" -var restart "$packing/layer_${natoms}_$seed.restart" \
  -var name "$name" -var hold "$hold" -var h1 "$h1" -var h2 "$h2" "${common[@]}" "$@" |
  bash "$top/tools/thermo_lines.sh" --prefix "[$name] "
for h in $branches; do
  echo "[heating] $name: quench after $h s of holding -> $out/${name}_hold$h.csv"
  run -in "$here/in.heating" -log "log.${name}_hold$h" -var phase quench \
    -var restart "${name}_hold$h.restart" -var name "${name}_hold$h" "${common[@]}" "$@" |
    bash "$top/tools/thermo_lines.sh" --prefix "[${name}_hold$h] "
done
echo "[heating] $name: $(($(date +%s) - begin)) s wall time"
"$python" "$top/tools/plot_heating.py" --out "$name.png" "$name.csv"
