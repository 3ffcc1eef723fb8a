#!/bin/sh
# ABI surface of libchute_config.so (the optional config component, lib/config):
#   - every dynamic symbol it defines is chute_config_*, under the version node CHUTE_CONFIG_1.0
#     (none of the tool's config_*, schema_*, cv_* that are compiled into it);
#   - the exports = the functions of lib/config/chute_config.map = the CHUTE_API functions of
#     lib/config/chute/config.h (<chute/config.h>);
#   - its SONAME is libchute_config.so.1.
#   - with CC and the include directories: the header, under both spellings (<chute/config.h>
#     and the deprecated <chute_config.h>), compiles alone as C11 and, with CXX, as C++11,
#     -pedantic -Werror (as tests/abi/check_headers.sh does for include/chute).
# Usage: check_config_symbols.sh LIBRARY MAP HEADER [CC CXX INCLUDE_DIR BUILD_INCLUDE_DIR].
# Exit 0 pass, 1 fail, 77 skip.
set -u
lib=$1 map=$2 header=$3
cc=${4:-} cxx=${5:-} inc=${6:-} binc=${7:-}
for tool in nm readelf awk sort grep sed; do
    command -v "$tool" >/dev/null 2>&1 || { echo "SKIP: $tool not found"; exit 77; }
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/chute-config-abi.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
status=0
nm -D --defined-only "$lib" >"$tmp/nm.txt" || { echo "FAIL: nm -D failed on $lib"; exit 1; }
awk 'NF >= 3 && !($2 == "A") { print $3 }' "$tmp/nm.txt" >"$tmp/versioned.txt"
sed 's/@.*//' "$tmp/versioned.txt" | sort -u >"$tmp/exported.txt"
[ -s "$tmp/exported.txt" ] || { echo "FAIL: no dynamic symbols in $lib"; exit 1; }
bad=$(grep -v '^chute_config_' "$tmp/exported.txt")
[ -z "$bad" ] || { echo "FAIL: exported symbols that are not chute_config_*:"; echo "$bad" | sed 's/^/    /'; status=1; }
if grep -q '@' "$tmp/versioned.txt"; then
    unversioned=$(grep -v '@@CHUTE_CONFIG_1\.0$' "$tmp/versioned.txt")
    [ -z "$unversioned" ] || { echo "FAIL: not under CHUTE_CONFIG_1.0:"; echo "$unversioned" | sed 's/^/    /'; status=1; }
fi
sed -n 's/^ *\(chute_config_[a-z_]*\);.*/\1/p' "$map" | sort -u >"$tmp/map.txt"
sed -n 's/^CHUTE_API [^(]*[ *]\(chute_config_[a-z_]*\)(.*/\1/p' "$header" | sort -u >"$tmp/header.txt"
cmp -s "$tmp/exported.txt" "$tmp/map.txt" || { echo "FAIL: exports differ from $map:"; diff "$tmp/map.txt" "$tmp/exported.txt"; status=1; }
cmp -s "$tmp/header.txt" "$tmp/map.txt" || { echo "FAIL: header functions differ from $map:"; diff "$tmp/header.txt" "$tmp/map.txt"; status=1; }
soname=$(readelf -d "$lib" | sed -n 's/.*(SONAME).*\[\(.*\)\].*/\1/p')
[ "$soname" = "libchute_config.so.1" ] || { echo "FAIL: SONAME '$soname', expected libchute_config.so.1"; status=1; }
if [ -n "$cc" ]; then
    # HEADER is DIR/chute/config.h; DIR also holds chute_config.h, the deprecated spelling.
    hdir=$(dirname "$(dirname "$header")")
    for spelling in chute/config.h chute_config.h; do
        echo "#include <$spelling>" | "$cc" -std=c11 -pedantic -Werror -Wall -Wextra -fsyntax-only -x c \
            -I"$hdir" -I"$inc" -I"$binc" - 2>"$tmp/cc.log" || { echo "FAIL: <$spelling> alone as C11:"; cat "$tmp/cc.log"; status=1; }
        if [ -n "$cxx" ]; then
            echo "#include <$spelling>" | "$cxx" -std=c++11 -pedantic -Werror -Wall -Wextra -fsyntax-only -x c++ \
                -I"$hdir" -I"$inc" -I"$binc" - 2>"$tmp/cxx.log" || { echo "FAIL: <$spelling> alone as C++11:"; cat "$tmp/cxx.log"; status=1; }
        fi
    done
    # The old spelling must declare what the new one does (it is one include of it).
    printf '#include <chute_config.h>\nint f(void);\nint f(void) { return chute_config_load(0, 0, 0, 0); }\n' >"$tmp/old.c"
    "$cc" -std=c11 -Werror=implicit-function-declaration -fsyntax-only -I"$hdir" -I"$inc" -I"$binc" "$tmp/old.c" \
        2>"$tmp/cc.log" || { echo "FAIL: <chute_config.h> does not declare chute_config_load:"; cat "$tmp/cc.log"; status=1; }
fi
[ $status -eq 0 ] && echo "abi_config_symbols: ok ($(wc -l <"$tmp/exported.txt") functions)"
exit $status
