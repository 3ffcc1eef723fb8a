# `chute mc` over MPI ranks (issue 14; registered only when the program is built with MPI):
# under mpirun with 2 and 3 ranks (3: an uneven split of the blocks) and any thread count,
# the outputs are the single-process run's byte for byte (same_outputs.sh); with a
# checkpoint and a shard too; a rank with another config is refused.
. "$(dirname "$0")/lib.sh"
. "$SRC/tests/cli/same_outputs.sh"
MPIRUN=${CHUTE_MPIEXEC:-mpirun}
command -v "$MPIRUN" > /dev/null 2>&1 || { echo "no $MPIRUN: skipped"; exit 77; }
mpi() { "$MPIRUN" --allow-run-as-root --oversubscribe "$@"; }
# Open MPI itself leaks at exit (its dlopen'ed components: LeakSanitizer reports them from an
# "<unknown module>", so no suppression can name them): no leak check in a sanitizer build
# for the runs under mpirun. chute's own code under MPI is the same as in the other tests but
# cli/cmd/mpi_run.c, which frees what it allocates.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

N=300
Q="$EX/quick.yaml"
run 0 "$CHUTE" mc "$Q" --samples $N --out ref --quiet --threads 2

# Samples run by each rank, from the line `chute mc: R MPI ranks x T threads, B blocks; samples run by rank 0: a, 1: b`.
ranks_line() { grep "MPI ranks" out.txt || fail "no line on the ranks: $(cat out.txt)"; }
check_split() {
    line=$(ranks_line)
    total=$(echo "$line" | sed 's/.*samples run by rank//; s/;.*//' | tr ',' '\n' | awk -F': ' '{ s += $2 } END { print s }')
    busy=$(echo "$line" | sed 's/.*samples run by rank//; s/;.*//' | tr ',' '\n' | awk -F': ' '$2 > 0 { n++ } END { print n }')
    [ "$total" = "$1" ] || fail "the ranks ran $total samples, expected $1: $line"
    [ "$busy" -ge 2 ] || fail "only $busy rank ran samples: $line"
}

run 0 mpi -np 2 "$CHUTE" mc "$Q" --samples $N --out np2 --quiet --threads 1
same_outputs ref np2
check_split $N
grep -q "2 MPI ranks x 1 thread" out.txt || fail "not 2 ranks x 1 thread: $(ranks_line)"

run 0 mpi -np 3 "$CHUTE" mc "$Q" --samples $N --out np3 --quiet --threads 2
same_outputs ref np3
check_split $N
no_temporaries np3

# With a checkpoint on rank 0: the same outputs, every sample kept.
run 0 mpi -np 3 "$CHUTE" mc "$Q" --samples $N --out np3ck --quiet --threads 1 --checkpoint ck.samples
same_outputs ref np3ck
[ "$(grep -c '^[0-9]' ck.samples)" = $N ] || fail "the MPI run's checkpoint lacks samples"

# With --set: every rank applies its own command line's options (the same under mpirun), so the
# outputs are the one-shot run's with them.
run 0 "$CHUTE" mc "$Q" --samples 100 --set wind.gust.psi_m_s=4 --set 'release.position_m=[0, 0, 160]' --out setref --quiet
run 0 mpi -np 2 "$CHUTE" mc "$Q" --samples 100 --set wind.gust.psi_m_s=4 --set 'release.position_m=[0, 0, 160]' \
    --out setnp2 --quiet --threads 1
same_outputs setref setnp2

# A shard over ranks: the same records as a single-process shard.
run 0 "$CHUTE" mc "$Q" --samples $N --shard 2/3 --out s1 --quiet
run 0 mpi -np 2 "$CHUTE" mc "$Q" --samples $N --shard 2/3 --out s2 --quiet --threads 1
sort s1/shard-2-of-3.samples > a.s && sort s2/shard-2-of-3.samples > b.s
cmp -s a.s b.s || fail "a shard run over 2 ranks differs from the single-process shard"

# A rank with another config (psi 9 instead of 8): refused by its fingerprint, nothing written.
sed 's/psi_m_s: 8/psi_m_s: 9/' "$Q" > other.yaml
cat > which.sh <<SH
if [ "\$OMPI_COMM_WORLD_RANK" = 1 ]; then exec "$CHUTE" mc other.yaml --samples $N --out bad --quiet --threads 1
else exec "$CHUTE" mc "$Q" --samples $N --out bad --quiet --threads 1; fi
SH
mpi -np 2 sh which.sh > out.txt 2> err.txt && fail "ranks with different configs ran"
grep -q "rank 1 has another run than rank 0" err.txt || fail "the other rank's config is not named: $(cat err.txt)"
[ ! -e bad/landings.csv ] || fail "a refused MPI run wrote outputs"

# A rank killed with SIGKILL (rank 1, then rank 0, the one holding the output directory's
# lock): the launcher ends the job, and the next run into the same directory is not refused
# by a lock that outlived its process (the lock is the kernel's, released at the process's
# end; the lock file the kill left is only a name). Each rank writes its pid to a file of
# its own, so only this test's processes are killed.
cat > rankpid.sh <<SH
echo \$\$ > "pid-\$OMPI_COMM_WORLD_RANK"
exec "$CHUTE" mc "$Q" --samples 1000000 --out killed --quiet --threads 1
SH
for victim in 1 0; do
    rm -f pid-0 pid-1
    mpi -np 2 sh rankpid.sh > k.txt 2> k.err &
    job=$!
    n=0
    while { [ ! -s pid-$victim ] || [ ! -e killed/.chute.lock ]; } && [ $n -lt 600 ]; do sleep 0.05; n=$((n + 1)); done
    [ -s pid-$victim ] && [ -e killed/.chute.lock ] || { kill -KILL $job; fail "rank $victim never started or locked"; }
    sleep 0.5 # the ranks into their blocks
    kill -KILL "$(cat pid-$victim)"
    n=0
    while kill -0 $job 2> /dev/null && [ $n -lt 600 ]; do sleep 0.05; n=$((n + 1)); done
    kill -0 $job 2> /dev/null && { kill -KILL $job; fail "mpirun still runs 30 s after rank $victim was killed"; }
    wait $job 2> /dev/null
    run 0 "$CHUTE" mc "$Q" --samples 10 --seed 11 --out killed --quiet
    grep -q '"seed": 11' killed/summary.json || fail "after rank $victim was killed: the next run wrote no set"
    run 0 mpi -np 2 "$CHUTE" mc "$Q" --samples 10 --seed 12 --out killed --quiet --threads 1
    grep -q '"seed": 12' killed/summary.json || fail "after rank $victim was killed: the next MPI run wrote no set"
done

# Commands other than mc are not run once per rank.
run 2 mpi -np 2 "$CHUTE" sim "$Q" --out simd
grep -q "only \`chute mc\` runs over MPI ranks" err.txt || fail "chute sim under mpirun is not refused"
echo "cli_mpi: ok"
