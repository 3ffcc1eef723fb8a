# Exact geodesy (docs/model.md "Geographic frame"): 3-DOF descents drifting up to 200 km in a
# steady wind of constant azimuth (three directions) from 0, 43.5, 65 and 85 deg (and 43.5 S) land within 0.1 m
# of an independent integration of the reference equations (geodesy_check.py: scipy DOP853,
# GeographicLib's geodesic distance). Skipped (77) without python3-scipy or
# python3-geographiclib (tools/deps.sh installs both).
. "$(dirname "$0")/lib.sh"

PY=
for p in /usr/bin/python3 python3; do
    if "$p" -c "import scipy.integrate, geographiclib.geodesic" 2> /dev/null; then PY=$p; break; fi
done
[ -n "$PY" ] || { echo "cli_geodesy: skipped: no python3 with scipy and geographiclib (python3-scipy, python3-geographiclib)"; exit 77; }

# case LAT LON WIND_E WIND_N: one descent from 12 km (100 kg under case P's canopy, ~1440 s;
# a row every 20 s: the landing is the last row whatever the interval)
case_() {
    dir="lat$1-$3-$4"
    cat > "$dir.yaml" <<YAML
model: 3dof
payload: {mass_kg: 100}
wind: {mean: [$3, $4, 0]}
release: {altitude_m: 12000, latitude_deg: $1, longitude_deg: $2}
outputs: {plots: false, record_interval_s: 20}
YAML
    run 0 "$CHUTE" sim "$dir.yaml" --out "$dir"
    grep -q "^  latitude_deg" out.txt || fail "$dir: no landing latitude printed"
}

for lat in 0 43.5 65 85 -43.5; do
    dirs=
    for w in "100 100" "0 141" "-122 -70" "10 10"; do
        set -- $w
        case_ "$lat" 10 "$1" "$2"
        dirs="$dirs lat$lat-$1-$2"
    done
    "$PY" "$SRC/tests/cli/geodesy_check.py" "$lat" 10 $dirs > check.txt 2>&1
    rc=$?
    cat check.txt
    [ $rc -eq 0 ] || fail "latitude $lat: a landing is more than 0.1 m from the reference (check.txt above)"
done
echo "cli_geodesy: ok"
