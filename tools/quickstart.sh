#!/usr/bin/env bash
# Fresh machine to first result: install dependencies, build build/lmp, run the
# headline example (two sintering PS spheres, checked against the closed form).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/tools/install-deps.sh"
bash "$top/tools/build.sh" "$@"
bash "$top/examples/two-particle/run.sh" "$top/build/lmp" "$top/examples/two-particle/out"
