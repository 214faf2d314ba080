#!/usr/bin/env bash
# Figure 4 of the paper: the confocal indentation test. Films of r = 2 um PS
# particles, unsintered and sintered at T_hold = 90, 100, 110 C (heating at 15 C/min,
# 60 s hold, quench: examples/size/run.sh --heat-only, the parameter sets, deposition
# and heating protocol of Figure 3), indented by the ruby sphere (R = 63.5 um) under
# displacement control to 5 um; the tip turns back earlier where the force reaches the
# force limit (4 mN: the largest load of the paper's 1-4 mN). It holds there for 0.2 s
# and goes back up at the same speed (examples/indentation/in.indent -var control depth).
# Every state that exists is reused: a second call redoes only what is missing.
# usage: figure4.sh [options] [-- extra -var settings for in.indent, words without spaces;
#        they win over the script's own]
#   --lmp PATH          LAMMPS binary (default: build/lmp of this project)
#   --out DIR           output folder (default: examples/indentation/out/figure4)
#   --jobs N            runs at once, one rank each (default: the number of cores)
#   --films "F .."      unsintered and/or hold temperatures in C (default "unsintered 90 100 110")
#   --radius R          particle radius in um (default 2)
#   --natoms N          particles per film (default 4000: a box of 108 um, 10 r thick)
#   --hold S            hold time in s (default 60)
#   --depth M           depth target below the top surface in m (default 5e-6)
#   --force-limit N     the force at which the tip turns back, in N (default 4e-3)
#   --speed M           tip speed in m/s (default 0.5e-6)
#   --tip R             tip radius in m (default 63.5e-6)
#   --cool-strain E     before the test the particles shrink by E against the box held at
#                       its width: the substrate's constraint during the quench
#                       (4.5e-3 for PS on glass; default 0: none)
#   --press P           films dried from a dispersion: the deposit's top pressed at P Pa
#                       before heating, or 'capillary' (12.9 gamma / r of water's menisci,
#                       4.6e5 Pa at r = 2 um; examples/size/run.sh --press; default 0)
#   --heal              bond strengths healed with the contact time (in.indent -var heal)
#   --yield cavity      each contact flattens at the pressure of its own geometry
#                       (in.indent -var yield; default fixed)
# Writes OUT/figure4.csv (per film: depth and force reached, what stopped the tip,
# residual depth, recovered fraction, crater, E_red), OUT/figure4_cuts.png (xz cuts
# through the tip axis at the deepest point and as the tip leaves the film), and
# OUT/figure4_force_depth.png; per film OUT/FILM_fd.txt (depth, force).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
python=/usr/bin/python3
lmp=$top/build/lmp out=$here/out/figure4 jobs=$(nproc) films="unsintered 90 100 110" radius=2
natoms=4000 hold=60 depth=5e-6 force_limit=4e-3 speed=0.5e-6 tip=63.5e-6 tc=0.01 cool=0 heal=no yield=fixed press=0

if [ "${1:-}" = __job ]; then
  # one indentation (the settings come from the main call)
  film=$2
  cd "$F4_OUT"
  if [ "$film" = unsintered ]; then restart=deposit.restart T=90; else restart=T${film}_quenched.restart T=$film; fi
  params=$F4_OUT/size/params/ps_${T}C_r${F4_RADIUS}um.lmp
  t0=$(date +%s)
  echo "[figure4] start: $film"
  # the extra settings first: of two -var of one name LAMMPS keeps the first
  # shellcheck disable=SC2086
  "$F4_LMP" -in "$here/in.indent" -log "log.$film" -screen none $F4_EXTRA -var potentials "$top/potentials" \
    -var params "$params" -var glass_params "$params" -var restart "size/r$F4_RADIUS/$restart" \
    -var name "$film" -var dt "$F4_DT" -var R "$F4_TIP" -var control depth -var depth "$F4_DEPTH" \
    -var pmax "$F4_FLIMIT" -var speed "$F4_SPEED" -var cool_strain "$F4_COOL" -var heal "$F4_HEAL" -var yield "$F4_YIELD" -var end_dump yes ||
    { grep -h "^ERROR" "log.$film" >&2 || true; exit 1; }
  "$python" "$top/tools/indentation.py" depth --disc "$F4_DISC" --spacing "$F4_SPACING" \
    "$film.txt" "${film}_start.dump" "${film}_fd.txt" > /dev/null
  echo "[figure4] $film: indented ($(( $(date +%s) - t0 )) s)"
  exit 0
fi
extra=""
while [ $# -gt 0 ]; do
  case "$1" in
    --) shift; extra="$*"; break ;;
    --lmp) lmp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --films) films=$2; shift 2 ;;
    --radius) radius=$2; shift 2 ;;
    --natoms) natoms=$2; shift 2 ;;
    --hold) hold=$2; shift 2 ;;
    --depth) depth=$2; shift 2 ;;
    --force-limit) force_limit=$2; shift 2 ;;
    --speed) speed=$2; shift 2 ;;
    --tip) tip=$2; shift 2 ;;
    --cool-strain) cool=$2; shift 2 ;;
    --heal) heal=yes; shift ;;
    --press) press=$2; shift 2 ;;
    --yield) yield=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -e/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "ERROR: figure4.sh: unknown option $1 (--help lists them)" >&2; exit 2 ;;
  esac
done

[ -x "$lmp" ] || { echo "ERROR: figure4.sh: no LAMMPS binary $lmp (build it first, README.md)" >&2; exit 2; }
case $lmp in */*) lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp") ;; esac
positive() { "$python" -c "import sys; sys.exit(0 if float('$2') > 0 else 1)" 2>/dev/null ||
  { echo "ERROR: figure4.sh: $1 must be a number > 0, not '$2'" >&2; exit 2; }; }
positive --depth "$depth"
positive --force-limit "$force_limit"
positive --speed "$speed"
positive --tip "$tip"
case $yield in fixed | cavity) ;; *) echo "ERROR: figure4.sh: --yield is fixed or cavity, not '$yield'" >&2; exit 2 ;; esac
[ "$press" = capillary ] || "$python" -c "import sys; sys.exit(0 if float('$press') >= 0 else 1)" 2>/dev/null ||
  { echo "ERROR: figure4.sh: --press must be 'capillary' or a number >= 0, not '$press'" >&2; exit 2; }
temps=""
for f in $films; do
  case $f in
    unsintered) ;;
    *) "$python" -c "float('$f')" 2>/dev/null ||
         { echo "ERROR: figure4.sh: a film is 'unsintered' or a hold temperature in C, not '$f'" >&2; exit 2; }
       temps="$temps $f" ;;
  esac
done
[ -n "$films" ] || { echo "ERROR: figure4.sh: --films names no film" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
start=$(date +%s)

# the films: deposited and heated as Figure 3's (held at their width on the substrate);
# films of other settings in OUT are not reused
films_stamp="radius $radius natoms $natoms hold $hold tc $tc"
[ "$press" = 0 ] || films_stamp+=" press $press"
if [ -f "$out/films_settings" ] && [ "$(cat "$out/films_settings")" != "$films_stamp" ]; then
  echo "ERROR: figure4.sh: $out holds films of other settings ($(cat "$out/films_settings")): use another --out" >&2
  exit 2
fi
bash "$top/examples/size/run.sh" --lmp "$lmp" --out "$out/size" --radii "$radius" --temps "$temps" \
  --natoms "$natoms" --hold "$hold" --tc "$tc" --jobs "$jobs" --press "$press" --split no --heat-only
echo "$films_stamp" > "$out/films_settings"
setup=$("$python" "$top/tools/size_series.py" setup --radius "$radius" --natoms "$natoms") || exit 1
eval "$setup"
export F4_LMP=$lmp F4_OUT=$out F4_RADIUS=$radius F4_DEPTH=$depth F4_FLIMIT=$force_limit F4_SPEED=$speed
export F4_EXTRA=$extra F4_COOL=$cool F4_HEAL=$heal F4_YIELD=$yield F4_TIP=$tip F4_DISC=$disc F4_SPACING=$spacing F4_DT=$("$python" -c "print($tc / 25)")

# the indentations, $jobs at a time; a film whose curve and end state exist is skipped,
# unless they were made with another test (the settings in OUT/indent_settings)
stamp="depth $depth force_limit $force_limit speed $speed tip $tip cool $cool heal $heal"
[ "$yield" = fixed ] || stamp+=" yield $yield"    # (fields of later options only when set)
[ -z "$extra" ] || stamp+=" extra $extra"
if [ -f "$out/indent_settings" ] && [ "$(cat "$out/indent_settings")" != "$stamp" ]; then
  echo "[figure4] the indentations in $out were made with other settings: redone"
  rm -f "$out"/*_fd.txt "$out"/*_off.dump "$out"/*_end.dump
fi
echo "$stamp" > "$out/indent_settings"
list=()
for f in $films; do [ -f "$out/${f}_fd.txt" ] && [ -f "$out/${f}_off.dump" ] || list+=("$f"); done
if [ ${#list[@]} -gt 0 ]; then
  printf '%s\n' "${list[@]}" | xargs -P "$jobs" -I{} bash "$0" __job {} ||
    { echo "ERROR: figure4.sh: an indentation failed (its log.* in $out)" >&2; exit 1; }
fi
args=()
for f in $films; do
  case $f in unsintered) args+=("unsintered=$out/$f") ;; *) args+=("$f C=$out/$f") ;; esac
done
"$python" "$top/tools/indentation.py" figure4 --out "$out/figure4" --depth "$depth" \
  --force-limit "$force_limit" --radius "$tip" "${args[@]}"
echo "[figure4] done in $(( $(date +%s) - start )) s: $out/figure4.csv, $out/figure4_cuts.png"
