#!/bin/sh
# Compares the landings of two builds of the tool, bit for bit (landings.csv is written with
# %.17g): the default case and every examples/*.yaml, N samples each. For a change that is
# meant to keep the 6-DOF arithmetic (issue 12), every line must say "identical".
#
#   sh bench/compare_landings.sh OLD_CHUTE NEW_CHUTE [N=40]
#
# Build the old one from the commit to compare with, e.g.
#   git archive BASE | tar -x -C /tmp/base && cmake -S /tmp/base -B /tmp/base/build \
#     -DCMAKE_BUILD_TYPE=Release -DCHUTE_BUILD_TESTS=OFF && cmake --build /tmp/base/build --target chute_cli
set -u
OLD=$1 NEW=$2 N=${3:-40}
EX=$(cd "$(dirname "$0")/../examples" && pwd)
WORK=$(mktemp -d) || exit 1
status=0
for cfg in default "$EX"/*.yaml; do
    name=$(basename "$cfg" .yaml)
    for v in old new; do
        bin=$OLD
        [ "$v" = new ] && bin=$NEW
        if [ "$cfg" = default ]; then (cd "$WORK" && "$bin" mc --samples "$N" --out "$v-$name" --quiet > /dev/null 2>&1)
        else (cd "$EX" && "$bin" mc "$cfg" --samples "$N" --out "$WORK/$v-$name" --quiet > /dev/null 2>&1); fi
    done
    if [ ! -f "$WORK/old-$name/landings.csv" ] || [ ! -f "$WORK/new-$name/landings.csv" ]; then
        echo "$name: no landings from one of the builds"
        status=1
    elif cmp -s "$WORK/old-$name/landings.csv" "$WORK/new-$name/landings.csv"; then
        echo "$name: identical ($(($(wc -l < "$WORK/old-$name/landings.csv") - 1)) samples)"
    else
        # the largest landing difference, m
        paste -d, "$WORK/old-$name/landings.csv" "$WORK/new-$name/landings.csv" | awk -F, -v name="$name" '
            NR == 1 { n = NF / 2; next }
            { dx = $2 - $(n + 2); dy = $3 - $(n + 3); d = sqrt(dx * dx + dy * dy); if (d > m) m = d }
            END { printf "%s: DIFFERENT, largest landing difference %.3g m\n", name, m }'
        status=1
    fi
done
rm -rf "$WORK"
exit $status
