#!/usr/bin/env bash
# Figure 3 of the paper: E_red after 60 s at T_hold = 90..110 C (heating at
# 15 C/min, quench, the cooled indentation) for r = 0.25, 0.5, 0.75, 1.5, 2 um,
# and the surface-force / viscous split of the neck at 110 C (the critical radius).
# For each radius: a parameter set per temperature (tools/make_potentials.py), one
# deposited layer; for each (r, T): heating (examples/heating/in.heating), then
# indentation at SITES sites (examples/indentation/in.indent, load control); at
# 105 and 110 C also the run without viscous sintering (tau_s = 1e30 s). The geometry
# scales with r (tools/size_series.py setup has the rules). Every file that
# exists is reused: a second call only redoes what is missing.
# usage: run.sh [options]
#   --lmp PATH        LAMMPS binary (default: build/lmp of this project)
#   --out DIR         output folder (default: examples/size/out)
#   --jobs N          cases run at once, one rank each (default: the number of cores)
#   --radii "R .."    particle radii in um (default "0.25 0.5 0.75 1.5 2")
#   --temps "T .."    hold temperatures in C (default "90 95 100 105 110")
#   --natoms N        particles per layer (default 1000)
#   --sites N         indentation sites per layer, 1..3 (default 3)
#   --hold S          hold time in s (default 60)
#   --tc S            collision time in s (default 0.01; dt = tc / 25)
#   --steps-per-tc N  time steps per collision time of the heating and the test (default
#                     25: dt = tc / N; the deposit keeps 25, so that the packing is the
#                     same; 10 is 2.5 times the default step)
#   --model M         sinter (default: the radii stay fixed) or growth (radii that grow
#                     at constant volume during heating, fix sinter/grow)
#   --limit L         phi (default, the paper's) or volume (a contact stops once a
#                     particle fills its Voronoi cell; needs --model growth)
#   --split no        skip the runs without viscous sintering at 105 and 110 C (with
#                     --heat-only)
#   --press P         the deposits dried from a dispersion: their top pressed at P Pa
#                     before heating (examples/layer/in.deposit -var press), or
#                     'capillary': at each radius the Laplace pressure of water's menisci
#                     in the pores of the top layer, 12.9 gamma / r (gamma = 0.072 N/m;
#                     default 0: poured)
#   --cool-strain E   before each test the particles shrink by E against the box held at
#                     its width, the substrate's constraint during the quench (in.indent
#                     -var cool_strain; 4.5e-3 for PS on glass; default 0)
#   --heal            bond strengths healed with the contact time (in.indent -var heal)
#   --yield cavity    each contact flattens at the pressure of its own geometry
#                     (in.indent -var yield; default fixed)
#   --heat-only       stop after the heating runs (no indentation, no summary): the
#                     quenched layers OUT/rR/TT_quenched.restart for another test
#                     (examples/indentation/figure4.sh)
# Writes OUT/size.csv (E_red per radius and temperature), OUT/figure3.png,
# OUT/split.csv and OUT/split.png (surface-force and viscous parts at 105 and 110 C), and
# per case OUT/rR/TT.csv (the heating run), OUT/rR/TT_siteK_fd.txt (force-depth).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
python=/usr/bin/python3
lmp=$top/build/lmp out=$here/out jobs=$(nproc) radii="0.25 0.5 0.75 1.5 2"
temps="90 95 100 105 110" natoms=1000 sites=3 hold=60 tc=0.01 steps=25 model=sinter limit=phi
split=yes heat_only=0 press=0 cool=0 heal=no yield=fixed
if [ "${1:-}" = __job ]; then
  # a job of the stages below: the settings come from the main call
  job=1; shift
  lmp=$SIZE_LMP out=$SIZE_OUT natoms=$SIZE_NATOMS hold=$SIZE_HOLD tc=$SIZE_TC steps=$SIZE_STEPS model=$SIZE_MODEL limit=$SIZE_LIMIT
  press=$SIZE_PRESS cool=$SIZE_COOL heal=$SIZE_HEAL yield=$SIZE_YIELD
else
  job=0
fi
while [ $job = 0 ] && [ $# -gt 0 ]; do
  case "$1" in
    --lmp) lmp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --radii) radii=$2; shift 2 ;;
    --temps) temps=$2; shift 2 ;;
    --natoms) natoms=$2; shift 2 ;;
    --sites) sites=$2; shift 2 ;;
    --hold) hold=$2; shift 2 ;;
    --tc) tc=$2; shift 2 ;;
    --steps-per-tc) steps=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --limit) limit=$2; shift 2 ;;
    --split) split=$2; shift 2 ;;
    --press) press=$2; shift 2 ;;
    --cool-strain) cool=$2; shift 2 ;;
    --heal) heal=yes; shift ;;
    --yield) yield=$2; shift 2 ;;
    --heat-only) heat_only=1; shift ;;
    -h|--help) sed -n '2,/^set -e/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "ERROR: run.sh: unknown option $1 (--help lists them)" >&2; exit 2 ;;
  esac
done

# one job: deposit R | heat R T [nosinter] | indent R T SITE (settings in the environment)
if [ $job = 1 ]; then
  what=$1 r=$2
  cd "$out/r$r"
  eval "$("$python" "$top/tools/size_series.py" setup --radius "$r" --natoms "$natoms")"
  # the heating and the test at tc / steps; the deposit always at tc / 25, so that a
  # run at other steps starts from the same packing
  dt=$("$python" -c "print($tc / $steps)") dt_deposit=$("$python" -c "print($tc / 25)")
  t0=$(date +%s)
  echo "[size] start: $* (log in $out/r$r)"
  case $what in
    deposit)
      params=$out/params/ps_90C_r${r}um.lmp
      # (the plate at in.deposit's speed at every r: a slower one at small r would lag)
      P=$press; [ "$press" = capillary ] && P=$("$python" -c "print('%.4g' % (12.9 * 0.072 / ($r * 1e-6)))")
      "$lmp" -in "$top/examples/layer/in.deposit" -log log.deposit -screen none \
        -var potentials "$top/potentials" -var params "$params" -var natoms "$natoms" \
        -var L "$L" -var dt "$dt_deposit" -var restart deposit.restart -var press "$P"
      how=""; [ "$P" = 0 ] || how=", pressed at $P Pa"
      echo "[size] r = $r um: deposited $natoms particles$how, box $L m ($(( $(date +%s) - t0 )) s)" ;;
    heat)
      T=$3 extra=(-var growth no) name=T$3
      # the volume rule checked every 2500 steps (1 s at t_c / 25), as in reference/volume
      [ "$model" = growth ] && extra=(-var growth yes -var limit "$limit"
        -var volume_every "$("$python" -c "print(2500 * $dt)")")
      if [ "${4:-}" = nosinter ]; then extra+=(-var ps_tau1 1e30); name=T${3}_nosinter; fi
      "$lmp" -in "$top/examples/heating/in.heating" -log "log.$name" -screen none \
        -var potentials "$top/potentials" -var params "$out/params/ps_${T}C_r${r}um.lmp" \
        -var restart deposit.restart -var name "$name" -var lateral fixed -var dt "$dt" \
        -var T_start "$("$python" -c "print($T + 273.15 - 10)")" \
        -var T_hold "$("$python" -c "print($T + 273.15)")" -var hold "$hold" \
        -var h1 1e9 -var h2 1e9 "${extra[@]}"
      echo "[size] r = $r um, $T C${4:+ ($4)}: heated, held $hold s, quenched: $(tail -1 "$name.csv" | cut -d, -f5) x/r_p ($(( $(date +%s) - t0 )) s)" ;;
    indent)
      T=$3 k=$4 name=T$3_site$4
      params=$out/params/ps_${T}C_r${r}um.lmp
      off=(${site_offsets[$k]})
      "$lmp" -in "$top/examples/indentation/in.indent" -log "log.$name" -screen none \
        -var potentials "$top/potentials" -var params "$params" -var glass_params "$params" \
        -var restart "T${T}_quenched.restart" -var name "$name" -var dt "$dt" -var R "$R_tip" \
        -var load "$load" -var rate "$rate" -var S_floor "$S_floor" -var v_max "$v_max" \
        -var x_off "${off[0]}" -var y_off "${off[1]}" -var cool_strain "$cool" -var heal "$heal" \
        -var yield "$yield"
      "$python" "$top/tools/indentation.py" depth --disc "$disc" --spacing "$spacing" \
        "$name.txt" "${name}_start.dump" "${name}_fd.txt" > /dev/null
      rm -f "${name}_start.dump" "${name}_deepest.dump"
      echo "[size] r = $r um, $T C, site $k: indented ($(( $(date +%s) - t0 )) s)" ;;
  esac
  exit 0
fi

[ -x "$lmp" ] || { echo "ERROR: run.sh: no LAMMPS binary $lmp (build it first, README.md)" >&2; exit 2; }
case $lmp in */*) lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp") ;; esac
[ "$sites" -ge 1 ] && [ "$sites" -le 3 ] || { echo "ERROR: run.sh: --sites must be 1, 2 or 3" >&2; exit 2; }
case $split/$heat_only in
  yes/* | no/1) ;;
  no/0) echo "ERROR: run.sh: --split no needs --heat-only (the summary's split uses those runs)" >&2; exit 2 ;;
  *) echo "ERROR: run.sh: --split must be yes or no, not $split" >&2; exit 2 ;;
esac
case $model/$limit in
  sinter/phi | growth/phi | growth/volume) ;;
  sinter/volume) echo "ERROR: run.sh: --limit volume needs radii that grow (--model growth)" >&2; exit 2 ;;
  *) echo "ERROR: run.sh: --model sinter or growth, --limit phi or volume (got $model, $limit)" >&2; exit 2 ;;
esac
# a number in [lo, hi), printed in one form (the stamp compares words): in_range NAME VALUE LO HI
in_range() { "$python" -c "import sys; v = float('$2'); print('%g' % v) if $3 <= v < $4 else sys.exit(1)" 2>/dev/null ||
  { echo "ERROR: run.sh: $1 must be ${5:-a number} in [$3, $4), not '$2'" >&2; exit 2; }; }
[ "$press" = capillary ] || press=$(in_range --press "$press" 0 1e12 "'capillary' or a number")
cool=$(in_range --cool-strain "$cool" 0 0.05)
steps=$(in_range --steps-per-tc "$steps" 4 1001)
case $yield in fixed | cavity) ;; *) echo "ERROR: run.sh: --yield is fixed or cavity, not '$yield'" >&2; exit 2 ;; esac
mkdir -p "$out/params"
out=$(cd "$out" && pwd)
# outputs are reused by name: a folder made with other settings is not mixed with these
# (a folder without the file holds the defaults)
# (the steps per collision time only where they are not the default 25)
stamp_of() { echo "press $1 model $model limit $limit natoms $natoms hold $hold tc $tc${5:+ steps $5} | cool $2 heal $3 yield $4"; }
stamp=$(stamp_of "$press" "$cool" "$heal" "$yield" "$([ "$steps" = 25 ] || echo "$steps")")
old=$(stamp_of 0 0 no fixed)
[ -f "$out/settings" ] && old=$(cat "$out/settings")
if [ "$old" != "$stamp" ] && [ -n "$(ls "$out"/r*/*.restart 2> /dev/null)" ]; then
  echo "ERROR: run.sh: $out holds cases made with other settings ($old): use another --out" >&2
  exit 2
fi
echo "$stamp" > "$out/settings"
export SIZE_LMP=$lmp SIZE_OUT=$out SIZE_NATOMS=$natoms SIZE_HOLD=$hold SIZE_TC=$tc SIZE_STEPS=$steps SIZE_MODEL=$model SIZE_LIMIT=$limit
export SIZE_PRESS=$press SIZE_COOL=$cool SIZE_HEAL=$heal SIZE_YIELD=$yield
start=$(date +%s)

# parameter sets: one per radius and temperature (90 C also deposits the layer), made
# again on every call and replaced (in one rename) where they differ: a set kept from an
# older generator may lack a variable the inputs use now
for r in $radii; do
  mkdir -p "$out/r$r"
  for T in $temps 90; do
    f=$out/params/ps_${T}C_r${r}um.lmp
    "$python" "$top/tools/make_potentials.py" --radius="${r}um" --tc "$tc" \
      --t-hold "$hold" --temperature "$("$python" -c "print($T + 273.15)")" --out "$f.new"
    if [ -f "$f" ] && cmp -s "$f" "$f.new"; then rm -f "$f.new"; else
      [ -f "$f" ] && echo "[size] NOTE: parameter set $f made again by the generator (it differed)"
      mv -f "$f.new" "$f"
    fi
  done
done
echo "[size] parameter sets in $out/params; $jobs cases at a time"

# each stage's jobs run $jobs at a time; a job whose output exists is skipped
stage() {
  local list=$1
  if [ -s "$list" ]; then
    xargs -P "$jobs" -L 1 bash "$0" __job < "$list" || { echo "ERROR: run.sh: a case failed (its log.* in $out/r*)" >&2; exit 1; }
  fi
}
jobs_file=$(mktemp); trap 'rm -f "$jobs_file"' EXIT
: > "$jobs_file"
for r in $radii; do [ -f "$out/r$r/deposit.restart" ] || echo "deposit $r" >> "$jobs_file"; done
stage "$jobs_file"
: > "$jobs_file"
for r in $radii; do
  for T in $temps; do [ -f "$out/r$r/T${T}_quenched.restart" ] || echo "heat $r $T" >> "$jobs_file"; done
  for T in $temps; do
    [ "$split" = yes ] || continue
    case $T in 105|110)
      [ -f "$out/r$r/T${T}_nosinter_quenched.restart" ] || echo "heat $r $T nosinter" >> "$jobs_file" ;;
    esac
  done
done
stage "$jobs_file"
if [ $heat_only = 1 ]; then
  echo "[size] heated in $(( $(date +%s) - start )) s: $out/r*/T*_quenched.restart"
  exit 0
fi
: > "$jobs_file"
for r in $radii; do for T in $temps; do for k in $(seq 1 "$sites"); do
  [ -f "$out/r$r/T${T}_site${k}_fd.txt" ] || echo "indent $r $T $k" >> "$jobs_file"
done; done; done
stage "$jobs_file"

"$python" "$top/tools/size_series.py" summary --out "$out" --radii "$radii" --temps "$temps" \
  --sites "$sites" --natoms "$natoms" --hold "$hold"
echo "[size] done in $(( $(date +%s) - start )) s: $out/size.csv, $out/figure3.png, $out/split.csv"
