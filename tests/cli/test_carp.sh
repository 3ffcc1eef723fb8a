# chute carp (issue 11): the computed air release point and the release window.
# - Constant 5 m/s east wind on case P, released without forward speed: the CARP is about
#   255 m upwind (west) of the target (the drift); an independent `chute mc` released there
#   lands its mean within 3 standard errors of the target; the command's own check run lands
#   it there up to rounding (the cloud moves rigidly with an altitude-only wind).
# - The same with a wind that varies with height, and with forward speed.
# - The window's ends: an independent recount (awk, from landings.csv, the cloud released at
#   the CARP) gives P >= threshold at each end and P < threshold one grid step beyond.
# - Bad carp and zones configs: file:line:col messages, exit 2.
. "$(dirname "$0")/lib.sh"

# Value of key K inside the JSON object opened by line `"BLOCK": {` (pretty-printed, one key a line).
json_in() {
    awk -v b="\"$2\": {" -v k="\"$3\":" 'index($0, b) { on = 1; next } on && index($0, k) { v = $0; sub(/.*": */, "", v);
        sub(/,$/, "", v); gsub(/"/, "", v); print v; exit } on && /^ *}/ { on = 0 }' "$1"
}
json_top() { awk -v k="  \"$2\":" 'index($0, k) == 1 { v = $0; sub(/.*": */, "", v); sub(/,$/, "", v); print v; exit }' "$1"; }

# |mean - target| < 3 se, per axis, from summary.json's stats (mean, se_mean on one line each).
check_mean_on() {
    awk -v tx="$2" -v ty="$3" '
        /"mean": \[/ && !m { s = $0; sub(/.*\[/, "", s); gsub(/[^-0-9.e,]/, "", s); split(s, a, ","); mx = a[1]; my = a[2]; m = 1 }
        /"se_mean": \[/ && !e { s = $0; sub(/.*\[/, "", s); gsub(/[^-0-9.e,]/, "", s); split(s, a, ","); sx = a[1]; sy = a[2]; e = 1 }
        END { dx = mx - tx; dy = my - ty; if (dx < 0) dx = -dx; if (dy < 0) dy = -dy;
              if (!(m && e) || dx > 3 * sx || dy > 3 * sy) { printf "mean %s %s se %s %s\n", mx, my, sx, sy; exit 1 } }' "$1"
}

cat > const.yaml <<'Y'
samples: 80
wind:
  mean: [5, 0, 0]
target: {x_m: 40, y_m: -20}
zones:
  - name: square
    points_m: [[-10, -70], [90, -70], [90, 30], [-10, 30]]
carp:
  heading_deg: 90
  ground_speed_m_s: 0
  threshold: 0.9
  half_length_m: 200
  step_m: 2
Y
run 0 "$CHUTE" carp const.yaml --out c1 --quiet
need_file c1/carp.json c1/carp.csv c1/carp.svg c1/landings.csv
grep -q "rigid shift" out.txt || fail "the output does not say the rigid shift is used"
cx=$(json_in c1/carp.json carp x_m); cy=$(json_in c1/carp.json carp y_m)
awk -v x="$cx" -v y="$cy" 'BEGIN { d = 40 - x; if (!(d > 245 && d < 265) || y > -10 || y < -30) exit 1 }' ||
    fail "CARP ($cx, $cy) is not about 255 m west of the target (40, -20)"
res=$(json_in c1/carp.json check residual_m)
awk -v r="$res" 'BEGIN { exit !(r < 1e-3) }' || fail "the check run's mean is $res m from the target (rigid shift: rounding only)"
# An independent Monte Carlo run released at the CARP.
cat > at.yaml <<Y
samples: 80
wind:
  mean: [5, 0, 0]
target: {x_m: 40, y_m: -20}
release:
  position_m: [$cx, $cy, 1000]
Y
run 0 "$CHUTE" mc at.yaml --out m1 --quiet
check_mean_on m1/summary.json 40 -20 || fail "chute mc released at the CARP misses the target by more than 3 se"

# The window's ends against an independent recount of the cloud at the CARP (heading 90: u = east).
lo=$(json_in c1/carp.json window start_offset_m); hi=$(json_in c1/carp.json window end_offset_m)
[ -n "$lo" ] && [ -n "$hi" ] || fail "no release window in carp.json"
count() { # P(in square) of landings.csv shifted east by $1
    awk -F, -v o="$1" 'NR > 1 && $7 == "ok" { n++; x = $2 + o; y = $3; if (x > -10 && x < 90 && y > -70 && y < 30) k++ }
        END { printf "%.12f\n", k / n }' c1/landings.csv
}
for e in "$lo -2" "$hi 2"; do
    set -- $e
    pin=$(count "$1"); pout=$(count "$(awk -v a="$1" -v b="$2" 'BEGIN { print a + b }')")
    awk -v a="$pin" -v b="$pout" 'BEGIN { exit !(a >= 0.9 && b < 0.9) }' ||
        fail "window end $1 m: recount P = $pin there, $pout one step beyond (threshold 0.9)"
done
# The csv agrees with the recount at the CARP.
p0=$(awk -F, 'NR > 1 && $1 == 0 { print $7 }' c1/carp.csv); r0=$(count 0)
awk -v a="$p0" -v b="$r0" 'BEGIN { d = a - b; exit !(d < 1e-12 && d > -1e-12) }' || fail "carp.csv P at 0 = $p0, recount $r0"

# A wind that varies with height, forward speed 30 m/s toward the north-east (from 300 m: quicker).
cat > shear.yaml <<'Y'
samples: 120
release: {altitude_m: 300}
wind:
  mean: [[0, 2, -1], [150, 6, 1], [400, 9, 3]]
zones:
  - points_m: [[-60, -60], [60, -60], [60, 60], [-60, 60]]
carp:
  heading_deg: 45
  ground_speed_m_s: 30
  half_length_m: 300
  step_m: 5
Y
run 0 "$CHUTE" carp shear.yaml --out c2 --quiet
cx=$(json_in c2/carp.json carp x_m); cy=$(json_in c2/carp.json carp y_m)
res=$(json_in c2/carp.json check residual_m)
awk -v r="$res" 'BEGIN { exit !(r < 1e-3) }' || fail "height-varying wind: check run residual $res m"
t=$(json_top c2/carp.json time_s)
awk -v t="$t" 'BEGIN { exit !(t < 0) }' || fail "the release should come before the aim point (time $t s)"
cat > at2.yaml <<Y
samples: 120
wind:
  mean: [[0, 2, -1], [150, 6, 1], [400, 9, 3]]
release:
  position_m: [$cx, $cy, 300]
  velocity_m_s: [21.213203435596427, 21.213203435596423, -19.2]
target: {x_m: 0, y_m: 0}
Y
run 0 "$CHUTE" mc at2.yaml --out m2 --quiet
check_mean_on m2/summary.json 0 0 || fail "height-varying wind: chute mc released at the CARP misses the target"

# Geographic: carp.geojson and carp.kml, well-formed; the printed UTM line.
cat > geo.yaml <<'Y'
samples: 60
wind:
  mean: [5, 0, 0]
release: {altitude_m: 300, latitude_deg: 47.5, longitude_deg: 8.25}
zones:
  - points_deg: [[47.4995, 8.2490], [47.4995, 8.2510], [47.5005, 8.2510], [47.5005, 8.2490]]
carp: {heading_deg: 270, ground_speed_m_s: 20, half_length_m: 200, step_m: 5}
Y
run 0 "$CHUTE" carp geo.yaml --out c3 --quiet
need_file c3/carp.geojson c3/carp.kml
grep -q "UTM 32T" out.txt || fail "no UTM coordinates in the summary"
grep -q "MGRS 32T MT" out.txt || fail "no MGRS coordinates in the summary"
if command -v xmllint > /dev/null 2>&1; then
    xmllint --noout c3/carp.kml c1/carp.svg || fail "carp.kml or carp.svg is not well-formed XML"
fi
"$CHECK" --json c3/carp.geojson || fail "carp.geojson is not well-formed JSON"
grep -q '"kind": "release_window"' c3/carp.geojson || fail "no release window in carp.geojson"

# Bad configs: file:line:col and the key.
bad() { # NAME EXPECTED-TEXT, config on stdin
    cat > "$1.yaml"
    run 2 "$CHUTE" carp "$1.yaml" --out bad
    grep -q "^$1.yaml:[0-9]*:[0-9]*: $2" err.txt || { cat err.txt >&2; fail "$1: expected '$1.yaml:L:C: $2'"; }
    [ ! -e bad ] || fail "$1: a bad config left an output directory"
}
printf 'carp:\n  heading_deg: 90\n  zone: 3\nzones:\n  - points_m: [[0, 0], [1, 0], [0, 1]]\n' | bad badzone "carp.zone: zone 3 does not exist (the config has 1 zone,"
printf 'zones:\n  - points_m: [[0, 0], [1, 0]]\ncarp: {heading_deg: 90}\n' | bad twovert "zones\[0\].points_m: a zone needs at least 3"
printf 'zones:\n  - points_m: [[0, 0], [1, 1], [2, 2], [0, 0]]\ncarp: {heading_deg: 90}\n' | bad flat "zones\[0\].points_m: the zone has no area"
printf 'zones:\n  - points_deg: [[47, 8], [47, 8.1], [47.1, 8]]\ncarp: {heading_deg: 90}\n' | bad nogeo "zones\[0\].points_deg: a zone in latitude/longitude needs"
printf 'zones:\n  - points_m: [[0, 0], [1, 0], [0, 1]]\n    points_deg: [[47, 8], [47, 8.1], [47.1, 8]]\n' | bad both "zones\[0\]"
printf 'zones:\n  - name: a\n' | bad nopoints "zones\[0\]: needs points_m"
printf 'carp:\n  heading_deg: 90\n  threshold: 1.5\n' | bad thr "carp.threshold"
printf 'carp:\n  ground_speed_m_s: 50\n' | bad nohead "carp.heading_deg: needed"
printf 'carp:\n  heading_deg: 90\n  aim: max_p\n' | bad maxp "carp.aim: max_p needs a zone"
printf 'carp:\n  heading_deg: 90\n  colour: red\n' | bad unknown "carp.colour"
echo "cli_carp: ok"
