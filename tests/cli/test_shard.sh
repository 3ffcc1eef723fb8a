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

# Streamed (memory flat in N): the shards read in blocks give `chute mc --stream`'s files, in
# blocks smaller than a shard and not dividing it (7), with a subsample that ends inside the
# second shard (100), and with the defaults (one block a shard).
run 0 "$CHUTE" mc quick.yaml --samples $N --stream --stream-block 7 --subsample 100 --out single_s --quiet
run 0 "$CHUTE" merge sh2/shard-2-of-3.samples sh3/shard-3-of-3.samples sh1/shard-1-of-3.samples --stream \
    --stream-block 7 --subsample=100 --out merged_s
same_outputs single_s merged_s
grep -q "streamed .* show the first 100 samples" out.txt || fail "the streamed merge does not say its subsample: $(cat out.txt)"
run 0 "$CHUTE" mc quick.yaml --samples $N --stream --out single_s2 --quiet
run 0 "$CHUTE" merge sh1/shard-1-of-3.samples sh2/shard-2-of-3.samples sh3/shard-3-of-3.samples --stream --out merged_s2
same_outputs single_s2 merged_s2
cmp -s single/landings.csv merged_s/landings.csv || fail "the streamed merge's landings.csv is not the single run's"
# Records out of index order (as a checkpoint appends them): the streamed merge refuses, naming
# the line; the merge in memory takes them.
{ sed -n '1,/^end /p' sh2/shard-2-of-3.samples; sed '1,/^end /d' sh2/shard-2-of-3.samples | awk 'NR == 1 { first = $0; next } { print } END { print first }'; } > shuffled.samples
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples shuffled.samples sh3/shard-3-of-3.samples --stream --out bad_s
grep -q "shuffled.samples:[0-9]*: sample 82 where 81 was expected: its records are not in index order" err.txt ||
    fail "records out of order are not refused by the streamed merge: $(cat err.txt)"
[ ! -e bad_s/landings.csv ] || fail "a refused streamed merge left a landings.csv"
run 0 "$CHUTE" merge sh1/shard-1-of-3.samples shuffled.samples sh3/shard-3-of-3.samples --out merged_shuffled
same_outputs single merged_shuffled
run 2 "$CHUTE" merge sh1/shard-1-of-3.samples --stream-block 0 --out bad_s
grep -q "stream-block" err.txt || fail "a bad --stream-block is not refused: $(cat err.txt)"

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

# fnv32 FILE: FNV-1a 32-bit of FILE's bytes (a sample file's check line), in sh arithmetic.
fnv32() {
    h=2166136261
    for b in $(od -An -v -tu1 "$1"); do h=$(( ((h ^ b) * 16777619) & 4294967295 )); done
    printf '%08x' "$h"
}
# to_format1 IN OUT: the sample file IN as chute 1.2.0 wrote it (chute-samples 1: the header
# without the sets lines, its check line recomputed).
to_format1() {
    n=$(grep -n '^end ' "$1" | head -1 | cut -d: -f1)
    head -n $((n - 1)) "$1" | sed '1s/^chute-samples 2$/chute-samples 1/; /^sets [0-9]*$/d; /^set /d' > "$WORK/.head"
    { cat "$WORK/.head"; echo "end $(fnv32 "$WORK/.head")"; tail -n +$((n + 1)) "$1"; } > "$2"
    head -1 "$2" | grep -q '^chute-samples 1$' || fail "to_format1 $1: no format-1 header"
}

# Format-1 shards (no --set record) of a run without --set: merged as before, alone or mixed.
for k in 1 2 3; do to_format1 "sh$k/shard-$k-of-3.samples" "old$k.samples"; done
grep -q '^sets 0$' sh1/shard-1-of-3.samples || fail "a shard without --set does not record 'sets 0'"
run 0 "$CHUTE" merge old1.samples old2.samples old3.samples --out merged-old
same_outputs single merged-old
run 0 "$CHUTE" merge old1.samples sh2/shard-2-of-3.samples sh3/shard-3-of-3.samples --out merged-mixed
same_outputs single merged-mixed

# Shards run with --set: the files record the options in order, escaped (the values are YAML
# flow text: spaces, commas, brackets, quotes, a backslash, a newline), merge applies them
# again and writes the one-shot run's files, summary.json's "sets" included.
NL='
'
S1='wind.gust.psi_m_s=4'
S2="zones=[{name: \"DZ \\\"a\\\\b\\\", 1\", points_m: [[-40, -40], [40, -40], [40, 40], [-40, 40]]}]"
S3="wind.mean=[1,${NL} 0.5, 0]"
run 0 "$CHUTE" mc quick.yaml --samples 60 --set "$S1" --set "$S2" --set "$S3" --out set-single --quiet
grep -q 'psi_m_s=4' set-single/summary.json || fail "the one-shot run does not record its --set"
grep -q 'DZ' set-single/summary.json || fail "the one-shot run has no zone (test config)"
for k in 1 2; do
    run 0 "$CHUTE" mc quick.yaml --samples 60 --set "$S1" --set "$S2" --set "$S3" --shard $k/2 --out "set$k" --quiet
done
grep -q '^sets 3$' set1/shard-1-of-2.samples || fail "the shard does not record its 3 --set options"
[ "$(grep '^set ' set1/shard-1-of-2.samples | sed -n 3p)" = 'set wind.mean=[1,\x0a 0.5, 0]' ] ||
    fail "the third --set is not recorded escaped: $(grep '^set ' set1/shard-1-of-2.samples)"
run 0 "$CHUTE" merge set2/shard-2-of-2.samples set1/shard-1-of-2.samples --out set-merged
same_outputs set-single set-merged
"$CHECK" set-merged > /dev/null || fail "the merged summary (with --set) does not match its landings"

# Shards with different --set lists: refused, both lists named.
run 0 "$CHUTE" mc quick.yaml --samples 60 --set wind.gust.psi_m_s=5 --set "$S2" --set "$S3" --shard 2/2 \
    --out set-other --quiet
run 2 "$CHUTE" merge set1/shard-1-of-2.samples set-other/shard-2-of-2.samples --out bad-sets
grep "set1/shard-1-of-2.samples was run with --set 'wind.gust.psi_m_s=4'" err.txt |
    grep -q "set-other/shard-2-of-2.samples with --set 'wind.gust.psi_m_s=5'" ||
    fail "shards of different --set lists are not refused with both lists: $(cat err.txt)"
run 0 "$CHUTE" mc quick.yaml --samples 60 --shard 2/2 --out set-none --quiet
run 2 "$CHUTE" merge set1/shard-1-of-2.samples set-none/shard-2-of-2.samples --out bad-sets2
grep -q "set-none/shard-2-of-2.samples with no --set: not the same run" err.txt ||
    fail "a shard without --set is not refused against one with: $(cat err.txt)"

# Format-1 shards of a run with --set do not say so: the merge cannot apply them and says why.
to_format1 set1/shard-1-of-2.samples oldset1.samples
to_format1 set2/shard-2-of-2.samples oldset2.samples
run 2 "$CHUTE" merge oldset1.samples oldset2.samples --out bad-sets3
grep "with no --set gives the fingerprint" err.txt | grep -q "format 1" ||
    fail "format-1 shards run with --set are not explained: $(cat err.txt)"
for d in bad-sets bad-sets2 bad-sets3; do [ ! -e "$d" ] || fail "a refused merge made $d"; done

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
