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
# summary.json's "until" block records the stop (checked here), and is what the fixed run lacks.
until_of() { awk '/^  "until": \{/ { u = 1 } u { print } u && /^  \}/ { exit }' "$1"; }
until_of u/summary.json | grep -q "\"samples\": $n," || fail "summary.json until.samples is not $n: $(until_of u/summary.json)"
until_of u/summary.json | grep -q '"met": true' || fail "summary.json until.met: $(until_of u/summary.json)"
until_of u/summary.json | grep -q '"expression": "se(cep) < 0.3 m"' || fail "summary.json until.expression: $(until_of u/summary.json)"
until_of u/summary.json | grep -q '"cap": 5000' || fail "summary.json until.cap: $(until_of u/summary.json)"
strip() { awk '/^  "until": \{/ { u = 1 } !u { print } u && /^  \}/ { u = 0 }' "$1" |
    grep -v '"wall_time_s"\|"samples_per_s"\|"threads"\|"threads_requested"'; }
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
bad_until "se(p_zone) < 0.01" "se(p_zone) < 0.01: the config has no drop zone"
bad_until "se(p_any) < 0.01" "the config has no drop zone"
bad_until "se(p_zone) < 0.01 m" "se(p_zone) has no unit"
bad_until "se(p_zone[U) < 0.01" "expected p_zone\[NAME\]"

# 5. se(p_zone[U]) on a config with two zones: P(in U) and its binomial se sqrt(p (1 - p) / n)
# (recomputed here from summary.json's counts) below the target at the stop, not at the
# previous check; the run is the fixed run of its N to the bit; a zone name it lacks is refused.
cat > zz.yaml <<'Y'
samples: 150
wind:
  mean: [5, 0, 0]
  gust: {mode: 3d, psi_m_s: 8}
zones:
  - name: U
    points_m: [[200, -60], [200, 60], [245, 60], [245, 0], [265, 0], [265, 60], [310, 60], [310, -60]]
  - name: east strip
    points_m: [[250, -200], [400, -200], [400, 200], [250, 200]]
Y
run 0 "$CHUTE" mc zz.yaml --until "se(p_zone[U]) < 0.035" --samples 2000 --threads 2 --out z --quiet
line=$(grep '^until' out.txt) || fail "no until line: $(cat out.txt)"
echo "$line"
n=$(echo "$line" | sed -n 's/.*met at N = \([0-9]*\):.*/\1/p')
pn=$(echo "$line" | sed -n 's/.*(at N = \([0-9]*\): se.*/\1/p')
[ -n "$n" ] && [ -n "$pn" ] || fail "cannot read N and the previous N from: $line"
# The first zone's counts in summary.json, the se from them, and the previous check's se.
k=$(awk '/^  "zones": \[/ { z = 1 } z && $1 == "\"inside\":" { v = $2; sub(/,/, "", v); print v; exit }' z/summary.json)
nz=$(awk '/^  "zones": \[/ { z = 1 } z && $1 == "\"n\":" { v = $2; sub(/,/, "", v); print v; exit }' z/summary.json)
se=$(until_of z/summary.json | awk '$1 == "\"se\":" { v = $2; sub(/,/, "", v); print v }')
pse=$(until_of z/summary.json | awk '$1 == "\"previous_se\":" { v = $2; sub(/,/, "", v); print v }')
[ "$nz" = "$n" ] || fail "zone n $nz, stopped at N = $n (no sample failed here)"
awk -v k="$k" -v n="$nz" -v se="$se" -v pse="$pse" 'BEGIN { p = k / n; want = sqrt(p * (1 - p) / n)
    exit !(k > 0 && k < n && (se - want) ^ 2 <= (1e-12 * want) ^ 2 && se < 0.035 && pse >= 0.035) }' ||
    fail "se $se: expected sqrt(p (1 - p) / n) of $k of $nz, below 0.035, the previous ($pse) not"
"$CHECK" z || fail "p_zone: summary.json (its until.se among them) does not match landings.csv"
until_of z/summary.json | grep -q '"zone_name": "U"' || fail "summary.json until.zone_name: $(until_of z/summary.json)"
run 0 "$CHUTE" mc zz.yaml --samples "$n" --threads 1 --out zf --quiet
cmp z/landings.csv zf/landings.csv || fail "p_zone: landings.csv differs from --samples $n"
strip z/summary.json > z.json
strip zf/summary.json > zf.json
cmp z.json zf.json || { diff z.json zf.json >&2; fail "p_zone: summary.json differs from --samples $n"; }
# By index, and the union: the same machinery; a missing name lists the zones.
run 0 "$CHUTE" mc zz.yaml --until "se(p_zone[1]) < 0.5" --samples 100 --out z1 --quiet
until_of z1/summary.json | grep -q '"zone_name": "east strip"' || fail "p_zone[1] is not the second zone"
run 0 "$CHUTE" mc zz.yaml --until "se(p_any) < 0.5" --samples 100 --out za --quiet
until_of za/summary.json | grep -q '"zone": null' || fail "p_any: $(until_of za/summary.json)"
# A zone every landing is in: the se would be 0 from the first block; there is none, and the
# run goes to the cap instead of stopping at 100 samples on no information.
run 0 "$CHUTE" mc zz.yaml --until "se(p_zone) < 0.5" --samples 110 --out zall --quiet \
    --set 'zones=[{name: all, points_m: [[-10000, -10000], [10000, -10000], [10000, 10000], [-10000, 10000]]}]'
grep -q "^until .*NOT met: stopped at N = 110 .*se nan" out.txt || fail "P = 1 so far met a target: $(grep '^until' out.txt)"
"$CHECK" zall || fail "p_zone at P = 1: summary.json does not match"
run 2 "$CHUTE" mc zz.yaml --until "se(p_zone[field]) < 0.01" --out bad --quiet
grep -q "no zone 'field' in the config (its zones: 'U', 'east strip'" err.txt || fail "unknown zone: $(cat err.txt)"
[ ! -e bad ] || fail "an unknown zone made the output directory"
echo "PASS"
