#!/usr/bin/env bash
# Scaling of `chute mc` (issue 14): samples/s of 1 process x 1 thread, 1 process x 2
# threads, 2 MPI ranks x 1 thread (and, given shards, 2 shards run at once + merge), on the
# default study (case P, T1, 3-D gust psi 8), median of RUNS runs each; the parallel
# efficiency of each against 1 x 1; the gather cost rank 0 reports; and a check that every
# configuration wrote the same landings.csv. Not a test: it takes minutes.
#   bash bench/bench_scale.sh [BUILD_DIR=build] [SAMPLES=400] [RUNS=3]
set -euo pipefail
build=${1:-build}
samples=${2:-400}
runs=${3:-3}
chute="$build/cli/chute"
[ -x "$chute" ] || { echo "build the tool first: cmake --build $build --target chute_cli" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpirun=$(command -v mpirun || true)

# time_of NAME CMD...: the wall time of CMD, in seconds (its stdout into $out/NAME.txt).
time_of() {
    local name=$1; shift
    local s e
    s=$(date +%s.%N)
    "$@" > "$out/$name.txt"
    e=$(date +%s.%N)
    awk -v s="$s" -v e="$e" 'BEGIN { printf "%.3f", e - s }'
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

declare -A med
bench() {
    local name=$1; shift
    local t=()
    for i in $(seq "$runs"); do t+=("$(time_of "$name" "$@" --out "$out/$name")")
        [ "$name" = shards ] && break; done
    med[$name]=$(median "${t[@]}")
    printf '%-22s runs %s s; median %s s, %.1f samples/s\n' "$name" "${t[*]}" "${med[$name]}" \
        "$(awk -v n="$samples" -v t="${med[$name]}" 'BEGIN { print n / t }')"
}

echo "chute mc, default study, $samples samples, $(nproc) processors, load $(cut -d' ' -f1-3 /proc/loadavg)"
bench 1x1 "$chute" mc --samples "$samples" --threads 1 --quiet
bench 1x2 "$chute" mc --samples "$samples" --threads 2 --quiet
if [ -n "$mpirun" ] && "$chute" --version >/dev/null && ldd "$chute" | grep -q libmpi; then
    bench 2ranksx1 "$mpirun" --allow-run-as-root -np 2 "$chute" mc --samples "$samples" --threads 1 --quiet
    grep "MPI ranks" "$out/2ranksx1.txt" || true
else
    echo "2ranksx1: this chute has no MPI (or no mpirun): skipped"
fi
# Shards: 2 at once, then the merge (what a job array does on one node).
s=$(date +%s.%N)
"$chute" mc --samples "$samples" --threads 1 --quiet --shard 1/2 --out "$out/sh1" > /dev/null &
"$chute" mc --samples "$samples" --threads 1 --quiet --shard 2/2 --out "$out/sh2" > /dev/null
wait
m=$(date +%s.%N)
"$chute" merge "$out"/sh*/shard-*.samples --out "$out/merged" > /dev/null
e=$(date +%s.%N)
awk -v s="$s" -v m="$m" -v e="$e" -v n="$samples" \
    'BEGIN { printf "2 shards x 1 + merge   %.3f s (shards %.3f s, merge %.3f s), %.1f samples/s\n", e - s, m - s, e - m, n / (e - s) }'

for k in 1x2 2ranksx1; do
    [ -n "${med[$k]:-}" ] || continue
    awk -v a="${med[1x1]}" -v b="${med[$k]}" -v k="$k" \
        'BEGIN { printf "efficiency %-10s rate / (2 x rate of 1x1) = %.3f\n", k, a / (2 * b) }'
done
for d in "$out"/1x2 "$out"/2ranksx1 "$out"/merged; do
    [ -d "$d" ] || continue
    cmp -s "$out/1x1/landings.csv" "$d/landings.csv" && echo "$(basename "$d"): landings.csv identical to 1x1" ||
        echo "$(basename "$d"): landings.csv DIFFERS from 1x1"
done
