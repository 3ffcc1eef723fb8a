# --version, --help of every subcommand, and usage errors (exit 2).
. "$(dirname "$0")/lib.sh"

run 0 "$CHUTE" --version
grep -q "libchute" out.txt || fail "--version does not name the library"
run 0 "$CHUTE" --help
for cmd in mc sim study sensitivity atmosphere wind config-keys; do
    run 0 "$CHUTE" $cmd --help
    grep -q "usage: chute $cmd" out.txt || fail "$cmd --help has no usage line"
done
grep -q "chute-out" "$WORK/out.txt" || true
run 0 "$CHUTE" mc --help
grep -q "chute-out" out.txt || fail "mc --help does not state the default output directory"
grep -q "1000 samples" out.txt || fail "mc --help does not state the default sample count"

run 2 "$CHUTE"
run 2 "$CHUTE" fly
grep -q "unknown command 'fly'" err.txt || fail "unknown command message"
run 2 "$CHUTE" mc --samples
grep -q -- "--samples needs a value" err.txt || fail "missing value message"
run 2 "$CHUTE" mc --samples 0
run 2 "$CHUTE" mc --samples ten
grep -q "expected a whole number" err.txt || fail "bad number message"
run 2 "$CHUTE" mc --bogus
grep -q "unknown option '--bogus'" err.txt || fail "unknown option message"
run 2 "$CHUTE" mc a.yaml b.yaml
run 2 "$CHUTE" study extra.yaml
run 2 "$CHUTE" sim --sample -1
run 2 "$CHUTE" atmosphere --step 0
run 2 "$CHUTE" config-keys extra
run 2 "$CHUTE" sensitivity --until "se(cep) < 1"
grep -q "unknown option .--until." err.txt || fail "sensitivity accepts --until"
run 2 "$CHUTE" mc --method sobol
grep -q "unknown option .--method." err.txt || fail "mc accepts --method"
run 2 "$CHUTE" mc no-such-config.yaml
grep -q "cannot open config 'no-such-config.yaml'" err.txt || fail "missing config message"
[ ! -e chute-out ] || fail "a usage error created the output directory"
echo "cli_usage: ok"
