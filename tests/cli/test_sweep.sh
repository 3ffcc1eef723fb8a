# --set KEY=VALUE and `chute study CONFIG --sweep` (issue 11, part 3):
#   - --set changes exactly what the same key in the file changes: the resolved config and the
#     statistics in summary.json are the file's, byte for byte;
#   - a bad key or value is refused with the file's message shape, naming the option;
#   - each row of a sweep is the separate `chute mc --set` run of its value, to the bit
#     (both write %.17g, so the text is compared);
#   - a two-key grid has one row per pair, the first key outer; bad sweeps are refused (exit 2).
. "$(dirname "$0")/lib.sh"

# A field of summary.json: the line of "KEY": [a, b] or "KEY": c within "stats", as text.
stat_of() {
    awk -v k="\"$2\":" '$1 == "\"stats\":" { s = 1 } s && $1 == k { $1 = ""; sub(/^ /, ""); sub(/,$/, ""); print; exit }' "$1"
}
# The "config" object of summary.json (the resolved config), without the file's own name.
config_of() {
    awk '/^  "config": \{/ { c = 1 } c { print } c && /^  \}/ { exit }' "$1" | grep -v '"path":\|"file":'
}

# --set = the file: quick.yaml with psi 4 written into it, against quick.yaml --set psi 4.
sed 's/psi_m_s: 8/psi_m_s: 4/' "$EX/quick.yaml" > quick4.yaml
grep -q "psi_m_s: 4" quick4.yaml || fail "could not make quick4.yaml"
run 0 "$CHUTE" mc quick4.yaml --out file4 --quiet
run 0 "$CHUTE" mc "$EX/quick.yaml" --set wind.gust.psi_m_s=4 --out set4 --quiet
config_of file4/summary.json > file4.config
config_of set4/summary.json > set4.config
[ -s file4.config ] || fail "no config object in summary.json"
cmp -s file4.config set4.config || { diff file4.config set4.config >&2; fail "--set resolved another config than the file"; }
for k in mean std cep_mean; do
    [ "$(stat_of file4/summary.json $k)" = "$(stat_of set4/summary.json $k)" ] || fail "--set: stats $k differ from the file's"
done
cmp -s file4/landings.csv set4/landings.csv || fail "--set: landings differ from the file's"
# A list value, repeatable, applied in order (the last wins).
run 0 "$CHUTE" mc "$EX/quick.yaml" --set 'release.position_m=[0, 0, 100]' --set release.altitude_m=140 --out list --quiet
grep -q '"position_m": \[0, 0, 140\]' list/summary.json || fail "--set release.position_m then altitude_m: $(grep position_m list/summary.json)"

# A relative path in --set starts in the current directory (not the config's): the T2 table
# copied here is canopy.variant T2, to the bit.
cp "$SRC/data/canopy-T2.csv" t2.csv
run 0 "$CHUTE" mc "$EX/quick.yaml" --set canopy.coefficients_csv=t2.csv --out csv2 --quiet
run 0 "$CHUTE" mc "$EX/quick.yaml" --set canopy.variant=T2 --out var2 --quiet
cmp -s csv2/landings.csv var2/landings.csv || fail "--set canopy.coefficients_csv=t2.csv is not canopy.variant T2"
cmp -s csv2/landings.csv set4/landings.csv && fail "T2 lands as T1 at psi 4: the test cannot tell"

# One field of an uncertain input is merged into its mapping: sd 40 over sd 20 = sd 40 given whole.
run 0 "$CHUTE" mc "$EX/quick.yaml" --set 'uncertain.payload_mass_kg={distribution: normal, mean: 1000, sd: 20}' \
    --set uncertain.payload_mass_kg.sd=40 --out sd40a --quiet
run 0 "$CHUTE" mc "$EX/quick.yaml" --set 'uncertain.payload_mass_kg={distribution: normal, mean: 1000, sd: 40}' \
    --out sd40b --quiet
cmp -s sd40a/landings.csv sd40b/landings.csv || fail "uncertain.payload_mass_kg.sd=40 is not sd: 40 given whole"
cmp -s sd40a/landings.csv "$WORK/set4/landings.csv" && fail "the mass spread changed nothing: the test cannot tell"
run 2 "$CHUTE" mc "$EX/quick.yaml" --set uncertain.payload_mass_kg.sd=20
[ "$(cat err.txt)" = "--set uncertain.payload_mass_kg.sd=20: uncertain.payload_mass_kg: a normal distribution needs mean and sd" ] \
    || fail "a field of an input that has none: $(cat err.txt)"

# Bad overrides: the file's message shape, naming the option; nothing written.
run 2 "$CHUTE" mc "$EX/quick.yaml" --set wind.gust.psi_m_s=-1 --out bad1
[ "$(cat err.txt)" = "--set wind.gust.psi_m_s=-1: wind.gust.psi_m_s: must be >= 0, got -1" ] || fail "bad value message: $(cat err.txt)"
[ ! -e bad1 ] || fail "a refused --set created the output directory"
run 2 "$CHUTE" mc "$EX/quick.yaml" --set wind.gust.psy_m_s=4
grep -q "^--set wind.gust.psy_m_s=4: wind.gust.psy_m_s: unknown key (did you mean psi_m_s?" err.txt || fail "bad key message: $(cat err.txt)"
run 2 "$CHUTE" mc --set samples
grep -q -- "--set: expected key=value, got 'samples'" err.txt || fail "--set without = : $(cat err.txt)"
run 2 "$CHUTE" sim "$EX/quick.yaml" --set 'release.position_m=[0, 0]'
grep -q "^--set release.position_m=\[0, 0\]: release.position_m: " err.txt || fail "short list message: $(cat err.txt)"
run 2 "$CHUTE" wind --set wind.gust.mode=4d
grep -q "^--set wind.gust.mode=4d: wind.gust.mode: expected 2d, 3d or none, got '4d'" err.txt || fail "enum message: $(cat err.txt)"
run 2 "$CHUTE" config-keys --set samples=4
grep -q "unknown option '--set'" err.txt || fail "config-keys takes no --set"

# A sweep of psi on quick.yaml: each row = `chute mc --set` of its value, to the bit.
run 0 "$CHUTE" study "$EX/quick.yaml" --sweep wind.gust.psi_m_s=4,6,8 --out sw --quiet
need_file sw/study.csv sw/study.json sw/study.svg
[ "$(wc -l < sw/study.csv)" -eq 4 ] || fail "sweep of 3 values: $(wc -l < sw/study.csv) lines"
head -1 sw/study.csv | grep -q "^wind.gust.psi_m_s,samples,ok,failed,fraction_ok,mean_x_m,mean_y_m,std_x_m,std_y_m,cep_m," \
    || fail "study.csv header: $(head -1 sw/study.csv)"
for v in 4 6 8; do
    run 0 "$CHUTE" mc "$EX/quick.yaml" --set wind.gust.psi_m_s=$v --out mc$v --quiet
    [ -n "$(stat_of mc$v/summary.json cep_mean)" ] || fail "no cep_mean in mc$v/summary.json"
    row=$(awk -F, -v v=$v 'NR > 1 && $1 == v { print $6 ", " $7 "|" $8 ", " $9 "|" $10 }' sw/study.csv)
    want="$(stat_of mc$v/summary.json mean | tr -d '[]')|$(stat_of mc$v/summary.json std | tr -d '[]')|$(stat_of mc$v/summary.json cep_mean)"
    [ "$row" = "$want" ] || fail "psi $v: study row '$row', chute mc --set '$want'"
done
[ "$(stat_of mc4/summary.json std)" = "$(stat_of set4/summary.json std)" ] || fail "mc --set 4 twice differ"
# The same points from lo:hi:n.
run 0 "$CHUTE" study "$EX/quick.yaml" --sweep wind.gust.psi_m_s=4:8:3 --out swr --quiet
cut -d, -f1-10 sw/study.csv > a.csv
cut -d, -f1-10 swr/study.csv > b.csv
cmp -s a.csv b.csv || { diff a.csv b.csv >&2; fail "4:8:3 is not 4,6,8"; }
xmllint --noout sw/study.svg 2>/dev/null || { command -v xmllint >/dev/null && fail "study.svg is not well-formed"; }

# A sweep with drop zones (two, one concave): each row's P(in zone) and its Wilson interval,
# per zone and in any zone, are those of the separate `chute mc --set` run's summary.json, to
# the bit (both %.17g text); study.json has them per point and study.svg a P(in zone) panel.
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
run 0 "$CHUTE" study zz.yaml --sweep wind.gust.psi_m_s=4,8 --out swz --quiet
head -1 swz/study.csv | grep -q ",wall_time_s,p_in_U,p_in_U_lo,p_in_U_hi,p_in_east strip,p_in_east strip_lo,p_in_east strip_hi,p_in_any_zone,p_in_any_zone_lo,p_in_any_zone_hi$" \
    || fail "study.csv zone columns: $(head -1 swz/study.csv)"
for v in 4 8; do
    run 0 "$CHUTE" mc zz.yaml --set wind.gust.psi_m_s=$v --out mcz$v --quiet
    # summary.json: p, lo, hi of each zone, then of in_any_zone, in order.
    want=$(awk '/^  "zones": \[/ { z = 1 } /^  "in_any_zone": \{/ { z = 1 } /^  "(geo|config)"/ { z = 0 }
        z && ($1 == "\"p\":" || $1 == "\"lo\":" || $1 == "\"hi\":") { v = $2; sub(/,$/, "", v); printf "%s ", v }' mcz$v/summary.json)
    got=$(awk -F, -v v=$v 'NR > 1 && $1 == v { for (i = 12; i <= NF; i++) printf "%s ", $i }' swz/study.csv)
    [ "$(echo "$want" | wc -w)" -eq 9 ] || fail "psi $v: expected 9 zone numbers in summary.json, got '$want'"
    [ "$got" = "$want" ] || fail "psi $v: study P(in zone) '$got', chute mc --set '$want'"
    awk -v s="$got" 'BEGIN { n = split(s, a, " "); for (i = 1; i <= n; i += 3) if (!(a[i+1] <= a[i] && a[i] <= a[i+2] && a[i+2] > a[i+1])) exit 1 }' \
        || fail "psi $v: an interval does not bracket its P: $got"
done
[ "$(grep -c '"interval": "Wilson score"' swz/study.json)" -eq 4 ] || fail "study.json: expected 2 zones at 2 points"
[ "$(grep -c '"in_any_zone"' swz/study.json)" -eq 2 ] || fail "study.json: no in_any_zone per point"
grep -q "P(in zone), 95 % Wilson interval" swz/study.svg || fail "study.svg has no P(in zone) panel"
xmllint --noout swz/study.svg 2>/dev/null || { command -v xmllint >/dev/null && fail "study.svg with zones is not well-formed"; }
# Without zones the files have no zone columns.
head -1 sw/study.csv | grep -q "p_in_" && fail "a config without zones got zone columns"

# A two-key grid: 2 x 3 rows, the first key outer, each pair once.
run 0 "$CHUTE" study "$EX/quick.yaml" --samples 10 --sweep wind.gust.mode=2d,3d --sweep wind.gust.psi_m_s=4,6,8 --out grid --quiet
[ "$(wc -l < grid/study.csv)" -eq 7 ] || fail "2 x 3 grid: $(wc -l < grid/study.csv) lines"
[ "$(awk -F, 'NR > 1 { printf "%s/%s ", $1, $2 }' grid/study.csv)" = "2d/4 2d/6 2d/8 3d/4 3d/6 3d/8 " ] \
    || fail "grid order: $(awk -F, 'NR > 1 { printf "%s/%s ", $1, $2 }' grid/study.csv)"
# The 3d/8 point of the grid is quick.yaml --samples 10 itself.
run 0 "$CHUTE" mc "$EX/quick.yaml" --samples 10 --out mc10 --quiet
[ "$(awk -F, '$1 == "3d" && $2 == 8 { print $11 }' grid/study.csv)" = "$(stat_of mc10/summary.json cep_mean)" ] \
    || fail "grid point 3d/8 differs from the plain run"

# A second key with more values than the legend holds (16 entries: 3 statistics, the key's
# name, 12 values): 14 values list the first 12 and say "+ 2 more not listed"; the first ten
# lines have ten colours.
run 0 "$CHUTE" study "$EX/quick.yaml" --samples 4 --sweep release.altitude_m=60,100 --sweep wind.gust.psi_m_s=1:14:14 --out many --quiet
grep -q ">= 12<" many/study.svg || fail "the 12th value is not in the legend"
grep -q ">= 13<" many/study.svg && fail "the 13th value is listed beyond the legend's 16 entries"
grep -q ">+ 2 more not listed<" many/study.svg || fail "the legend does not say that 2 values are left out"
colours=$(grep -o '<polyline fill="none" stroke="#[0-9a-f]*" stroke-width="2.00"' many/study.svg | sort -u | wc -l)
[ "$colours" -eq 10 ] || fail "$colours line colours for 14 lines (10 expected: the palette)"
run 0 "$CHUTE" study "$EX/quick.yaml" --samples 4 --sweep release.altitude_m=60,100 --sweep wind.gust.psi_m_s=1:12:12 --out fits --quiet
grep -q "more not listed" fits/study.svg && fail "a legend of 16 entries says some are left out"

# Refused sweeps, before anything runs.
run 2 "$CHUTE" study "$EX/quick.yaml" --sweep wind.gust.psi_m_s=4,-1 --out badsw
[ "$(cat err.txt)" = "--sweep wind.gust.psi_m_s=-1: wind.gust.psi_m_s: must be >= 0, got -1" ] || fail "bad sweep value: $(cat err.txt)"
[ ! -e badsw ] || fail "a refused sweep created the output directory"
run 2 "$CHUTE" study "$EX/quick.yaml" --sweep wind.gust.psi=4,6
grep -q "^--sweep wind.gust.psi=4: wind.gust.psi: unknown key" err.txt || fail "bad sweep key: $(cat err.txt)"
run 2 "$CHUTE" study "$EX/quick.yaml" --sweep wind.gust.psi_m_s=4,,6
grep -q "expected key=v1,v2" err.txt || fail "empty sweep value: $(cat err.txt)"
run 2 "$CHUTE" study "$EX/quick.yaml" --sweep a=1 --sweep b=2 --sweep c=3
run 2 "$CHUTE" study "$EX/quick.yaml" --sweep samples=1,5
grep -q "at least 2 samples" err.txt || fail "samples 1 in a sweep: $(cat err.txt)"
run 2 "$CHUTE" study "$EX/quick.yaml"
grep -q "needs --sweep" err.txt || fail "study CONFIG without --sweep: $(cat err.txt)"
echo "cli_sweep: ok"
