# Shards for batch schedulers (issue 14): `chute mc --shard K/N` on each part of the samples,
# then `chute merge` gives the single run's outputs byte for byte (same_outputs.sh says which
# bytes are execution facts); shards of another run, missing, overlapping or damaged ones are
# refused with a message naming the files.
. "$(dirname "$0")/lib.sh"
. "$SRC/tests/cli/same_outputs.sh"

# A copy of the quick example with step_retries (landings.csv's extra columns) in the work dir:
# the shards name it by the same relative path, and the test edits it later.
{ cat "$EX/quick.yaml"; echo "step_retries: 1"; } > quick.yaml
N=241 # 3 shards of 81, 80, 80: uneven

run 0 "$CHUTE" mc quick.yaml --samples $N --out single --quiet --threads 2
need_file single/landings.csv single/summary.json single/scatter.svg single/landings.kml
"$CHECK" single > /dev/null || fail "the single run's summary does not match its landings"
head -1 single/landings.csv | grep -q step_s || fail "landings.csv lacks the step columns (test config)"

# The shards, with other thread counts, each into its own directory.
for k in 1 2 3; do
    run 0 "$CHUTE" mc quick.yaml --samples $N --shard $k/3 --out "sh$k" --quiet --threads $(( k % 2 + 1 ))
    need_file "sh$k/shard-$k-of-3.samples"
done
grep -q "^range 0 81$" sh1/shard-1-of-3.samples || fail "shard 1/3 of 241 is not samples 0 .. 80"
grep -q "^range 161 80$" sh3/shard-3-of-3.samples || fail "shard 3/3 of 241 is not samples 161 .. 240"

# Merged in any order: the single run's files.
run 0 "$CHUTE" merge sh3/shard-3-of-3.samples sh1/shard-1-of-3.samples sh2/shard-2-of-3.samples --out merged
same_outputs single merged
no_temporaries merged
"$CHECK" merged > /dev/null || fail "the merged summary does not match its landings"

# A missing shard: refused, naming the samples.
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples sh3/shard-3-of-3.samples --out bad1
grep -q "samples 81 .. 160 are missing" err.txt || fail "a missing shard is not named: $(cat err.txt)"
[ ! -e bad1 ] || fail "a refused merge made its output directory"

# A shard of another seed: refused, naming both files and the seeds.
run 0 "$CHUTE" mc quick.yaml --samples $N --seed 8 --shard 2/3 --out other --quiet
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples other/shard-2-of-3.samples sh3/shard-3-of-3.samples --out bad2
grep "sh1/shard-1-of-3.samples" err.txt | grep "other/shard-2-of-3.samples" | grep -q "seed 7.*seed 8" ||
    fail "a shard of another seed is not refused with both names: $(cat err.txt)"

# Another sample count: refused.
run 0 "$CHUTE" mc quick.yaml --samples 240 --shard 2/3 --out count --quiet
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples count/shard-2-of-3.samples sh3/shard-3-of-3.samples --out bad3
grep -q "241 samples.*240" err.txt || fail "a shard of another sample count is not refused: $(cat err.txt)"

# Overlapping shards of the same run (1/2 holds 0 .. 120, 2/3 holds 81 .. 160): refused, both named.
run 0 "$CHUTE" mc quick.yaml --samples $N --shard 1/2 --out half --quiet
run 2 "$CHUTE" merge half/shard-1-of-2.samples sh2/shard-2-of-3.samples sh3/shard-3-of-3.samples --out bad4
grep -q "half/shard-1-of-2.samples and sh2/shard-2-of-3.samples overlap: both hold samples 81 .. 120" err.txt ||
    fail "overlapping shards are not named: $(cat err.txt)"
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples sh1/shard-1-of-3.samples sh2/shard-2-of-3.samples \
    sh3/shard-3-of-3.samples --out bad5
grep -q "overlap" err.txt || fail "a shard given twice is not refused"

# A damaged record (one digit changed) in the middle of a shard: refused with file:line.
awk 'NR == 20 { sub(/p\+/, "p-") } { print }' sh2/shard-2-of-3.samples > damaged.samples
cmp -s damaged.samples sh2/shard-2-of-3.samples && fail "the test did not damage the shard"
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples damaged.samples sh3/shard-3-of-3.samples --out bad6
grep -q "damaged.samples:20: a damaged sample record" err.txt || fail "a damaged record is not found: $(cat err.txt)"

# Not a sample file.
run 2 "$CHUTE" merge quick.yaml --out bad7
grep -q "quick.yaml:1: not a chute sample file" err.txt || fail "a non-shard file is not refused: $(cat err.txt)"

# The config changed after the shards ran (another psi): the fingerprint refuses the merge.
sed 's/psi_m_s: 8/psi_m_s: 9/' quick.yaml > q2 && mv q2 quick.yaml
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples sh2/shard-2-of-3.samples sh3/shard-3-of-3.samples --out bad8
grep -q "fingerprint" err.txt || fail "a changed config is not refused: $(cat err.txt)"
for d in bad2 bad3 bad4 bad5 bad6 bad7 bad8; do [ ! -e "$d" ] || fail "a refused merge made $d"; done

# Usage errors of --shard.
run 2 "$CHUTE" mc quick.yaml --shard 4/3
grep -q "K/N with 1 <= K <= N" err.txt || fail "--shard 4/3 is not refused"
run 2 "$CHUTE" mc quick.yaml --shard 0/3
run 2 "$CHUTE" mc quick.yaml --samples 2 --shard 1/3
grep -q "more shards than" err.txt || fail "more shards than samples is not refused"

# Started by an MPI launcher (its environment): a command that does not run over ranks says so
# instead of running once per rank; a build without MPI says it has none (mpi_env.c, main.c).
run 2 env PMI_SIZE=2 "$CHUTE" sim quick.yaml --out simd
grep -q "started by an MPI launcher as one of 2 processes" err.txt || fail "no MPI launcher message: $(cat err.txt)"
[ ! -e simd ] || fail "chute sim ran under a launcher"
echo "cli_shard: ok"
