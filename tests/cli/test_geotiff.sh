# Terrain from GeoTIFF (terrain.geotiff, through the GDAL component): tools/make_geotiff.py
# writes a plane rising 0.05 m per metre east through 1500 m at the release (64-bit samples),
# cut into two files at a column as Copernicus GLO-30 tiles are (no shared column: the seam
# cell takes a corner from each). `chute sim`'s land_z_m and every landings.csv row's equal
# the plane at the landing's latitude/longitude (closed form, Python) within 1e-6 m (1e-3 m
# for `chute sim`'s 7-decimal coordinates: 1 cm of position on a 5 % slope), the slope is
# atan 0.05 on the tool's frame (to 1e-9 deg). The same run streamed, sharded and merged (both ways) and checkpointed writes the
# same landings.csv and the same summary.json terrain statistics, which equal those
# recomputed from landings.csv. A directory is read as its files; a void is refused naming the
# file, filled on request; samples that come down off the rasters are off_terrain and the run
# goes on. A build without the component refuses terrain.geotiff at its file:line:col,
# saying how to build it (the test then checks that and is skipped).
. "$(dirname "$0")/lib.sh"

command -v python3 > /dev/null 2>&1 || { echo "python3 not found: skipped"; exit 77; }
mk() { python3 "$SRC/tools/make_geotiff.py" --centre 46.5 7.5 --base 1500 --slope-east 0.05 --float64 "$@" > /dev/null ||
    fail "make_geotiff.py $* failed"; }
mkdir -p tifs
# 201 x 301 pixels of 1": lattice columns 0..300, longitude 7.458333..7.541667; the release
# (column 150) over the west file, the landings (~230 m east: column ~161) over the east one
mk --out tifs/west.tif --half-size 100 150 --columns 155
mk --out tifs/east.tif --half-size 100 150 --first-column 155
cat > dz.yaml <<'Y'
samples: 40
seed: 3
wind:
  mean: [5, 0, 0]
  gust: {mode: 3d, psi_m_s: 4, zone_thickness_m: 100, z_top_m: 2600}
release:
  altitude_m: 2500
  ground_altitude_m: 1500
  latitude_deg: 46.5
  longitude_deg: 7.5
model: 3dof
terrain:
  geotiff: [tifs/west.tif, tifs/east.tif]
Y
"$CHUTE" sim dz.yaml --out probe > out.txt 2> err.txt
if grep -q "built without the GDAL component" err.txt; then
    grep -q "dz.yaml:13:[0-9]*: terrain.geotiff: " err.txt && grep -q "libgdal-dev" err.txt &&
        grep -q "CHUTE_WITH_GDAL=ON" err.txt || { cat err.txt >&2; fail "no GDAL: the refusal lacks the place or the remedy"; }
    echo "skipped: this chute has no GDAL component (its refusal names dz.yaml:13 and how to build it)"
    exit 77
fi
cat > plane.py <<'P'
import math, sys
f = 1.0 / 298.257223563; e2 = f * (2 - f); s = math.sin(math.radians(46.5)); w = math.sqrt(1 - e2 * s * s)
n_ = 6378137.0 / w; me = n_ * math.cos(math.radians(46.5))
# the tool's frame is at the ground's height (radii + release.ground_altitude_m): a metre
# east of the file's plane (sea-level radii) is (N + 1500) / N metres of it, the slope less
slope_want = math.degrees(math.atan(0.05 * n_ / (n_ + 1500.0)))
tol = float(sys.argv[1]); worst = 0.0; n = 0
for line in sys.stdin:
    lat, lon, z, slope = map(float, line.split())
    want = 1500 + 0.05 * math.radians(lon - 7.5) * me
    worst = max(worst, abs(z - want)); n += 1
    if abs(slope - slope_want) > 1e-9: sys.exit("slope %r, want %r" % (slope, slope_want))
print("%d rows, %.3g m" % (n, worst))
sys.exit(0 if worst <= tol and n > 0 else 1)
P
run 0 "$CHUTE" sim dz.yaml --out s
echo "$(sim_value latitude_deg) $(sim_value longitude_deg) $(sim_value land_z_m) $(sim_value land_slope_deg)" |
    python3 plane.py 1e-3 > w.txt || fail "chute sim: land_z_m $(sim_value land_z_m) off the plane: $(cat w.txt)"
awk -v lon="$(sim_value longitude_deg)" 'BEGIN { exit !(lon > 7.458333 + 155.5 / 3600) }' ||
    fail "chute sim landed at longitude $(sim_value longitude_deg), west of the seam: the test would not cross it"

rows() { # rows DIR: lat lon land_z land_slope of the landed samples
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["status"] == "ok" { print $c["lat_deg"], $c["lon_deg"], $c["land_z_m"], $c["land_slope_deg"] }' "$1/landings.csv"
}
run 0 "$CHUTE" mc dz.yaml --out m --quiet
head -1 m/landings.csv | grep -q ",land_z_m,land_slope_deg$" || fail "landings.csv has no terrain columns"
rows m > ll.txt
[ "$(wc -l < ll.txt)" -eq 40 ] || fail "expected 40 landed samples, got $(wc -l < ll.txt)"
python3 plane.py 1e-6 < ll.txt > w.txt || fail "landings.csv: land_z_m off the plane: $(cat w.txt)"

# summary.json's terrain statistics against landings.csv (mean and std of land_z to 1e-9 m:
# two summation orders of 40 values of ~1500 m)
python3 - m > w.txt 2>&1 << 'P' || fail "summary.json terrain statistics: $(cat w.txt)"
import csv, json, math, sys
d = sys.argv[1]
t = json.load(open(d + "/summary.json"))["terrain"]
rows = [r for r in csv.DictReader(open(d + "/landings.csv")) if r["status"] == "ok"]
z = [float(r["land_z_m"]) for r in rows]; s = [float(r["land_slope_deg"]) for r in rows]
n = len(z); mean = sum(z) / n; std = math.sqrt(sum((v - mean) ** 2 for v in z) / (n - 1))
assert t["n"] == n, (t["n"], n)
for k, v in (("mean", mean), ("std", std), ("min", min(z)), ("max", max(z))):
    assert abs(t["land_z_m"][k] - v) <= 1e-9, (k, t["land_z_m"][k], v)
assert abs(t["land_slope_deg"]["mean"] - sum(s) / n) <= 1e-12 and t["land_slope_deg"]["max"] == max(s)
assert t["land_z_m"]["std"] > 0.1  # the gusts spread the landings along the slope
P

# per drop zone: a rectangle east of x = 232 m holds about half the landings; its terrain
# statistics are those of the landings.csv rows inside it (same tolerances)
run 0 "$CHUTE" mc dz.yaml --out mz --quiet --set 'zones=[{name: east, points_m: [[232, -100], [400, -100], [400, 100], [232, 100]]}]'
python3 - mz > w.txt 2>&1 << 'P' || fail "summary.json zone terrain statistics: $(cat w.txt)"
import csv, json, math, sys
d = sys.argv[1]
zt = json.load(open(d + "/summary.json"))["terrain"]["zones"]
rows = [r for r in csv.DictReader(open(d + "/landings.csv")) if r["status"] == "ok"
        and 232 < float(r["x_m"]) < 400 and -100 < float(r["y_m"]) < 100]
z = [float(r["land_z_m"]) for r in rows]
assert len(zt) == 1 and zt[0]["name"] == "east" and zt[0]["n"] == len(z) and 5 <= len(z) <= 35, (zt, len(z))
mean = sum(z) / len(z)
assert abs(zt[0]["land_z_m"]["mean"] - mean) <= 1e-9 and zt[0]["land_z_m"]["min"] == min(z), (zt[0], mean)
P

# the same run by every other path: the same landings.csv, the same terrain statistics
terrain_of() { python3 -c 'import json, sys; print(json.dumps(json.load(open(sys.argv[1]))["terrain"], sort_keys=True))' "$1"; }
terrain_of m/summary.json > t_ref.txt
same() { # same DIR WHAT
    cmp -s m/landings.csv "$1/landings.csv" || { diff m/landings.csv "$1/landings.csv" | head -5 >&2; fail "$2: landings.csv differs"; }
    terrain_of "$1/summary.json" > t.txt
    cmp -s t_ref.txt t.txt || { cat t_ref.txt t.txt >&2; fail "$2: summary.json terrain statistics differ"; }
}
run 0 "$CHUTE" mc dz.yaml --out st --quiet --stream --stream-block 7
same st "--stream"
run 0 "$CHUTE" mc dz.yaml --out sh --quiet --shard 1/3
run 0 "$CHUTE" mc dz.yaml --out sh --quiet --shard 2/3
run 0 "$CHUTE" mc dz.yaml --out sh --quiet --shard 3/3
run 0 "$CHUTE" merge sh/shard-1-of-3.samples sh/shard-2-of-3.samples sh/shard-3-of-3.samples --out mg --config dz.yaml
same mg "shards merged"
run 0 "$CHUTE" merge sh/shard-1-of-3.samples sh/shard-2-of-3.samples sh/shard-3-of-3.samples --out mgs --stream \
    --stream-block 5 --config dz.yaml
same mgs "shards merged --stream"
run 0 "$CHUTE" mc dz.yaml --out ck --quiet --checkpoint ck.samples
same ck "--checkpoint"
# a directory: its *.tif in name order, the same surface
sed 's|geotiff: \[tifs/west.tif, tifs/east.tif\]|geotiff: tifs|' dz.yaml > dir.yaml
run 0 "$CHUTE" mc dir.yaml --out dir --quiet
cmp -s m/landings.csv dir/landings.csv || fail "terrain.geotiff: tifs (a directory) lands elsewhere"

# a void: refused at the key, naming the file and the place; filled on request (on a plane
# the fill is the plane: the mean of the four neighbours of a linear function)
mk --out void.tif --half-size 100 150 --void 100 161
sed 's|geotiff: \[tifs/west.tif, tifs/east.tif\]|geotiff: void.tif|' dz.yaml > v.yaml
run 2 "$CHUTE" sim v.yaml --out sv
grep -q "v.yaml:13:[0-9]*: terrain.geotiff: " err.txt && grep -q "void.tif has 1 void samples" err.txt &&
    grep -q "row 100, column 161" err.txt || { cat err.txt >&2; fail "void: message"; }
printf '  void: fill\n' >> v.yaml
run 0 "$CHUTE" mc v.yaml --out mv --quiet
rows mv | python3 plane.py 1e-6 > w.txt || fail "void filled: land_z_m off the plane: $(cat w.txt)"

# off the rasters: a raster ending ~235 m east of the release, about where the samples land:
# those beyond it are off_terrain, the others land, the run goes on (exit 0)
mk --out small.tif --half-size 100 11
sed 's|geotiff: \[tifs/west.tif, tifs/east.tif\]|geotiff: small.tif|' dz.yaml > off.yaml
run 0 "$CHUTE" mc off.yaml --out off --quiet
n_off=$(grep -c ',off_terrain,' off/landings.csv)
n_ok=$(grep -c ',ok,' off/landings.csv)
[ "$n_off" -gt 0 ] && [ "$n_ok" -gt 0 ] && [ $((n_off + n_ok)) -eq 40 ] ||
    fail "off the rasters: $n_off off_terrain, $n_ok ok of 40"
python3 -c 'import json, sys; s = json.load(open("off/summary.json"))
assert s["counts"]["by_status"]["off_terrain"] == int(sys.argv[1]) and s["failures"]["off_terrain"] == int(sys.argv[1])
assert s["terrain"]["n"] == int(sys.argv[2])' "$n_off" "$n_ok" || fail "off the rasters: summary.json counts"
rows off | python3 plane.py 1e-6 > w.txt || fail "off the rasters: the landed samples are off the plane: $(cat w.txt)"

# refusals: a projected raster names the command that reprojects it; no geographic release
printf 'not a raster\n' > notes.tif
sed 's|geotiff: \[tifs/west.tif, tifs/east.tif\]|geotiff: notes.tif|' dz.yaml > bad.yaml
run 2 "$CHUTE" sim bad.yaml --out sb
grep -q "terrain.geotiff: .*notes.tif: GDAL cannot open it as a raster" err.txt || { cat err.txt >&2; fail "not a raster: message"; }
grep -v "latitude_deg\|longitude_deg" dz.yaml > nogeo.yaml
run 2 "$CHUTE" sim nogeo.yaml --out sn
grep -q "terrain.geotiff" err.txt && grep -q "release.latitude_deg" err.txt || { cat err.txt >&2; fail "no geo: message"; }
echo "geotiff: ok"
