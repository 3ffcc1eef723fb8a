# Messages that blame the input at fault (issue 19): a value set with --set is named as
# "--set KEY=VALUE", never as a line of the file; a library refusal names the key that gave
# the value (the ground for the gust zones' bottom, the release for a height no zone
# reaches); a far target or zone is refused unless release.max_range_m allows it; landings
# that overflow the statistics name their sample; a sounding's wind is refused at its line.
. "$(dirname "$0")/lib.sh"

cp "$EX/quick.yaml" quick.yaml
# --set KEY=VALUE, and not "quick.yaml:" before it.
blamed_on_set() {
    set_arg=$1
    shift
    run 2 "$CHUTE" mc quick.yaml --samples 2 --out o --set "$set_arg" "$@"
    grep -qF -- "--set $set_arg: ${set_arg%%=*}:" err.txt || fail "--set $set_arg: not blamed on itself: $(cat err.txt)"
    if grep -q "quick.yaml" err.txt; then fail "--set $set_arg: blamed on the file: $(cat err.txt)"; fi
    [ ! -e o ] || fail "--set $set_arg: output left"
}
blamed_on_set atmosphere.pressure_Pa=1e308 --set atmosphere.model=constant
blamed_on_set atmosphere.temperature_K=1e300 --set atmosphere.model=constant
blamed_on_set release.ground_altitude_m=-1e308
grep -qF "the bottom of the gust zones: wind gust z_bottom_m must be in" err.txt || fail "ground: $(cat err.txt)"
blamed_on_set release.altitude_m=1e300
grep -qF "is above any gust zone the model takes" err.txt || fail "release: $(cat err.txt)"

# A release no gust zone can reach, in a file without wind.gust: the release is at fault.
printf 'release:\n  altitude_m: 1e300\n' > high.yaml
run 2 "$CHUTE" mc high.yaml --samples 2 --out o
grep -qF "high.yaml:2:15: release.altitude_m: the release (highest body at 1e+300 m)" err.txt || fail "high: $(cat err.txt)"

# Far targets and zones: refused (exit 2, the key and the distance); release.max_range_m lets them.
cat > far.yaml <<'YAML'
release: {altitude_m: 300, latitude_deg: 47.25, longitude_deg: 5.1}
target: {latitude_deg: 47.25, longitude_deg: 25.1}
samples: 4
YAML
run 2 "$CHUTE" mc far.yaml --out o
grep -qF "far.yaml:2:" err.txt && grep -qF "target.latitude_deg: the target (47.25, 25.1) is 1505.4 km from the release" err.txt \
    || fail "far target: $(cat err.txt)"
sed 's/longitude_deg: 5.1}/longitude_deg: 5.1, max_range_m: 2e6}/' far.yaml > far-ok.yaml
run 0 "$CHUTE" mc far-ok.yaml --out o --quiet
grep -q '"target"' o/summary.json || fail "far-ok: no summary"
rm -rf o
cat > zone-far.yaml <<'YAML'
release: {altitude_m: 300, latitude_deg: 47.25, longitude_deg: 5.1, max_range_m: 1e7}
zones:
  - points_deg: [[5.10, 47.25], [5.11, 47.25], [5.11, 47.26], [5.10, 47.26]]
samples: 4
YAML
run 0 "$CHUTE" mc zone-far.yaml --out o --quiet
grep -q '"inside": 0' o/summary.json || fail "zone-far: not run with the zone: $(grep -A3 zones o/summary.json)"
rm -rf o

# A landing at 1.7e307 m in a shard: the merge names the sample (in memory and streamed).
run 0 "$CHUTE" mc quick.yaml --samples 10 --shard 1/2 --out sh1 --quiet
run 0 "$CHUTE" mc quick.yaml --samples 10 --shard 2/2 --out sh2 --quiet
# Sample 0's x and latitude (quick.yaml's release is geographic: its statistics are of the
# landings' latitude/longitude, value columns 18 and 19), and its row's FNV-1a checksum
# (cli/cmd/shard.c), rewritten: 32-bit arithmetic in POSIX awk (doubles: the product split so
# that it stays below 2^53, xor bit by bit).
awk 'function bxor(a, b,   r, k) { r = 0; for (k = 1; k < 256; k *= 2) if ((int(a / k) % 2) != (int(b / k) % 2)) r += k; return r }
     function fnv(s,   h, i, lo) { h = 2166136261
        for (i = 1; i <= length(s); i++) { lo = h % 256; h = h - lo + bxor(lo, ord[substr(s, i, 1)])
            h = ((h % 256) * 16777216 + h * 403) % 4294967296 }
        return h }
     BEGIN { for (i = 1; i < 256; i++) ord[sprintf("%c", i)] = i }
     $1 == "0" && $2 == "0" && !done { $3 = "0x1.8p+1020"; $20 = "0x1.8p+1020"; NF--; $0 = $0 " " sprintf("%08x", fnv($0)); done = 1 } { print }' \
    sh1/shard-1-of-2.samples > huge.samples || fail "awk cannot rewrite the shard"
if grep -q "0x1.8p+1020" huge.samples; then
    for stream in "" --stream; do
        run 1 "$CHUTE" merge huge.samples sh2/shard-2-of-2.samples --out m $stream
        grep -qF "the farthest landing is sample 0 at x = 1.68534e+307 m" err.txt || fail "merge $stream: $(cat err.txt)"
    done
else
    fail "the shard row was not rewritten"
fi

# A sounding's wind of 900 kt: refused at its line, by the plausible 150 m/s, or (plausibility
# off) by the library's 300 m/s, never as "east_m_s[0]".
sed 's/^  950.0    671   14.2   10.1     76   8.27    225     19/  950.0    671   14.2   10.1     76   8.27    225    900/' \
    "$EX/sounding-wyoming.txt" > fast.txt
grep -q " 900  291.6" fast.txt || fail "the sounding was not edited"
sed 's/sounding-wyoming.txt/fast.txt/' "$EX/sounding.yaml" > fast.yaml
run 2 "$CHUTE" mc fast.yaml --samples 2 --out o
grep -qF "fast.txt:10: wind speed 463 m/s" err.txt || fail "fast earth: $(cat err.txt)"
printf 'profile:\n  wyoming: fast.txt\n  plausibility: off\n' > fast-off.yaml
sed -n '/^atmosphere:/,$p' fast.yaml >> fast-off.yaml
run 2 "$CHUTE" mc fast-off.yaml --samples 2 --out o
grep -qF "fast.txt:10: wind east 327.39 m/s is beyond +-300 m/s" err.txt || fail "fast off: $(cat err.txt)"
if grep -q "east_m_s\[" err.txt; then fail "a table index named: $(cat err.txt)"; fi
# profile.plausibility: a sounding at 517.6 C refused at its line, by default, also as an
# ensemble member; "off" alone in profile: applies to the members, and the run goes.
sed 's/^  950.0    671   14.2/  950.0    671  517.6/' "$EX/sounding-wyoming.txt" > hot.txt
cp "$EX/sounding-wyoming.txt" .
for mode in earth off; do
    printf 'profile:\n  plausibility: %s\nensemble:\n  - wyoming: hot.txt\n  - wyoming: sounding-wyoming.txt\n' $mode > ens.yaml
    printf 'release: {altitude_m: 1152, ground_altitude_m: 152}\nwind:\n  gust: {z_top_m: 1352}\n' >> ens.yaml
    if [ $mode = earth ]; then
        run 2 "$CHUTE" mc ens.yaml --samples 2 --out o
        grep -qF "ens.yaml:4:5: ensemble[0]: hot.txt:10: temperature 790.75 K (517.6 C) is outside the plausible 150 .. 350 K" \
            err.txt || fail "ensemble earth: $(cat err.txt)"
    else
        run 0 "$CHUTE" mc ens.yaml --samples 2 --out o --quiet
        rm -rf o
    fi
done
echo "cli_blame: ok"
