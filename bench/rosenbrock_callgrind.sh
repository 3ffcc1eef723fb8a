#!/bin/sh
# Instructions of one 6-DOF case P descent (T1, 3-D gusts psi = 8, seed 1 unless given) under
# each integrator, counted by callgrind, and their ratio: the figure of docs/performance.md
# that a loaded machine does not disturb.
#   bench/rosenbrock_callgrind.sh BUILD_DIR [variant [scenario]]   (scenario 0 calm .. 3 3-D gusts)
set -eu
bin=${1:?usage: rosenbrock_callgrind.sh BUILD_DIR [variant [scenario]]}/bench/bench_rosenbrock
variant=${2:-1}
scenario=${3:-3}
command -v valgrind >/dev/null || { echo "valgrind not found (apt-get install -y valgrind)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for it in rk4 rosenbrock; do
    valgrind --tool=callgrind --callgrind-out-file="$tmp/$it.out" "$bin" one $it "$variant" "$scenario" \
        2>"$tmp/$it.err"
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p; s/.*I *refs: *\([0-9,]*\).*/\1/p' "$tmp/$it.err" | tr -d , | head -1 \
        >"$tmp/$it.n"
done
awk -v a="$(cat "$tmp/rk4.n")" -v b="$(cat "$tmp/rosenbrock.n")" \
    'BEGIN { printf "instructions per descent: rk4 %d, rosenbrock %d, ratio %.3f\n", a, b, b / a }'
