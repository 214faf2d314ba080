#!/usr/bin/env bash
# The paper's sintered layer: deposit (once per seed), sinter, plot.
# usage: run.sh [options]
#   --lmp PATH       LAMMPS binary (default: build/lmp of this project)
#   --out DIR        output folder (default: examples/layer/out)
#   --np N           MPI ranks (default: 2)
#   --n N            sintering exponent, 1 (tau_s = 666 s) or 3 (110 h) (default 1)
#   --model M        the sintering law (README.md, "The combined model"):
#                      sinter          the paper's law with exponent n (default)
#                      combined        surface forces and viscous flow at once
#                                      (sinter/combined: n = 1 plus the adhesion-driven
#                                      n_a = 3 law, the paper's two fits)
#                      combined-growth the same, with radii that grow at constant volume
#                                      (fix sinter/grow, modified Frenkel rate)
#                      growth          the viscous law alone (n = 1) with radii that grow
#                                      at constant volume, at the modified Frenkel rate
#   --limit L        the fully sintered limit (README.md, "The fully sintered limit"):
#                      phi     delta_p = phi r_p for every contact (default, the paper's)
#                      volume  a contact stops once a particle fills its Voronoi cell
#                              (fix sinter/grow volume; --model growth or combined-growth);
#                              _volume appended to the run name
#   --t-end T        simulated sintering time in s (default 180)
#   --natoms N, --L L, --seed S   packing size, box edge (m), seed (default 2178, 60e-6, 4271)
#   --tc-scale S     collision time / 5 ms, for deposition and sintering (default 1);
#                    the time steps scale with it
#   --dt DT          time step of the sintering run (default 5e-4 x tc-scale)
#   --setup S        the layer during sintering (README.md, "The controls"):
#                      free         box follows the in-plane stress to zero, frictionless
#                                   (default: the paper's Figure 5)
#                      substrate    box width fixed, friction (a film held by its
#                                   substrate, as in the experiment)
#                      stress-free  box follows the in-plane stress, friction
#                      frictionless box width fixed, frictionless
#                      viscous      box width fixed, hot necks that flow (tangential
#                                   and rolling neck/viscous: a held film whose necks
#                                   shear and bend viscously)
#   --name NAME      run name (default layer_n<N>, layer_combined, layer_combined_growth;
#                    _<S> appended for another set-up);
#                    extra -var settings after --
#   --press P        the deposit dried from a dispersion: a flat plate presses its top at
#                    the capillary pressure P (Pa) before sintering (in.deposit -var press;
#                    default 0: none); _pressP appended to the packing's file name
#   --deposit-only   deposit the packing (if OUT has none yet) and stop: for the
#                    examples that start from this packing (examples/heating)
# Writes OUT/NAME.csv (time series), OUT/NAME.dump (trajectory), OUT/NAME.png
# (picture), OUT/log.NAME and OUT/layer.png (x/r_p vs t with Frenkel curves).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
default_setup=free
deposit_only=0
model=sinter
limit=phi
press=0
lmp=$top/build/lmp out=$here/out np=2 n=1 t_end=180 natoms=2178 L=60e-6 seed=4271 name="" tc=1.0 dt_set="" setup=$default_setup
while [ $# -gt 0 ]; do
  case "$1" in
    --lmp) lmp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --n) n=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --t-end) t_end=$2; shift 2 ;;
    --natoms) natoms=$2; shift 2 ;;
    --L) L=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    --tc-scale) tc=$2; shift 2 ;;
    --dt) dt_set=$2; shift 2 ;;
    --setup) setup=$2; shift 2 ;;
    --limit) limit=$2; shift 2 ;;
    --press) press=$2; shift 2 ;;
    --deposit-only) deposit_only=1; shift ;;
    --) shift; break ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
case $setup in
  free) setup_vars=(-var lateral free -var friction no) ;;
  substrate) setup_vars=(-var lateral fixed -var friction yes) ;;
  stress-free) setup_vars=(-var lateral free -var friction yes) ;;
  frictionless) setup_vars=(-var lateral fixed -var friction no) ;;
  viscous) setup_vars=(-var lateral fixed -var friction viscous) ;;
  *) echo "ERROR: unknown --setup $setup (free, substrate, stress-free, frictionless or viscous)" >&2; exit 2 ;;
esac
case $model in
  sinter) model_vars=(-var model sinter -var growth no); base=layer_n$n ;;
  combined) model_vars=(-var model combined -var growth no); base=layer_combined ;;
  combined-growth) model_vars=(-var model combined -var growth yes); base=layer_combined_growth ;;
  growth) model_vars=(-var model combined -var growth yes -var tau_a NULL -var n_a NULL); base=layer_growth ;;
  *) echo "ERROR: unknown --model $model (sinter, combined, combined-growth or growth)" >&2; exit 2 ;;
esac
case $limit in
  phi) ;;
  volume)
    case $model in
      growth | combined-growth) model_vars+=(-var limit volume); base=${base}_volume ;;
      *) echo "ERROR: --limit volume needs radii that grow (--model growth or combined-growth)" >&2; exit 2 ;;
    esac ;;
  *) echo "ERROR: unknown --limit $limit (phi or volume)" >&2; exit 2 ;;
esac
if [ "$model" != sinter ] && [ "$n" != 1 ]; then
  echo "ERROR: --model $model has the viscous law n = 1 (got --n $n)" >&2; exit 2
fi
if [ "$setup" = "$default_setup" ]; then name=${name:-$base}; else name=${name:-${base}_$setup}; fi
python=/usr/bin/python3
case $lmp in */*) lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp") ;; esac   # the scripts change folder
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
run() { if [ "$np" -gt 1 ]; then mpirun -np "$np" "$lmp" "$@"; else "$lmp" "$@"; fi; }

mkdir -p "$out"
cd "$out"
dt_dep=$(awk -v s="$tc" 'BEGIN {print 1.5e-4 * s}')
dt=${dt_set:-$(awk -v s="$tc" 'BEGIN {print 5.0e-4 * s}')}
tag=${natoms}_${seed}
[ "$tc" = "1.0" ] || tag=${tag}_tc$tc
[ "$press" = 0 ] || tag=${tag}_press$press
restart=layer_${tag}.restart
if [ ! -f "$restart" ]; then
  echo "[layer] depositing $natoms particles (seed $seed) -> $out/$restart"
  run -in "$here/in.deposit" -log log.deposit_$tag -screen none \
    -var potentials "$top/potentials" -var natoms "$natoms" -var L "$L" -var seed "$seed" \
    -var restart "$restart" -var tc_scale "$tc" -var dt "$dt_dep" -var press "$press" ||
    { grep -h "^ERROR" log.deposit_$tag >&2 || true; exit 1; }
  grep "^pressed\|^deposited" log.deposit_$tag
fi
[ "$deposit_only" = 1 ] && exit 0
echo "[layer] sintering, $model law, n = $n ($setup set-up) for $t_end s on $np rank(s) -> $out/$name.csv (progress: thermo lines)"
start=$(date +%s)
run -in "$here/in.sinter" -log log.$name -var potentials "$top/potentials" -var restart "$restart" \
  -var n "$n" -var t_end "$t_end" -var name "$name" -var tc_scale "$tc" -var dt "$dt" \
  "${setup_vars[@]}" "${model_vars[@]}" "$@" |
  bash "$top/tools/thermo_lines.sh"
echo "[layer] $name: $(( $(date +%s) - start )) s wall time"
# Figure 5 from the layer runs present (layer_n*.csv, layer_combined*.csv), else from
# this run; the reference runs (examples/layer/reference) of the two set-ups and of
# the other laws where not run here
# (ls fails when one pattern matches nothing: the matches alone, once each)
csvs=$( (ls layer_n*.csv layer_combined*.csv 2> /dev/null || true) | sort -u)
[ -n "$csvs" ] || csvs="$name.csv"
refs=()
for r in layer_n1 layer_n1_substrate layer_n3 layer_combined layer_combined_growth; do
  [ -f "$r.csv" ] || refs+=(--reference "$here/reference/$r.csv")
done
"$python" "$top/tools/plot_layer.py" --out layer.png $csvs "${refs[@]}"
