#!/bin/sh
# The installed config component (lib/config): `cmake --install` into a temporary prefix, then
# the files (library, SONAME link, header, chute-config.pc, CMake targets), a consumer built
# with `pkg-config --cflags --libs chute-config`, and one built with find_package(chute) and
# chute::chute_config; both run on examples/quick.yaml and must print the same landing.
# Usage: check_config_install.sh CMAKE BUILD_DIR SOURCE_DIR CC LIBDIR INCLUDEDIR GENERATOR [EXTRA_FLAGS]
# Exit 0 pass, 1 fail, 77 skip.
set -u
cmake=$1 build=$2 src=$3 cc=$4 libdir=$5 incdir=$6 generator=$7
extra=${8:-}
for tool in "$cmake" "$cc" pkg-config; do
    command -v "$tool" >/dev/null 2>&1 || { echo "SKIP: $tool not found"; exit 77; }
done
case "$libdir" in /*) echo "SKIP: absolute CMAKE_INSTALL_LIBDIR ($libdir)"; exit 77 ;; esac
tmp=$(mktemp -d "${TMPDIR:-/tmp}/chute-config-install.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
status=0
fail() { echo "FAIL: $*"; status=1; }
p=$tmp/prefix
"$cmake" --install "$build" --prefix "$p" >"$tmp/install.log" 2>&1 ||
    { echo "FAIL: cmake --install failed:"; sed 's/^/    /' "$tmp/install.log"; exit 1; }
for f in "$libdir/libchute_config.so" "$libdir/libchute_config.so.1" "$incdir/chute_config.h" "$incdir/chute/config.h" \
    "$libdir/pkgconfig/chute-config.pc" "$libdir/cmake/chute/chuteConfigComponentTargets.cmake"; do
    [ -e "$p/$f" ] || fail "not installed: $f"
done
# <chute_config.h> is the deprecated spelling: one include of <chute/config.h>, nothing more.
grep -q '^#include <chute/config.h>$' "$p/$incdir/chute_config.h" 2>/dev/null ||
    fail "installed chute_config.h does not include <chute/config.h>"
grep -v '^[[:space:]]*#' "$p/$libdir/pkgconfig/chute-config.pc" | grep -q '@[A-Za-z_]*@' && fail "unsubstituted @VAR@ in chute-config.pc"

flags=$(PKG_CONFIG_PATH="$p/$libdir/pkgconfig" pkg-config --cflags --libs chute-config) ||
    { echo "FAIL: pkg-config --cflags --libs chute-config"; exit 1; }
# Outside the linker's own directories, it finds libchute_config's own dependencies (libchute_grib)
# through -rpath-link, as for any library installed to a private prefix.
rpl="-Wl,-rpath-link,$p/$libdir"
echo "    pkg-config --cflags --libs chute-config = $flags"
# shellcheck disable=SC2086
if "$cc" -std=c11 $extra "$src/tests/abi/config_consumer/config_consumer.c" -o "$tmp/pc_consumer" $flags $rpl \
    >"$tmp/cc.log" 2>&1; then
    LD_LIBRARY_PATH="$p/$libdir" "$tmp/pc_consumer" "$src/examples/quick.yaml" >"$tmp/pc.out" 2>&1 ||
        { fail "pkg-config consumer failed:"; sed 's/^/    /' "$tmp/pc.out"; }
    echo "    $(cat "$tmp/pc.out")"
else
    fail "building with chute-config's flags failed:"; sed 's/^/    /' "$tmp/cc.log"
fi

cb=$tmp/cmake-build
if "$cmake" -S "$src/tests/abi/config_consumer" -B "$cb" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$extra" -DCMAKE_EXE_LINKER_FLAGS="$extra $rpl" -DCMAKE_PREFIX_PATH="$p" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$tmp/configure.log" 2>&1 && "$cmake" --build "$cb" >"$tmp/build.log" 2>&1; then
    LD_LIBRARY_PATH="$p/$libdir" "$cb/config_consumer" "$src/examples/quick.yaml" >"$tmp/cm.out" 2>&1 ||
        { fail "find_package consumer failed:"; sed 's/^/    /' "$tmp/cm.out"; }
    cmp -s "$tmp/pc.out" "$tmp/cm.out" || fail "the two consumers print different landings"
else
    fail "the find_package(chute) consumer did not build:"; cat "$tmp/configure.log" "$tmp/build.log" | tail -20 | sed 's/^/    /'
fi
[ $status -eq 0 ] && echo "abi_config_install: ok"
exit $status
