#!/usr/bin/env bash
# The whole test suite: install dependencies, build, run ctest (GoogleTest
# suites, the 2-rank MPI test and the examples).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/tools/install-deps.sh"
bash "$top/tools/build.sh"
cd "$top"
ctest --test-dir build --output-on-failure
