# Progress on stderr (cli/cmd/progress.c): the bar on a terminal (a pty of 60, 36, 20 and 200 columns)
# redraws one line that never reaches the last column and erases what a longer one left, and
# is removed at the end; into a pipe, plain lines every --progress-interval and a last one;
# --progress=none and --quiet print nothing; --progress=bar into a pipe takes $COLUMNS.
. "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null 2>&1 || { echo "SKIP: python3 (for a pty) not found"; exit 77; }
# About 3 s of 6-DOF descents on one thread, whatever the build (a sanitizer build is 10-20
# times slower): long enough for the bar (it waits 1 s) and for lines every 0.3 s. The sample
# count is calibrated on a 20-sample run.
t0=$(date +%s%N)
"$CHUTE" mc -n 20 -j 1 --seed 3 -q -o calib >/dev/null 2>&1 || fail "the calibration run failed"
ms=$((($(date +%s%N) - t0) / 1000000 + 1))
N=$((20 * 3000 / ms))
[ $N -lt 30 ] && N=30
[ $N -gt 3000 ] && N=3000
echo "    20 samples in $ms ms: runs of $N samples"
RUN="mc -n $N -j 1 --seed 3"

# pty COLUMNS OUTDIR: runs chute with stderr on a pty of that width; the bytes into pty.bin.
cat > pty_run.py <<'PY'
import fcntl, os, pty, struct, subprocess, sys, termios
cols, chute, args = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
master, slave = pty.openpty()
fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, cols, 0, 0))
env = dict(os.environ)
env.pop("COLUMNS", None)
p = subprocess.Popen([chute] + args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=slave, env=env)
os.close(slave)
data = b""
while True:
    try:
        chunk = os.read(master, 65536)
    except OSError:
        break
    if not chunk:
        break
    data += chunk
sys.stdout.buffer.write(data)
sys.exit(p.wait())
PY
# check_bar FILE COLUMNS: every redraw is \r TEXT ESC[K with TEXT of at most COLUMNS-1 characters.
bar_ok() {
    python3 - "$1" "$2" <<'PY'
import sys
data, cols = open(sys.argv[1], "rb").read().decode(), int(sys.argv[2])
data = data.replace("\r\n", "\n")  # the pty's newline translation
assert "\r" in data, "no bar drawn: %r" % data[:200]
assert data.endswith("\r\x1b[K"), "the bar is not removed at the end: %r" % data[-80:]
draws = data.split("\r")[1:-1]
assert len(draws) >= 2, "fewer than 2 redraws: %r" % data
for d in draws:
    assert d.endswith("\x1b[K"), "a redraw does not erase to the end of the line: %r" % d
    text = d[:-3]
    assert "\x1b" not in text and "\n" not in text, repr(d)
    assert 0 < len(text) <= cols - 1, "%d characters at %d columns: %r" % (len(text), cols, text)
    assert text.startswith("mc ") and "% " in text, repr(text)
print("    %d columns: %d redraws, the longest %d characters: %s" % (cols, len(draws), max(len(d) - 3 for d in draws), draws[-1][:-3]))
PY
}
check_bar() { bar_ok "$1" "$2" || fail "bar at $2 columns"; }
# A run that the calibration's fixed costs (start, the nominal descent, the stability check)
# made too short for two redraws is run again with three times the samples, once.
for cols in 60 36 20 200; do
    python3 pty_run.py $cols "$CHUTE" $RUN -o "pty$cols" > "pty$cols.bin" || fail "chute on a pty of $cols columns failed"
    if ! bar_ok "pty$cols.bin" $cols 2> "bar$cols.err"; then
        grep -q "no bar drawn\|fewer than 2 redraws" "bar$cols.err" || { cat "bar$cols.err" >&2; fail "bar at $cols columns"; }
        echo "    $cols columns: too short a run for two redraws; again with $((3 * N)) samples"
        python3 pty_run.py $cols "$CHUTE" mc -n $((3 * N)) -j 1 --seed 3 -o "pty$cols-long" > "pty$cols.bin" ||
            fail "chute on a pty of $cols columns failed"
        bar_ok "pty$cols.bin" $cols || fail "bar at $cols columns"
    fi
done
grep -q '\[#' pty60.bin || fail "no bar at 60 columns"
grep -q 'samples/s' pty36.bin && fail "the rate at 36 columns, where only the short form fits"
grep -q '\[#' pty36.bin || fail "no bar at 36 columns"
grep -q '\[[#-]' pty20.bin && fail "a bar at 20 columns, where none fits"
grep -q 'samples/s' pty200.bin || fail "no rate at 200 columns"
cmp -s pty60/landings.csv pty200/landings.csv || fail "the progress mode changed the landings"

# Into a pipe: lines, no control characters.
run 0 "$CHUTE" $RUN -o lines --progress-interval 0.3
n=$(grep -c "^progress: mc [0-9]*/$N " err.txt)
[ "$n" -ge 3 ] || fail "$n progress lines in about 3 s at 0.3 s: $(cat err.txt)"
tail -n 1 err.txt | grep -q "^progress: mc $N/$N 100% .* (done)\$" || fail "no last line: $(tail -n 1 err.txt)"
LC_ALL=C grep -q "$(printf '[\r\033]')" err.txt && fail "control characters in progress lines"
cmp -s lines/landings.csv pty60/landings.csv || fail "the lines mode changed the landings"
run 0 "$CHUTE" $RUN -o lines2 --progress=lines --progress-interval=0.3 --quiet
[ -s err.txt ] && fail "--quiet after --progress printed: $(cat err.txt)"
run 0 "$CHUTE" $RUN -o none --progress-interval 0.3 --progress=none
[ -s err.txt ] && fail "--progress=none printed: $(cat err.txt)"
# The default into a pipe: lines every 10 s (and the last), so a run of t seconds prints at most
# t/10 + 1 of them, none when shorter than 10 s (a sanitizer build runs longer).
t0=$(date +%s)
run 0 "$CHUTE" $RUN -o default
t=$(($(date +%s) - t0))
n=$(grep -c . err.txt)
if [ $t -lt 10 ]; then
    [ "$n" -eq 0 ] || fail "a $t s run printed progress lines at the default interval: $(cat err.txt)"
else
    [ "$n" -le $((t / 10 + 1)) ] || fail "$n progress lines in $t s at the default 10 s interval: $(cat err.txt)"
fi
# --progress=bar into a pipe: $COLUMNS gives the width.
COLUMNS=50 run 0 "$CHUTE" $RUN -o bar --progress=bar
cp err.txt bar50.bin
if ! bar_ok bar50.bin 50 2> bar50.err; then
    grep -q "no bar drawn\|fewer than 2 redraws" bar50.err || { cat bar50.err >&2; fail "bar at 50 columns"; }
    COLUMNS=50 run 0 "$CHUTE" mc -n $((3 * N)) -j 1 --seed 3 -o bar-long --progress=bar
    cp err.txt bar50.bin
    check_bar bar50.bin 50
fi
run 2 "$CHUTE" $RUN --progress-interval 0
grep -q -- "--progress-interval: expected seconds between progress lines, 0.1 .. 86400, got '0'" err.txt ||
    fail "--progress-interval 0: $(cat err.txt)"
echo "cli_progress: ok"
