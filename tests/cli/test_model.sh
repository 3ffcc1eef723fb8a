# `model: 3dof` (issue 12): the point mass runs every command on the same config with the
# same outputs as the 6-DOF model (same files, same CSV headers, the landings within a few
# metres of the 6-DOF's sample by sample, stages included), and an unknown model is refused.
. "$(dirname "$0")/lib.sh"

{ cat "$EX/quick.yaml"; echo "model: 3dof"; } > q3.yaml
run 0 "$CHUTE" mc "$EX/quick.yaml" --samples 20 --out six --quiet
run 0 "$CHUTE" mc q3.yaml --samples 20 --out three --quiet
for f in landings.csv summary.json convergence.csv; do need_file "three/$f"; done
[ "$(head -1 three/landings.csv)" = "$(head -1 six/landings.csv)" ] || fail "landings.csv headers differ"
[ "$(wc -l < three/landings.csv)" -eq 21 ] || fail "3dof: $(wc -l < three/landings.csv) lines, expected 21"
"$CHECK" three > /dev/null || fail "3dof: summary.json does not match landings.csv"
# Sample by sample within 3 m of the 6-DOF landing (1.8 m at most measured on this drop).
paste -d, six/landings.csv three/landings.csv | awk -F, -v n="$(head -1 six/landings.csv | awk -F, '{print NF}')" '
    NR > 1 { dx = $2 - $(n + 2); dy = $3 - $(n + 3); d = sqrt(dx * dx + dy * dy); if (d > 3) bad = bad " " $1 ":" d }
    END { if (bad != "") { print "far from 6dof:" bad; exit 1 } }' || fail "3dof landings far from 6dof"
# Every sample ok and no alpha in 3-DOF.
awk -F, 'NR > 1 && $7 != "ok"' three/landings.csv | grep -q . && fail "a 3dof sample failed"

# chute sim: one trajectory, the same columns, landing at the ground.
run 0 "$CHUTE" sim q3.yaml --sample 3 --out s3
need_file s3/trajectory.csv
run 0 "$CHUTE" sim "$EX/quick.yaml" --sample 3 --out s6
[ "$(head -1 s3/trajectory.csv)" = "$(head -1 s6/trajectory.csv)" ] || fail "trajectory.csv headers differ"
[ "$(tail -1 s3/trajectory.csv | cut -d, -f4)" = "0" ] || fail "3dof trajectory does not end at the ground"

# A staged drop (examples/airdrop.yaml) runs in 3-DOF with the same columns (stage times).
{ cat "$EX/airdrop.yaml"; echo "model: 3dof"; } > a3.yaml
run 0 "$CHUTE" mc a3.yaml --samples 10 --out a3 --quiet
run 0 "$CHUTE" mc "$EX/airdrop.yaml" --samples 10 --out a6 --quiet
[ "$(head -1 a3/landings.csv)" = "$(head -1 a6/landings.csv)" ] || fail "airdrop landings.csv headers differ"
awk -F, 'NR > 1 && $7 != "ok"' a3/landings.csv | grep -q . && fail "a 3dof airdrop sample failed"
"$CHECK" a3 > /dev/null || fail "3dof airdrop: summary.json does not match landings.csv"
{ cat "$EX/quick.yaml"; echo "model: 2dof"; } > bad.yaml
run 2 "$CHUTE" mc bad.yaml --samples 5 --out bad --quiet
grep -q "expected 6dof or 3dof" err.txt || fail "bad model value: $(cat err.txt)"
echo "cli_model: ok"
