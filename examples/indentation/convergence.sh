#!/usr/bin/env bash
# Convergence and control runs of the cooled-layer indentation (README.md, "Is it
# converged?" and "What limits it"). Each case is the default test of run.sh with one
# setting changed, at t_s = 20 and 180 s (rate, time step, servo, tip, sites, box
# width, and the elastic limit) or 60 s (controls: one plastic mechanism removed at a
# time, then both), in OUT/<case>/; a table of all cases, with the base series of run.sh
# (OUT_MAIN = examples/indentation/out), is written to OUT/cases.csv, and the
# controls to OUT/controls.png.
# The sintered layers are those of run.sh (OUT_MAIN/layer_4900, and
# out/hot/layer_2178 for the narrower box); missing ones are sintered first.
# usage: convergence.sh [--lmp PATH] [--out DIR] [--np N] [--only "CASE ..."]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
lmp=$top/build/lmp out=$here/out/convergence np=2 only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --lmp) lmp=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
wide=$here/out/layer_4900 narrow=$here/out/hot/layer_2178
# case|sintering times|run.sh options (the base case is run.sh's own series, OUT_MAIN)
cases=(
  "rate_half|20 180|--rate 1e-4"
  "dt_half|20 180|-- -var dt 1e-4"
  "servo_half|20 180|-- -var servo_tau 0.025"
  "tip_E_x4|20 180|-- -var tip_E 1.2e10"
  "box_60um|20 180|--natoms 2178 --L 60e-6 --layer $narrow"
  "site_x|20 180|-- -var x_off 22.5e-6"
  "site_y|20 180|-- -var y_off 22.5e-6"
  "elastic_20_180|20 180|-- -var psg_py 1e12 -var psg_sigma_b 1e12"
  "no_yield_60|60|-- -var psg_py 1e12"
  "no_break_60|60|-- -var psg_sigma_b 1e12"
  "no_rolling_60|60|-- -var rolling no"
  "elastic_60|60|-- -var psg_py 1e12 -var psg_sigma_b 1e12"
)
for c in "${cases[@]}"; do
  IFS='|' read -r name ts opts <<< "$c"
  if [ -n "$only" ] && ! grep -qw "$name" <<< "$only"; then continue; fi
  if [ -f "$out/$name/indentation.csv" ]; then echo "[convergence] $name: done before"; continue; fi
  echo "[convergence] $name: t_s = $ts s, $opts"
  layer=(--layer "$wide"); [[ $opts == *--layer* ]] && layer=()
  # shellcheck disable=SC2086
  bash "$here/run.sh" --lmp "$lmp" --np "$np" --out "$out/$name" "${layer[@]}" --ts "$ts" --ref "${ts%% *}" $opts |
    grep --line-buffered -E "^\[indentation\]|^ *[0-9.]+ +[0-9.]+ +[0-9.]+|ERROR|E_red\("
done
/usr/bin/python3 - "$out" "$here/out" <<'PY'
import csv, os, sys
out, main = sys.argv[1], sys.argv[2]
rows = []
path = os.path.join(main, "indentation.csv")
if os.path.isfile(path):
    with open(path) as f:
        rows += [("base", r) for r in csv.DictReader(l for l in f if not l.startswith("#"))
                 if float(r["t_s_s"]) in (20.0, 60.0, 180.0)]
for name in sorted(os.listdir(out)):
    path = os.path.join(out, name, "indentation.csv")
    if not os.path.isfile(path):
        continue
    with open(path) as f:
        for r in csv.DictReader(l for l in f if not l.startswith("#")):
            rows.append((name, r))
with open(os.path.join(out, "cases.csv"), "w") as f:
    f.write("case,t_s_s,P_max_N,h_max_m,S_N_per_m,E_red_Pa,h_r_m,recovered\n")
    for name, r in rows:
        f.write(f"{name},{r['t_s_s']},{r['P_max_N']},{r['h_max_m']},{r['S_N_per_m']},{r['E_red_Pa']},"
                f"{r['h_r_m']},{r['recovered']}\n")
print(f"{'case':>14} {'t_s':>5} {'h_max (um)':>10} {'E_red (MPa)':>11} {'recovered':>9}")
for name, r in rows:
    print(f"{name:>14} {float(r['t_s_s']):5g} {float(r['h_max_m']) * 1e6:10.3f} "
          f"{float(r['E_red_Pa']) * 1e-6:11.1f} {float(r['recovered']):9.3f}")
print(f"-> {os.path.join(out, 'cases.csv')}")

# the controls at 60 s: recovered fraction and E_red, one cause removed at a time
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
labels = {"full_60": "full model", "no_yield_60": "no pressure limit", "no_break_60": "bonds never fail",
          "no_rolling_60": "no bending stiffness", "elastic_60": "no pressure limit,\nbonds never fail"}
ctl = [(labels[n], r) for n, r in rows if n in labels]
ctl = [("full model", r) for n, r in rows if n == "base" and float(r["t_s_s"]) == 60.0][:1] + \
    [(l, r) for l, r in ctl if l != "full model"]
if ctl:
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    y = range(len(ctl))
    ax[0].barh(y, [float(r["recovered"]) for _, r in ctl], color="tab:blue")
    ax[0].axvline(0.8, color="0.5", linestyle="--", label="target after 60 s: 0.8")
    ax[0].set_xlabel("recovered fraction of the depth on unloading")
    ax[0].set_yticks(list(y), [n for n, _ in ctl])
    ax[0].legend(loc="lower right")
    ax[1].barh(y, [float(r["E_red_Pa"]) * 1e-6 for _, r in ctl], color="tab:orange")
    ax[1].set_xlabel("E_red (MPa)")
    ax[1].set_yticks(list(y), ["" for _ in ctl])
    fig.suptitle("cooled layer after 60 s of sintering, 1 mN: what limits the recovery")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "controls.png"), dpi=130)
    print(f"-> {os.path.join(out, 'controls.png')}")
PY
