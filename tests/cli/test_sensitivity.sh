# chute sensitivity (issue 11 part 4) on a constructed case: a strong mean wind whose scale is
# uncertain (sd 20 %) against a tiny mass spread (0.05 kg of 1000) and a zero-spread tilt.
# Landing x is then nearly linear in the scale: its first-order and total indices are near
# 1, the mass's near 0, the tilt's exactly 0; the first-order indices sum to about 1 (an
# additive case); the same indices on 1 and 2 threads; SRC gives R^2 near 1; bad usage is
# refused. Landing y is constant (the wind is east, no gusts): no indices, said so.
. "$(dirname "$0")/lib.sh"

cat > windy.yaml <<'YAML'
wind:
  mean:
    - [0,   5.0, 0, 0]
    - [500, 5.0, 0, 0]
  gust: {mode: none}
uncertain:
  wind_scale: {distribution: normal, mean: 1.0, sd: 0.2}
  payload_mass_kg: {distribution: normal, mean: 1000, sd: 0.05}
  tilt_x_deg: {distribution: normal, mean: 0, sd: 0}
release:
  altitude_m: 150
samples: 150
seed: 3
YAML

# get FILE OUTPUT INPUT FIELD: the number of FIELD for INPUT under outputs.OUTPUT.
get() {
    awk -v o="\"$2\": {" -v i="\"input\": \"$3\"," -v k="\"$4\": " '
        index($0, o) { out = 1 } index($0, "\"indices\": null") { out = 0 }
        out && index($0, i) { inp = 1 } out && inp && index($0, k) {
            v = $0; sub(/.*": /, "", v); sub(/,$/, "", v); print v; exit }
        /^        }/ { inp = 0 }' "$1"
}

run 0 "$CHUTE" sensitivity windy.yaml --threads 1 --out s1 --quiet
need_file s1/sensitivity.json s1/sensitivity.svg
grep -q "^wind_scale " out.txt || fail "no wind_scale row in the table: $(cat out.txt)"
grep -q "600 descents" out.txt || fail "the cost (k + 2) N = 600 descents is not printed: $(cat out.txt)"
grep -q '"descents": 600,' s1/sensitivity.json || fail "descents != (2 + 2) * 150"
s_w=$(get s1/sensitivity.json x_m wind_scale first); se_w=$(get s1/sensitivity.json x_m wind_scale first_se)
t_w=$(get s1/sensitivity.json x_m wind_scale total)
s_m=$(get s1/sensitivity.json x_m payload_mass_kg first); se_m=$(get s1/sensitivity.json x_m payload_mass_kg first_se)
t_m=$(get s1/sensitivity.json x_m payload_mass_kg total)
s_t=$(get s1/sensitivity.json x_m tilt_x_deg first); t_t=$(get s1/sensitivity.json x_m tilt_x_deg total)
echo "wind_scale S $s_w +- $se_w ST $t_w; mass S $s_m ST $t_m; tilt $s_t $t_t"
[ -n "$s_w" ] && [ -n "$t_w" ] && [ -n "$s_m" ] && [ -n "$t_t" ] || fail "indices missing from sensitivity.json"
awk -v s="$s_w" -v se="$se_w" -v t="$t_w" -v sm="$s_m" -v sem="$se_m" -v tm="$t_m" 'BEGIN {
    ok = s > 0.8 && t > 0.8 && s > sm && t > tm && tm < 0.01;
    d = s + sm - 1; e = 4 * sqrt(se * se + sem * sem);
    exit !(ok && d < e && -d < e) }' || fail "wind_scale does not dominate, or the first-order indices do not sum to ~1"
[ "$s_t" = 0 ] && [ "$t_t" = 0 ] || fail "the zero-spread tilt got $s_t, $t_t instead of 0"
grep -q '"zero_spread": true' s1/sensitivity.json || fail "zero_spread not marked"
awk '/"y_m": {/ { y = 1 } y && /"indices": null/ { f = 1 } END { exit !f }' s1/sensitivity.json ||
    fail "the constant y got indices"

# 2 threads: the same numbers (wall time aside).
run 0 "$CHUTE" sensitivity windy.yaml --threads 2 --out s2 --quiet
grep -v '"wall_s"' s1/sensitivity.json > a.json
grep -v '"wall_s"' s2/sensitivity.json > b.json
cmp a.json b.json || fail "sensitivity.json differs between 1 and 2 threads"
if command -v xmllint > /dev/null 2>&1; then xmllint --noout s1/sensitivity.svg || fail "sensitivity.svg is not XML"; fi
"$CHECK" --json s1/sensitivity.json || fail "sensitivity.json is not well-formed"

# SRC screening: x is linear in the scale to ~1e-3: R^2 near 1, SRC(wind_scale) near 1.
run 0 "$CHUTE" sensitivity windy.yaml --method src --out s3 --quiet
grep -q '"method": "src"' s3/sensitivity.json || fail "src method not recorded"
r2=$(awk '/"x_m": {/ { x = 1 } x && /"r2": / { v = $0; sub(/.*": /, "", v); sub(/,$/, "", v); print v; exit }' s3/sensitivity.json)
src=$(get s3/sensitivity.json x_m wind_scale src)
awk -v r="$r2" -v s="$src" 'BEGIN { exit !(r > 0.99 && s > 0.99 && s < 1.01) }' || fail "SRC: R^2 $r2, SRC $src"
grep -q '"descents": 150,' s3/sensitivity.json || fail "SRC runs N descents"

# Lands in a zone: a zone from the nominal landing (scale 1) 500 m downwind. Inside iff the
# wind scale is above ~1 (the mass moves x by ~1e-5 of it), so the indicator is a function of
# the scale alone: its first-order and total indices ~1, the mass's ~0, the tilt's 0 exactly;
# its mean is P(in zone) ~ 1/2 (binomial sd 0.03 over the 300 rows of A and B).
run 0 "$CHUTE" sim windy.yaml --out nominal
x0=$(sim_value x_m)
[ -n "$x0" ] || fail "no nominal landing x: $(cat out.txt)"
{ cat windy.yaml; awk -v x="$x0" 'BEGIN { printf "zones:\n  - name: downwind\n    points_m: [[%s, -500], [%s, -500], [%s, 500], [%s, 500]]\n", x, x + 500, x + 500, x }'; } > zoned.yaml
run 0 "$CHUTE" sensitivity zoned.yaml --out s5 --quiet
grep -q '"in_zone": {' s5/sensitivity.json || fail "no in_zone output with a zone"
grep -q '"in_zone": {' s1/sensitivity.json && fail "an in_zone output without zones"
grep -q "^in_zone: .* 1 zone, " out.txt || fail "the table does not explain in_zone: $(cat out.txt)"
zs_w=$(get s5/sensitivity.json in_zone wind_scale first); zt_w=$(get s5/sensitivity.json in_zone wind_scale total)
zt_m=$(get s5/sensitivity.json in_zone payload_mass_kg total); zt_t=$(get s5/sensitivity.json in_zone tilt_x_deg total)
pz=$(awk '/"in_zone": {/ { z = 1 } z && /"mean": / { v = $0; sub(/.*": /, "", v); sub(/,$/, "", v); print v; exit }' s5/sensitivity.json)
echo "in_zone: P $pz; wind_scale S $zs_w ST $zt_w; mass ST $zt_m; tilt ST $zt_t"
awk -v s="$zs_w" -v t="$zt_w" -v tm="$zt_m" -v p="$pz" 'BEGIN { exit !(s > 0.8 && t > 0.8 && tm < 0.05 && p > 0.35 && p < 0.65) }' ||
    fail "in_zone: the wind scale does not decide it, or P is not ~1/2"
[ "$zt_t" = 0 ] || fail "in_zone: the zero-spread tilt got $zt_t"

# Failed samples: a mass N(1000, 600) draws masses <= 0 (invalid_input). Only the mass makes
# a sample fail, so a row is used iff its sample lands in A (seed 1) and in B (AB_mass
# fails with B's mass): the count of both from two plain runs, and a warning.
cat > failing.yaml <<'YAML'
wind:
  gust: {mode: 3d, psi_m_s: 8, zone_thickness_m: 50, z_top_m: 200}
uncertain:
  payload_mass_kg: {distribution: normal, mean: 1000, sd: 600}
release:
  altitude_m: 150
samples: 100
seed: 1
YAML
run 0 "$CHUTE" sensitivity failing.yaml --out s4 --quiet
grep -q "^warning: .* rows left out" out.txt || fail "no warning for the rows left out: $(cat out.txt)"
run 0 "$CHUTE" mc failing.yaml --out ma --quiet
run 0 "$CHUTE" mc failing.yaml --seed 11400714819323198486 --out mb --quiet
both=$(awk -F, 'FNR == 1 { next } FNR == NR { a[$1] = $NF; next } a[$1] == "ok" && $NF == "ok" { n++ } END { print n + 0 }' \
    ma/landings.csv mb/landings.csv)
grep -q "\"rows_used\": $both," s4/sensitivity.json || fail "rows_used is not $both (rows landed in A and B): $(grep rows_used s4/sensitivity.json)"
[ "$both" -lt 100 ] || fail "the failing case did not fail"

# Bad usage.
run 2 "$CHUTE" sensitivity windy.yaml --method anova --out bad
grep -q "expected sobol or src, got 'anova'" err.txt || fail "bad --method: $(cat err.txt)"
cat > calm.yaml <<'YAML'
wind: {gust: {mode: none}}
release: {altitude_m: 150}
YAML
run 2 "$CHUTE" sensitivity calm.yaml --out bad
grep -q "nothing is uncertain" err.txt || fail "nothing uncertain: $(cat err.txt)"
[ ! -e bad ] || fail "a refused run made its output directory"
"$CHUTE" sensitivity --help | grep -q "(k + 2) N descents" || fail "--help does not give the cost"
echo "PASS"
