#!/usr/bin/env bash
# Indentation of sintered layers: sinter the layer once (examples/layer, n = 1,
# tau_s = 666 s, a restart file every restart-every s), then for each sintering
# time switch sintering off, press the 63.5 um sphere in and withdraw it, and
# compute the reduced modulus (Oliver-Pharr, spherical area function).
# Default: the cooled layer (sinter/glass, potentials/ps_glass_25C_r1.5um.lmp),
# load-controlled as the experiment, t_s = 0 (the deposited, unsintered layer) to
# 180 s, on a 90 um wide layer of 4900 particles. --hot: the 110 C contact law,
# displacement-controlled to 2 um depth, on the paper's 60 um layer (2178).
# usage: run.sh [options] [-- extra -var settings for in.sinter and in.indent,
#        e.g. -- -var psg_py 1e12 for another parameter set; they win over the script's own]
#   --lmp PATH       LAMMPS binary (default: build/lmp of this project)
#   --hot            the 110 C law, depth control (defaults below in brackets)
#   --out DIR        output folder (default: examples/indentation/out [out/hot])
#   --layer DIR      folder of the sintered layer's restart files (default: OUT/layer_NATOMS)
#   --model M        the sintering law of the layer (examples/layer/run.sh --model: sinter,
#                    combined, combined-growth; default sinter, n = 1)
#   --np N           MPI ranks (default: 2)
#   --ts "T1 T2 .."  sintering times in s, 0: unsintered (default: "0 20 40 60 90 120 180"
#                    [20 40 60 90 120 180])
#   --ref T          E_red ratios relative to this t_s (default 20, or the first t_s)
#   --restart-every S  restart cadence of the sintering run in s (default 10;
#                    every sintering time must be a multiple of it)
#   --natoms N, --L L  layer size and box edge (default 4900, 90e-6 [2178, 60e-6])
#   --control C      load or depth (default load [depth])
#   --load P         load control: P_max in N (default 1e-3, the experiment's lowest)
#   --rate R         load control: loading and unloading rate in N/s (default 2e-4)
#   --speed V        depth control: tip speed in m/s (default 0.5e-6)
#   --depth H        depth control: depth at which the tip turns back, m (default 2e-6)
#   --pmax P         depth control: or, if > 0, the force at which it turns back, N
#   --radius R       tip radius, m (default 63.5e-6, the experiment's ruby sphere)
#   --cool-strain E  cooled layer: before the test the particles shrink by E against the
#                    box held at its width (the substrate's constraint during the quench,
#                    E = delta_alpha delta_T, 4.5e-3 for PS on glass; default 0: none)
#   --heal           cooled layer: bond strengths healed with the contact time, sigma_b
#                    (t_h / tau_rep)^(1/4) up to sigma_b (tau_rep = ps_taurep of the set)
#   --yield cavity   cooled layer: each contact flattens at the pressure of Johnson's cavity
#                    for its own E* a / (Y R_eff), 1.1 Y to 3 Y (sinter/glass/cavity, Y = psg_Y;
#                    default fixed: p_y = psg_py at every contact)
#   --press P        the layer deposited as a film dried from a dispersion: its top pressed
#                    at the capillary pressure P (Pa) before sintering (examples/layer/run.sh
#                    --press; default 0: poured)
#   --sites N        indent each state at N >= 2 sites, a grid of ceil(sqrt(N)) columns
#                    over the box (site k at the centre of its cell), and report mean
#                    and standard deviation (default: the box centre alone)
#   --site-list "X,Y .."  the sites as offsets from the box centre in m instead
#   --jobs J         with sites: indentations at a time, one rank each (default: the cores)
# Writes, per sintering time T: OUT/tsT.txt (apex height, force, target force),
# OUT/tsT_fd.txt (depth below the top surface, force), OUT/tsT_cut.png (vertical
# cut at the deepest point); and OUT/indentation.csv (E_red table),
# OUT/indentation_ered.png, OUT/indentation_force_depth.png. With sites:
# OUT/tsT_siteK_fd.txt, OUT/sites.csv (per state and site) and OUT/sites_summary.csv
# (per state: mean and standard deviation over the sites, the ratio of the means),
# OUT/sites.png.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
hot=0
for a in "$@"; do [ "$a" = "--" ] && break; [ "$a" = "--hot" ] && hot=1; done
if [ "$hot" = 1 ]; then
  mode=hot control=depth out=$here/out/hot ts="20 40 60 90 120 180" natoms=2178 L=60e-6
else
  mode=glass control=load out=$here/out ts="0 20 40 60 90 120 180" natoms=4900 L=90e-6
fi
lmp=$top/build/lmp layer="" np=2 every=10 ref="" model=sinter sites="" site_list="" jobs=$(nproc)
speed=0.5e-6 depth=2e-6 pmax=0 radius=63.5e-6 load=1e-3 rate=2e-4 cool=0 heal=no yield=fixed press=0
while [ $# -gt 0 ]; do
  case "$1" in
    --hot) shift ;;
    --ref) ref=$2; shift 2 ;;
    --control) control=$2; shift 2 ;;
    --load) load=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --lmp) lmp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --layer) layer=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --ts) ts=$2; shift 2 ;;
    --restart-every) every=$2; shift 2 ;;
    --natoms) natoms=$2; shift 2 ;;
    --L) L=$2; shift 2 ;;
    --speed) speed=$2; shift 2 ;;
    --depth) depth=$2; shift 2 ;;
    --pmax) pmax=$2; shift 2 ;;
    --radius) radius=$2; shift 2 ;;
    --cool-strain) cool=$2; shift 2 ;;
    --heal) heal=yes; shift ;;
    --yield) yield=$2; shift 2 ;;
    --press) press=$2; shift 2 ;;
    --sites) sites=$2; shift 2 ;;
    --site-list) site_list=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "ERROR: run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
python=/usr/bin/python3
# options checked before anything runs (in.indent and in.deposit check them again)
case $yield in fixed | cavity) ;; *) echo "ERROR: run.sh: --yield is fixed or cavity, not '$yield'" >&2; exit 2 ;; esac
"$python" -c "import sys; sys.exit(0 if float('$press') >= 0 else 1)" 2>/dev/null ||
  { echo "ERROR: run.sh: --press must be a pressure >= 0 in Pa, not '$press'" >&2; exit 2; }
if [ -n "$sites" ] || [ -n "$site_list" ]; then
  # the site offsets (m) from the box centre, one "x y" per line; tools/indentation_sites.py
  # checks them (at least 2, each inside the box)
  offsets=$("$python" "$top/tools/indentation_sites.py" grid --L "$L" --sites "${sites:-0}" \
    --site-list "$site_list") || exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
ptag=""; [ "$press" = 0 ] || ptag=_press$press
layer=${layer:-$out/layer_$natoms$ptag}
mkdir -p "$layer"
layer=$(cd "$layer" && pwd)    # the runs below change folder
case $lmp in */*) lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp") ;; esac   # the scripts change folder
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
run() { if [ "$np" -gt 1 ]; then mpirun -np "$np" "$lmp" "$@"; else "$lmp" "$@"; fi; }
# the films' sintering step: that of the series' reference films (README.md, "Time step"),
# not in.sinter's default 5e-4 s; restart files are NAME_<step>
dt=2.0e-4
step() { awk -v t="$1" -v dt="$dt" 'BEGIN {printf "%d", t / dt + 0.5}'; }
# the state after t s of sintering; t = 0: the deposited layer (examples/layer, seed 4271)
state() { if [ "$1" = 0 ]; then echo "$layer/layer_${natoms}_4271$ptag.restart"; else echo "$layer/ts${ptag}_$(step "$1").restart"; fi; }

# in.indent's settings of this call, for the state after $1 s of sintering (the array
# indent_args)
indent_vars() {
  indent_args=(-var potentials "$top/potentials" -var restart "$(state "$1")" -var mode "$mode"
    -var control "$control" -var speed "$speed" -var depth "$depth" -var pmax "$pmax"
    -var load "$load" -var rate "$rate" -var R "$radius" -var cool_strain "$cool" -var heal "$heal" -var yield "$yield")
}
# the E_red ratios refer to t_s = 20 s if it is in the list, else to the first
[ -n "$ref" ] || case " $ts " in *" 20 "*) ref=20 ;; *) ref=${ts%% *} ;; esac

# each state at each site, $jobs at a time on one rank each; a curve that exists with
# the same settings, sites and layer (OUT/sites_settings) is reused
indent_sites() {
  local stamp="mode $mode control $control load $load rate $rate speed $speed depth $depth pmax $pmax radius $radius cool $cool heal $heal natoms $natoms L $L model $model layer $layer sites $(echo $offsets) extra $*"
  [ "$yield" = fixed ] || stamp+=" yield $yield"    # (fields of later options only when set)
  [ "$press" = 0 ] || stamp+=" press $press"
  if [ -f sites_settings ] && [ "$(cat sites_settings)" != "$stamp" ]; then
    echo "[indentation] the site curves in $out were made with other settings: redone"
    rm -f ts*_site*_fd.txt
  fi
  echo "$stamp" > sites_settings
  echo "$offsets" > sites_offsets.txt
  trap 'kill $(jobs -p) 2> /dev/null' EXIT
  local t k x y running=0 failed=0 curves=()
  for t in $ts; do
    k=0
    while read -r x y; do
      k=$((k + 1))
      curves+=("$t:$k=ts${t}_site${k}_fd.txt")
      [ -f "ts${t}_site${k}_fd.txt" ] && continue
      (
        name=ts${t}_site$k t0=$(date +%s)
        indent_vars "$t"
        "$lmp" -in "$here/in.indent" -log "log.$name" -screen none "$@" "${indent_args[@]}" -var name "$name" \
          -var x_off "$x" -var y_off "$y" > /dev/null &&
          "$python" "$top/tools/indentation.py" depth "$name.txt" "${name}_start.dump" "${name}_fd.txt" > /dev/null ||
          { echo "ERROR: run.sh: t_s = $t s, site $k failed (log.$name in $out)" >&2
            grep -h "^ERROR" "log.$name" >&2 || true; exit 1; }
        echo "[indentation] t_s = $t s, site $k ($x, $y m): $(( $(date +%s) - t0 )) s wall time"
      ) &
      running=$((running + 1))
      if [ "$running" -ge "$jobs" ]; then wait -n || failed=$((failed + 1)); running=$((running - 1)); fi
    done <<< "$offsets"
  done
  while [ "$running" -gt 0 ]; do wait -n || failed=$((failed + 1)); running=$((running - 1)); done
  trap - EXIT
  [ "$failed" = 0 ] || { echo "ERROR: run.sh: $failed site run(s) failed (log.ts*_site* in $out)" >&2; exit 1; }
  "$python" "$top/tools/indentation_sites.py" summary --radius "$radius" --ref "$ref" --out sites \
    --offsets sites_offsets.txt --L "$L" "${curves[@]}"
}

tmax=0
for t in $ts; do
  awk -v t="$t" -v e="$every" 'BEGIN {r = t / e; exit (r == int(r)) ? 0 : 1}' ||
    { echo "ERROR: sintering time $t s is not a multiple of --restart-every $every s" >&2; exit 2; }
  tmax=$(awk -v a="$tmax" -v b="$t" 'BEGIN {print (b > a) ? b : a}')
done
if [ ! -f "$(state "$tmax")" ] || [ ! -f "$(state 0)" ]; then
  echo "[indentation] sintering the layer for $tmax s (restart files every $every s) in $layer"
  only=(); [ "$tmax" = 0 ] && only=(--deposit-only)
  bash "$top/examples/layer/run.sh" --lmp "$lmp" --out "$layer" --np "$np" --natoms "$natoms" --L "$L" \
    --n 1 --model "$model" --setup substrate --t-end "$tmax" --dt "$dt" --name "ts$ptag" --press "$press" "${only[@]}" -- -var restart_every "$every" \
    -var dump_every "$tmax" "$@"
fi

cd "$out"
[ -n "${offsets:-}" ] && { indent_sites "$@"; exit 0; }
curves=()
for t in $ts; do
  name=ts$t
  if [ "$control" = load ]; then
    echo "[indentation] t_s = $t s ($mode): load to $load N at $rate N/s, hold, unload -> $out/${name}_fd.txt"
  else
    echo "[indentation] t_s = $t s ($mode): tip at $speed m/s to $depth m (or $pmax N, if > 0) and back -> $out/${name}_fd.txt"
  fi
  start=$(date +%s)
  indent_vars "$t"
  run -in "$here/in.indent" -log "log.$name" "$@" "${indent_args[@]}" -var name "$name" |
    bash "$top/tools/thermo_lines.sh"
  "$python" "$top/tools/indentation.py" depth "$name.txt" "${name}_start.dump" "${name}_fd.txt"
  zs=$(sed -n 's/.*z_s = \([^ ]*\) m:.*/\1/p' "${name}_fd.txt")
  "$python" "$top/tools/indentation.py" cut "${name}_deepest.dump" "$name.txt" "${name}_cut.png" \
    --surface "$zs" --start "${name}_start.dump" --title "t_s = $t s: vertical cut through the tip axis at the deepest point"
  echo "[indentation] $name: $(( $(date +%s) - start )) s wall time"
  curves+=("$t=${name}_fd.txt")
done
"$python" "$top/tools/indentation.py" summary --radius "$radius" --ref "$ref" --out indentation "${curves[@]}"
