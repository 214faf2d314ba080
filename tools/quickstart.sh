#!/usr/bin/env bash
# Fresh machine to first result: install dependencies, build build/lmp, then run
# the headline example: the paper's sintered layer (2178 PS particles, viscous
# sintering n = 1, tau_s = 666 s, 180 s; the box follows the in-plane stress and the
# contacts are frictionless, as the paper's Figure 5) on 2 MPI ranks, with its plot.
# Results: examples/layer/out/layer_n1.csv, layer.png, layer_n1.png, log.layer_n1
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/tools/install-deps.sh"
bash "$top/tools/build.sh" "$@"
bash "$top/examples/layer/run.sh" --np 2 --n 1 --t-end 180
