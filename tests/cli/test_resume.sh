# Resume after a crash (issue 14): a run with --checkpoint is killed with SIGKILL at random
# points, several times, and continued with --resume; its outputs are the uninterrupted
# run's. A torn last record (a power cut in the middle of an append) is detected and its
# sample run again; a checkpoint of another run is refused.
. "$(dirname "$0")/lib.sh"
. "$SRC/tests/cli/same_outputs.sh"

N=600
Q="$EX/quick.yaml"
run 0 "$CHUTE" mc "$Q" --samples $N --out ref --quiet --threads 2

# Records in the checkpoint (its lines that start with a sample index; the header's start with a key).
# (grep -c prints 0 and fails when there is none yet: one number either way.)
records() { if [ -f "$1" ]; then grep -c '^[0-9]' "$1" || true; else echo 0; fi; }

# Kill at random points: each attempt waits until it has added records to the checkpoint (so
# that it runs as long as it must, also under sanitizers on a loaded machine), then lets it
# go on for a random 0 .. 0.08 s more and kills it. The seed is printed.
seed=${RESUME_TEST_SEED:-$(date +%s)}
echo "kill delays from seed $seed"
kills=0 before=0
for attempt in 1 2 3 4; do
    delay=$(awk -v s="$seed" -v a="$attempt" 'BEGIN { srand(s + 97 * a); printf "%.2f", 0.08 * rand() }')
    resume=--resume
    [ "$attempt" = 1 ] && resume=
    "$CHUTE" mc "$Q" --samples $N --out run --quiet --threads 1 --checkpoint ck.samples $resume > /dev/null 2> err.txt &
    pid=$!
    i=0
    while [ "$(records ck.samples)" -le "$before" ] && kill -0 $pid 2> /dev/null && [ $i -lt 1200 ]; do
        sleep 0.05
        i=$((i + 1))
    done
    sleep "$delay"
    if kill -KILL $pid 2> /dev/null; then kills=$((kills + 1)); fi
    wait $pid 2> /dev/null
    now=$(records ck.samples)
    echo "attempt $attempt: killed $delay s after its first block, $now records kept"
    [ "$now" -ge "$before" ] || fail "the checkpoint lost records: $before, then $now"
    before=$now
done
[ "$kills" -ge 2 ] || fail "only $kills of the runs were still going when killed: the test did not test resuming"
[ "$(records ck.samples)" -lt $N ] || fail "the killed runs finished everything: nothing left to resume"
[ ! -e run/landings.csv ] || fail "a killed run wrote outputs"

# Continue to the end: the uninterrupted run's outputs.
run 0 "$CHUTE" mc "$Q" --samples $N --out run --quiet --threads 1 --checkpoint ck.samples --resume
grep -q "resuming from ck.samples" err.txt || fail "no resume message: $(cat err.txt)"
same_outputs ref run
[ "$(records ck.samples)" = $N ] || fail "the checkpoint has $(records ck.samples) records, expected $N"

# The rate is of the samples this process ran: resuming a complete checkpoint runs none (0/s,
# not N over the moment it took), the torn one below runs one.
run 0 "$CHUTE" mc "$Q" --samples $N --out again --quiet --checkpoint ck.samples --resume
grep -q '"samples_per_s": 0,' again/summary.json || fail "a resume that ran nothing: $(grep samples_per_s again/summary.json)"
grep -q "resumed       $N samples read from the checkpoint, 0 run now" out.txt || fail "the text does not say it resumed: $(cat out.txt)"

# A complete checkpoint is a sample file of the whole run: chute merge takes it as one shard.
run 0 "$CHUTE" merge ck.samples --out fromck
same_outputs ref fromck

# A torn last record (7 bytes cut off): detected, dropped, run again; the same outputs.
size=$(wc -c < ck.samples)
head -c $((size - 7)) ck.samples > torn.samples
run 0 "$CHUTE" mc "$Q" --samples $N --out torn --quiet --checkpoint torn.samples --resume
grep -q "torn.samples: the last record was cut short" err.txt || fail "the torn record is not reported: $(cat err.txt)"
grep -q "$((N - 1)) of $N samples already done" err.txt || fail "the torn record was not the only one redone"
same_outputs ref torn
cmp -s torn.samples ck.samples || {
    # The redone record comes back the same, unless the torn one was not the last sample: then
    # only the set of records must be equal.
    sort torn.samples > a.s && sort ck.samples > b.s && cmp -s a.s b.s || fail "the repaired checkpoint differs"
}

# A damaged record before the end: an error, not silently dropped.
awk 'NR == 50 { sub(/p\+/, "p-") } { print }' ck.samples > mid.samples
run 1 "$CHUTE" mc "$Q" --samples $N --out mid --quiet --checkpoint mid.samples --resume
grep -q "mid.samples:50: a damaged sample record" err.txt || fail "a damaged record is not reported: $(cat err.txt)"

# A checkpoint of another run (seed), an existing one without --resume, --resume alone: refused.
run 2 "$CHUTE" mc "$Q" --samples $N --seed 8 --out other --quiet --checkpoint ck.samples --resume
grep -q "seed 7.*seed 8" err.txt || fail "a checkpoint of another seed is not refused: $(cat err.txt)"
run 2 "$CHUTE" mc "$Q" --samples $N --out again --quiet --checkpoint ck.samples
grep -q "exists: add --resume" err.txt || fail "an existing checkpoint is overwritten"
run 2 "$CHUTE" mc "$Q" --resume
grep -q "needs --checkpoint" err.txt || fail "--resume without --checkpoint is not refused"

# A checkpoint records the run's --set options: a resume with the same ones continues it (the
# one-shot run's outputs), one with other options (or none) is refused, naming both lists.
S1='wind.gust.psi_m_s=4' S2='release.position_m=[0, 0, 160]'
run 0 "$CHUTE" mc "$Q" --samples 200 --set "$S1" --set "$S2" --out set-ref --quiet
run 0 "$CHUTE" mc "$Q" --samples 200 --set "$S1" --set "$S2" --out set-ck --quiet --checkpoint set.samples
grep -qFx "set $S2" set.samples || fail "the checkpoint does not record --set $S2"
hl=$(grep -n '^end ' set.samples | head -1 | cut -d: -f1)
head -n $((hl + 50)) set.samples > part.samples # the header and 50 records: 150 to run
run 2 "$CHUTE" mc "$Q" --samples 200 --set "$S1" --out set-bad --quiet --checkpoint part.samples --resume
grep -F "part.samples was run with --set '$S1' --set '$S2', this run with --set '$S1': not the same run" err.txt |
    grep -q . || fail "a resume with other --set options is not refused with both lists: $(cat err.txt)"
run 2 "$CHUTE" mc "$Q" --samples 200 --out set-bad --quiet --checkpoint part.samples --resume
grep -q "this run with no --set" err.txt || fail "a resume without the --set options is not refused: $(cat err.txt)"
[ ! -e set-bad ] || fail "a refused resume made its output directory"
run 0 "$CHUTE" mc "$Q" --samples 200 --set "$S1" --set "$S2" --out set-ck --quiet --checkpoint part.samples --resume
grep -q "50 of 200 samples already done" err.txt || fail "the resume did not start from 50 samples: $(cat err.txt)"
same_outputs set-ref set-ck

# A shard with a checkpoint: killed once, resumed, the same shard file as a straight one.
run 0 "$CHUTE" mc "$Q" --samples $N --shard 2/2 --out s-ref --quiet
"$CHUTE" mc "$Q" --samples $N --shard 2/2 --out s-ck --quiet --checkpoint s.samples > /dev/null 2>&1 &
pid=$!
sleep 0.3
kill -KILL $pid 2> /dev/null
wait $pid 2> /dev/null
run 0 "$CHUTE" mc "$Q" --samples $N --shard 2/2 --out s-ck --quiet --checkpoint s.samples --resume
sort s-ref/shard-2-of-2.samples > a.s && sort s-ck/shard-2-of-2.samples > b.s
cmp -s a.s b.s || fail "a resumed shard differs from a straight one"
# Streamed (--stream --checkpoint): the blocks are appended in index order as they pass to the
# writer; a resume reads them back in order and runs the rest. Killed once, resumed: the
# uninterrupted streamed run's files; a torn last record is dropped and run again.
run 0 "$CHUTE" mc "$Q" --samples $N --stream --stream-block 50 --out st-ref --quiet
"$CHUTE" mc "$Q" --samples $N --stream --stream-block 50 --out st-ck --quiet --threads 1 --checkpoint st.samples > /dev/null 2>&1 &
pid=$!
i=0
while [ "$(records st.samples)" -lt 50 ] && kill -0 $pid 2> /dev/null && [ $i -lt 1200 ]; do sleep 0.05; i=$((i + 1)); done
kill -KILL $pid 2> /dev/null
wait $pid 2> /dev/null
kept=$(records st.samples)
echo "streamed: killed with $kept records kept"
sed '1,/^end /d' st.samples | awk '$1 != NR - 1 { print "record " NR " holds sample " $1; exit 1 }' ||
    fail "the streamed checkpoint's records are not in index order"
run 0 "$CHUTE" mc "$Q" --samples $N --stream --stream-block 50 --out st-ck --quiet --checkpoint st.samples --resume
[ "$kept" -lt $N ] && { grep -q "resuming from st.samples: $kept of $N samples already done" err.txt ||
    fail "the streamed resume did not start from $kept samples: $(cat err.txt)"; }
same_outputs st-ref st-ck
[ "$(records st.samples)" = $N ] || fail "the streamed checkpoint has $(records st.samples) records, expected $N"
hl=$(grep -n '^end ' st.samples | head -1 | cut -d: -f1)
{ head -n $((hl + 123)) st.samples; sed -n "$((hl + 124))p" st.samples | head -c 30; } > st-torn.samples
run 0 "$CHUTE" mc "$Q" --samples $N --stream --stream-block 50 --out st-torn --quiet --checkpoint st-torn.samples --resume
grep -q "st-torn.samples: the last record was cut short" err.txt || fail "streamed: the torn record is not reported: $(cat err.txt)"
grep -q "123 of $N samples already done" err.txt || fail "streamed: the resume did not start from 123: $(cat err.txt)"
same_outputs st-ref st-torn
# Complete: a resume runs nothing (0 samples/s) and writes the same files.
run 0 "$CHUTE" mc "$Q" --samples $N --stream --stream-block 50 --out st-again --quiet --checkpoint st.samples --resume
grep -q '"samples_per_s": 0,' st-again/summary.json || fail "a streamed resume that ran nothing: $(grep samples_per_s st-again/summary.json)"
# A checkpoint of a run without --stream appends blocks as they finish (here: in index order
# but for the two records swapped below): its streamed resume is refused at the first record
# out of place; resumed without --stream it is taken.
awk -v a=$((hl + 10)) 'NR == a { held = $0; next } { print } NR == a + 1 { print held }' ck.samples > st-order.samples
[ "$(sed -n "$((hl + 10))p" st-order.samples | cut -d' ' -f1)" = 10 ] || fail "the test did not swap records 9 and 10"
run 2 "$CHUTE" mc "$Q" --samples $N --stream --out st-bad --quiet --checkpoint st-order.samples --resume
grep -q "st-order.samples:$((hl + 10)): sample 10 where 9 was expected: its records are not in index order" err.txt ||
    fail "a checkpoint out of order is not refused by the streamed resume: $(cat err.txt)"
[ ! -e st-bad/landings.csv ] || fail "a refused streamed resume left a landings.csv"
run 0 "$CHUTE" mc "$Q" --samples $N --out st-mem --quiet --checkpoint st-order.samples --resume
same_outputs ref st-mem
echo "cli_resume: ok ($kills kills)"
