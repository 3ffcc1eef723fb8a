# chute mc --until (issue 11 part 5): a convergence-controlled run stops at the first block
# whose standard error is below the target (the previous check's was not), and its outputs
# are those of a fixed run of the final N, to the bit; bad expressions are refused (exit 2).
. "$(dirname "$0")/lib.sh"

# 1. se(cep) < 0.3 m on examples/quick.yaml (se ~0.72 m at N = 100: a few blocks).
run 0 "$CHUTE" mc "$EX/quick.yaml" --until "se(cep) < 0.3 m" --samples 5000 --threads 2 --out u --quiet
line=$(grep '^until' out.txt) || fail "no until line: $(cat out.txt)"
echo "$line"
echo "$line" | grep -q "met at N = " || fail "target not met: $line"
n=$(echo "$line" | sed -n 's/.*met at N = \([0-9]*\):.*/\1/p')
se=$(echo "$line" | sed -n 's/.*, se \([0-9.e+-]*\) m.*/\1/p')
pn=$(echo "$line" | sed -n 's/.*(at N = \([0-9]*\): se.*/\1/p')
pse=$(echo "$line" | sed -n 's/.*(at N = [0-9]*: se \([0-9.e+-]*\) m).*/\1/p')
[ -n "$n" ] && [ -n "$se" ] && [ -n "$pn" ] && [ -n "$pse" ] || fail "cannot read N, se, previous N, se from: $line"
awk -v se="$se" -v pse="$pse" -v n="$n" -v pn="$pn" 'BEGIN { exit !(se < 0.3 && pse >= 0.3 && pn < n && n < 5000) }' ||
    fail "expected se < 0.3 <= previous se and previous N < N < 5000: $line"
# The summary agrees with the landings (independent recomputation), and records N samples.
"$CHECK" u || fail "summary.json does not match landings.csv"
grep -q "\"samples\": $n," u/summary.json || fail "summary.json does not record samples = $n"

# 2. The fixed-N run of the final N, on 1 thread: the same files, bit for bit (wall time aside).
run 0 "$CHUTE" mc "$EX/quick.yaml" --samples "$n" --threads 1 --out f --quiet
cmp u/landings.csv f/landings.csv || fail "landings.csv differs from --samples $n"
cmp u/convergence.csv f/convergence.csv || fail "convergence.csv differs from --samples $n"
strip() { grep -v '"wall_time_s"\|"samples_per_s"\|"threads"\|"threads_requested"' "$1"; }
strip u/summary.json > u.json
strip f/summary.json > f.json
cmp u.json f.json || { diff u.json f.json >&2; fail "summary.json differs from --samples $n"; }

# 3. A target the cap does not allow: stops at the cap and says so (exit 0: the run is good).
run 0 "$CHUTE" mc "$EX/quick.yaml" --until "se(std_x) <= 0.001" --samples 150 --out c --quiet
grep -q "^until .*NOT met: stopped at N = 150" out.txt || fail "cap not reported: $(cat out.txt)"
grep -q '"samples": 150,' c/summary.json || fail "capped run does not record 150 samples"

# 4. Bad expressions: exit 2, a message that says what was expected, no output directory.
bad_until() {
    run 2 "$CHUTE" mc "$EX/quick.yaml" --until "$1" --out bad --quiet
    grep -q "chute mc: --until: .*$2" err.txt || fail "--until '$1': expected a message with '$2', got: $(cat err.txt)"
    [ ! -e bad ] || fail "--until '$1' made the output directory"
}
bad_until "cep < 1" "expected se(STAT) < VALUE"
bad_until "se(median) < 1" "unknown statistic 'median'"
bad_until "se(cep) > 1" "expected '<' or '<='"
bad_until "se(cep) < -1" "a target > 0"
bad_until "se(cep) < 1 km" "the unit of se(cep) is m"
bad_until "se(cep < 1" "expected ')'"
bad_until "se(p_zone) < 0.01" "needs a drop zone"
echo "PASS"
