# `chute mc --stream` (issue 14, big N in bounded memory; cli/cmd/stream.h): a run in blocks
# whose files equal the in-memory run's (landings.csv byte for byte, every statistic of
# summary.json to the bit: the CEPs by exact radix selection against the library's sort), and
# whose peak memory does not grow with N.
. "$(dirname "$0")/lib.sh"

# summary.json without the lines that say how a run was executed (same_outputs.sh) and
# without the streamed run's own "stream" object.
exec_lines='"(threads|threads_requested|wall_time_s|samples_per_s)":'
strip_summary() {
    sed '/^  "stream": {$/,/^  },$/d' "$1" | grep -Ev "$exec_lines"
}
same_summary() {
    strip_summary "$1/summary.json" > .sa && strip_summary "$2/summary.json" > .sb || fail "cannot read $1, $2"
    cmp -s .sa .sb || { diff .sa .sb | head -20 >&2; fail "$1/summary.json and $2/summary.json differ"; }
}

# The quick example with step_retries (landings.csv's extra columns) and its geo files, in
# the 3-DOF mode (a sample in about a millisecond: the streaming does not depend on the model).
{ cat "$EX/quick.yaml"; echo "step_retries: 1"; echo "model: 3dof"; } > quick.yaml

# 1. N = 241 (odd: the CEP is one order statistic) in blocks of 7 (the last one short), other
#    threads: every file the in-memory run's; the subsample (20000 by default) is the whole run,
#    so the scatter and geo files are the same bytes too.
run 0 "$CHUTE" mc quick.yaml --samples 241 --out mem --quiet --threads 1
run 0 "$CHUTE" mc quick.yaml --samples 241 --out str --quiet --threads 2 --stream --stream-block 7
need_file str/landings.csv str/summary.json str/convergence.csv str/scatter.svg str/landings.kml
head -1 str/landings.csv | grep -q step_s || fail "landings.csv lacks the step columns (test config)"
for f in landings.csv convergence.csv scatter.svg convergence.svg landings.geojson landings.kml; do
    cmp mem/$f str/$f >&2 || fail "streamed $f differs from the in-memory run's"
done
same_summary mem str
grep -q '"block": 7,' str/summary.json || fail "summary.json lacks stream.block"
no_temporaries str
[ -z "$(ls -A str | grep scratch)" ] || fail "the scratch file was left in str/"
"$CHECK" str > /dev/null || fail "the streamed summary does not match its landings (check_summary)"

# 1a. Drop zones (two, one concave) are counted as the blocks pass: P(in zone), its interval
#     and P(in any zone) are the in-memory run's, in summary.json and the geo files.
cp quick.yaml zones.yaml
cat >> zones.yaml <<'EOF'
zones:
  - name: east
    points_m: [[0, -30], [40, -30], [40, 30], [0, 30]]
  - name: notch
    points_m: [[-40, -40], [10, -40], [10, 40], [-40, 40], [-40, 10], [-15, 0], [-40, -10]]
EOF
run 0 "$CHUTE" mc zones.yaml --samples 97 --out zmem --quiet
run 0 "$CHUTE" mc zones.yaml --samples 97 --out zstr --quiet --stream --stream-block 10
grep -q '"in_any_zone"' zstr/summary.json || fail "the streamed summary lacks in_any_zone"
same_summary zmem zstr
for f in landings.csv landings.geojson landings.kml scatter.svg; do
    cmp zmem/$f zstr/$f >&2 || fail "streamed $f with zones differs from the in-memory run's"
done

# 1b. Failed samples (a time limit at the median landing time): the same counts, rows and
#     statistics of the landed half.
T=$(cut -d, -f4 mem/landings.csv | sed 1d | sort -g | sed -n 121p)
run 0 "$CHUTE" mc quick.yaml --samples 241 --set time_limit_s=$T --out memf --quiet
grep -q "failed (time_limit" out.txt || fail "no failed samples at time_limit_s $T: $(cat out.txt)"
run 0 "$CHUTE" mc quick.yaml --samples 241 --set time_limit_s=$T --out strf --quiet --stream --stream-block 10
cmp memf/landings.csv strf/landings.csv >&2 || fail "streamed landings.csv with failures differs"
same_summary memf strf

# 1c. Ctrl-C: the finished blocks' samples are written as one consistent set (exit 1).
"$CHUTE" mc quick.yaml --set release.altitude_m=2 --samples 3000000 --out strc --quiet --stream > /dev/null 2> err.txt &
pid=$!
sleep 1
kill -INT $pid
wait $pid
[ $? = 1 ] || fail "an interrupted streamed run did not exit with 1: $(cat err.txt)"
grep -q '"cancelled": true' strc/summary.json || fail "the interrupted run's summary.json is not marked cancelled"
"$CHECK" strc > /dev/null || fail "the interrupted streamed summary does not match its landings"
no_temporaries strc

# 2. N = 240 (even: the CEP is the mean of the two middle radii) with a subsample of 50:
#    landings.csv and the statistics are still the whole run's; the scatter and geo files show
#    samples 0 .. 49 and say so.
run 0 "$CHUTE" mc quick.yaml --samples 240 --out mem2 --quiet
run 0 "$CHUTE" mc quick.yaml --samples 240 --out str2 --quiet --stream-block 16 --subsample 50
for f in landings.csv convergence.csv convergence.svg; do
    cmp mem2/$f str2/$f >&2 || fail "streamed $f (subsample 50) differs from the in-memory run's"
done
same_summary mem2 str2
grep -q "the first 50 of 240 samples" str2/scatter.svg || fail "the scatter's title does not name its subsample"
grep -q "show the first 50 samples" out.txt || fail "the text summary does not name the subsample: $(cat out.txt)"
tr -d ' \n' < str2/summary.json | grep -q '"subsample":{"rule":"thefirstsamplesbyindex","samples":50,' ||
    fail "summary.json lacks stream.subsample"
# The KML has one placemark per landed sample among the first 50, named by its index.
kml=$(grep -c '<name>sample [0-9]* (ok)</name>' str2/landings.kml)
[ "$kml" = 50 ] || fail "landings.kml has $kml landing placemarks, expected 50"
grep -q '<name>sample 50 (ok)</name>' str2/landings.kml && fail "landings.kml goes past the subsample"

# 3. Refused combinations: --stream is one process with a fixed N.
run 2 "$CHUTE" mc quick.yaml --stream --until "se(mean) < 1 m" --out x
grep -q -- "--stream runs a fixed N" err.txt || fail "--stream --until: $(cat err.txt)"
run 2 "$CHUTE" mc quick.yaml --stream --shard 1/2 --out x
grep -q -- "--stream runs in one process" err.txt || fail "--stream --shard: $(cat err.txt)"
run 2 "$CHUTE" mc quick.yaml --stream-block 0 --out x
run 2 "$CHUTE" mc quick.yaml --subsample -3 --out x
[ ! -e x ] || fail "a refused run made its output directory"
# The memory limit's refusal points at --stream.
run 2 "$CHUTE" mc quick.yaml --samples 100000 --memory-limit 1M --out x
grep -q -- "--stream" err.txt || fail "the memory-limit refusal does not mention --stream: $(cat err.txt)"

# 4. Peak memory flat in N: a 2 m descent (3-DOF, milliseconds a sample), N and 10 N samples.
#    In memory the arrays take 122 bytes a sample (docs/performance.md): 45 000 more samples
#    are 5.2 MiB more. Streamed, only fixed buffers exist (a block of 512, the subsample of
#    100, the selection's 4 MiB of histograms), so the peak may grow by allocator and stdio
#    noise only: less than 1 MiB. The in-memory pair is measured too, so that a broken
#    measurement (a peak that never moves) cannot pass.
maxrss_kb() { # maxrss_kb CMD...: the command's peak resident set in KiB
    if [ -x /usr/bin/time ]; then
        /usr/bin/time -f %M -o .rss "$@" > /dev/null 2>&1 || return 1
        tail -1 .rss
    elif command -v python3 > /dev/null; then
        python3 -c 'import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' "$@"
    else
        return 2
    fi
}
if ldd "$CHUTE" 2> /dev/null | grep -Eq 'lib(a|t)san'; then
    echo "skip: the memory comparison under a sanitizer (its shadow and quarantine dominate the peak)"
elif ! [ -x /usr/bin/time ] && ! command -v python3 > /dev/null; then
    echo "skip: the memory comparison needs /usr/bin/time or python3"
else
    low="--set release.altitude_m=2 --quiet --threads 2"
    s1=$(maxrss_kb "$CHUTE" mc quick.yaml $low --samples 5000 --out m1 --stream --stream-block 512 --subsample 100) &&
        s2=$(maxrss_kb "$CHUTE" mc quick.yaml $low --samples 50000 --out m2 --stream --stream-block 512 --subsample 100) &&
        i1=$(maxrss_kb "$CHUTE" mc quick.yaml $low --samples 5000 --out m3) &&
        i2=$(maxrss_kb "$CHUTE" mc quick.yaml $low --samples 50000 --out m4) || fail "a memory run failed"
    echo "peak KiB: streamed $s1 -> $s2, in memory $i1 -> $i2"
    [ $((i2 - i1)) -gt 4096 ] || fail "in memory, 45000 more samples took $((i2 - i1)) KiB more, expected > 4 MiB"
    [ $((s2 - s1)) -lt 1024 ] || fail "streamed, 45000 more samples took $((s2 - s1)) KiB more, expected < 1 MiB"
    cmp m2/landings.csv m4/landings.csv >&2 || fail "the streamed 50000-sample landings.csv differs from the in-memory one"
    # chute merge --stream: flat too (shards of the same two runs, merged in blocks of 512).
    for nn in 5000 50000; do
        for k in 1 2; do
            run 0 "$CHUTE" mc quick.yaml $low --samples $nn --shard $k/2 --out "sh$nn"
        done
    done
    g1=$(maxrss_kb "$CHUTE" merge sh5000/shard-1-of-2.samples sh5000/shard-2-of-2.samples --stream --stream-block 512 \
        --subsample 100 --out g1) &&
        g2=$(maxrss_kb "$CHUTE" merge sh50000/shard-1-of-2.samples sh50000/shard-2-of-2.samples --stream \
            --stream-block 512 --subsample 100 --out g2) || fail "a streamed merge failed"
    echo "peak KiB: streamed merge $g1 -> $g2"
    [ $((g2 - g1)) -lt 1024 ] || fail "the streamed merge of 45000 more samples took $((g2 - g1)) KiB more, expected < 1 MiB"
    cmp m2/landings.csv g2/landings.csv >&2 || fail "the streamed merge's landings.csv differs from the streamed run's"
fi
echo "ok"
