#!/usr/bin/env bash
# The main job: installs what is missing, builds libchute and the chute tool (Release),
# and runs the built-in default Monte Carlo study: case P, canopy T1, 3-D gusts psi = 8 m/s,
# 1000 samples, seed 1. Extra arguments go to `chute mc` (e.g. --samples 5000).
#   bash tools/run-default.sh
set -euo pipefail
cd "$(dirname "$0")/.."
# The main job needs neither the Python package's test tools, OpenMPI nor the test locales (tools/test.sh installs them).
CHUTE_DEPS_PYTHON=0 CHUTE_DEPS_MPI=0 CHUTE_DEPS_LOCALES=0 bash tools/deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCHUTE_BUILD_TESTS=OFF -DCHUTE_BUILD_CLI=ON >/dev/null
cmake --build build -j "$jobs" --target chute_cli >/dev/null
out=${CHUTE_OUT:-chute-out}
./build/cli/chute mc --out "$out" "$@"
echo
echo "summary: $out/summary.json   landings: $out/landings.csv"
echo "plots:   $out/scatter.svg $out/convergence.svg"
