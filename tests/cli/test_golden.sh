# The physics is unchanged to the bit: landings of the old tool (before the 1.0 API pass),
# copied here as text, must come out again character for character. Rows of
# `chute mc examples/quick.yaml --samples 60`, and single samples of the default case and of
# the mean-wind example replayed with `chute sim --sample i` (which lands where row i of
# `chute mc` does, to the bit). The lat_deg, lon_deg columns are the library's geographic track
# (1.3): they moved from the old tool's tangent-plane conversion by at most 5.2e-6 m.
. "$(dirname "$0")/lib.sh"

run 0 "$CHUTE" mc "$EX/quick.yaml" --samples 60 --out quick --quiet
cat > expected.csv <<'CSV'
index,x_m,y_m,t_land_s,impact_speed_m_s,max_alpha_deg,status,lat_deg,lon_deg
0,-3.3060848150758719,-6.757548119600834,8.1253348777744439,18.274602139923768,12.626072127686765,ok,51.999939267467504,4.9999518611649769
1,0.20455678218290554,0.37836433585406609,8.1332944902416475,18.64113658059102,20.804648390955212,ok,52.00000340049732,5.0000029784893325
13,-13.482693263137637,4.2929526163974527,8.1284184162809492,18.292439481574604,21.92503290916088,ok,52.000038582319803,4.9998036824892109
29,-3.3507934807835653,-4.3071473457542906,8.1165576066167109,18.459278381299754,11.739870981500685,ok,51.999961290106704,4.9999512101546415
42,2.239076117415451,5.4255294813299582,8.11833710864612,18.407202130222615,14.657016999083208,ok,52.000048761198151,5.0000326025430226
59,-5.472536322611222,-2.4816963085497554,8.109465232395241,18.419347433305248,12.676488115399959,ok,51.999977696096416,4.9999203160599599
CSV
{ head -1 quick/landings.csv; awk -F, 'NR > 1 && ($1 == 0 || $1 == 1 || $1 == 13 || $1 == 29 || $1 == 42 || $1 == 59)' \
    quick/landings.csv; } > got.csv
cmp -s expected.csv got.csv || { diff expected.csv got.csv >&2; fail "quick.yaml landings differ from the old tool's"; }
[ "$(wc -l < quick/landings.csv)" -eq 61 ] || fail "quick.yaml: $(wc -l < quick/landings.csv) lines, expected 61"

# sample CONFIG INDEX X Y T: `chute sim --sample INDEX` prints exactly these numbers.
sample() {
    if [ -n "$1" ]; then run 0 "$CHUTE" sim "$1" --sample "$2" --out "sim$2"
    else run 0 "$CHUTE" sim --sample "$2" --out "sim$2"; fi
    [ "$(sim_value x_m)" = "$3" ] || fail "sample $2 of ${1:-the default}: x_m $(sim_value x_m), old $3"
    [ "$(sim_value y_m)" = "$4" ] || fail "sample $2 of ${1:-the default}: y_m $(sim_value y_m), old $4"
    [ "$(sim_value t_land_s)" = "$5" ] || fail "sample $2 of ${1:-the default}: t_land_s $(sim_value t_land_s), old $5"
}
sample "" 0 -30.217933356913523 0.68585514720728835 53.278487274473498
sample "" 999 -12.294230369156452 27.240819412230657 53.273435343667551
sample "$EX/case-p-mean-wind.yaml" 7 313.02380543297653 75.854680275315175 52.833429113416059
echo "cli_golden: ok"
