# `integrator: rosenbrock`: the 6-DOF model under the Rosenbrock-W integrator runs the same
# commands with the same outputs as under RK4 (the default), lands each Monte Carlo sample
# where RK4 does (within RK4's own error at its 0.01 s step), is written to config.json only
# when chosen, and an unknown integrator is refused with the key and the choices.
. "$(dirname "$0")/lib.sh"

{ cat "$EX/quick.yaml"; echo "integrator: rosenbrock"; } > qr.yaml
run 0 "$CHUTE" mc "$EX/quick.yaml" --samples 20 --out rk4 --quiet
run 0 "$CHUTE" mc qr.yaml --samples 20 --out ros --quiet
for f in landings.csv summary.json; do need_file "ros/$f"; done
[ "$(head -1 ros/landings.csv)" = "$(head -1 rk4/landings.csv)" ] || fail "landings.csv headers differ"
[ "$(wc -l < ros/landings.csv)" -eq 21 ] || fail "rosenbrock: $(wc -l < ros/landings.csv) lines, expected 21"
"$CHECK" ros > /dev/null || fail "rosenbrock: summary.json does not match landings.csv"
# Sample by sample within 1 cm of RK4's landing: case P lands within ~4 mm of converged at
# RK4's 0.01 s and within ~2 mm under the Rosenbrock defaults (docs/validation.md).
paste -d, rk4/landings.csv ros/landings.csv | awk -F, -v n="$(head -1 rk4/landings.csv | awk -F, '{print NF}')" '
    NR > 1 { dx = $2 - $(n + 2); dy = $3 - $(n + 3); d = sqrt(dx * dx + dy * dy); if (d > 0.01) bad = bad " " $1 ":" d }
    END { if (bad != "") { print "far from rk4:" bad; exit 1 } }' || fail "rosenbrock landings far from rk4"
awk -F, 'NR > 1 && $7 != "ok"' ros/landings.csv | grep -q . && fail "a rosenbrock sample failed"
# The key reaches summary.json's config only when chosen (older dumps stay as they were).
grep -q '"integrator": *"rosenbrock"' ros/summary.json || fail "summary.json does not say integrator rosenbrock"
grep -q '"integrator"' rk4/summary.json && fail "the default run's summary.json names an integrator"
# --set, and chute sim with its grid.
run 0 "$CHUTE" sim "$EX/quick.yaml" --set integrator=rosenbrock --out s
need_file s/trajectory.csv
# the landing is located to 1e-9 m (docs/model.md, Landing)
tail -1 s/trajectory.csv | awk -F, '{ exit !($4 < 1e-9 && $4 > -1e-9) }' ||
    fail "rosenbrock trajectory does not end at the ground: $(tail -1 s/trajectory.csv | cut -d, -f4)"
grep -q 'step_s  *0.05' out.txt || fail "chute sim: step auto under rosenbrock is not the 0.05 s grid: $(grep step_s out.txt)"
run 2 "$CHUTE" sim "$EX/quick.yaml" --set integrator=euler --out bad
grep -q "integrator: expected rk4 or rosenbrock" err.txt || fail "bad integrator value: $(cat err.txt)"
echo "cli_integrator: ok"
