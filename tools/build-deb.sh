#!/usr/bin/env bash
# Builds the Debian packages of debian/ (libchute1, libchute-config1, libchute-grib1,
# libchute-gdal1, libchute-dev, chute, python3-chute) with dpkg-buildpackage -us -uc -b from a clean copy of
# the tree (the build writes beside the source, so never in the tree itself), checks them with
# lintian (errors fail), and tries them unpacked into a temporary root: what each package
# holds (the headers in -dev, each soname in its own package, man pages and completion in
# chute), the program, a C consumer of every header through pkg-config and CMake, the Python
# module over the unpacked libraries.
#   bash tools/build-deb.sh [--install] [--no-build] [OUTDIR]
# OUTDIR (default build-deb/) receives the .deb files and the lintian report. --install then
# installs them on this system with apt-get (as root), tries the installed tool, man page,
# completion, pkg-config and Python module, and leaves them installed (remove them with
# apt-get purge libchute1 libchute-config1 libchute-grib1 libchute-gdal1 libchute-dev chute
# python3-chute)..
# --no-build checks (and installs) the packages already in OUTDIR instead of building them.
# Needs: dpkg-dev, debhelper, dh-python, lintian, help2man and the build dependencies of
# debian/control (CHUTE_DEPS_DEB=1 bash tools/deps.sh installs them). About 3 minutes on 2 cores.
set -euo pipefail
install=0 build=1
while [ $# -gt 0 ]; do
    case $1 in
    --install) install=1; shift ;;
    --no-build) build=0; shift ;;
    *) break ;;
    esac
done
src=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$src/build-deb}" && cd "${1:-$src/build-deb}" && pwd)
say() { echo "build-deb: $*" >&2; }
for t in dpkg-buildpackage dh lintian help2man; do
    command -v $t >/dev/null 2>&1 || { say "$t not found: CHUTE_DEPS_DEB=1 bash tools/deps.sh installs it"; exit 77; }
done
work=$(mktemp -d "${TMPDIR:-/tmp}/chute-deb.XXXXXX")
trap 'rm -rf "$work"' EXIT
version=$(sed -n '1s/^chute (\([^)]*\)).*/\1/p' "$src/debian/changelog")
if [ $build = 1 ]; then
    tree=$work/chute-$version
    say "copying the source tree (tracked files) to $tree"
    mkdir -p "$tree"
    if git -C "$src" rev-parse --git-dir >/dev/null 2>&1; then
        (cd "$src" && git ls-files -z --cached --others --exclude-standard | xargs -0 tar -cf - --no-recursion) | tar -xf - -C "$tree"
    else
        tar -C "$src" --exclude='./build*' -cf - . | tar -xf - -C "$tree"
    fi
    say "dpkg-buildpackage -us -uc -b (configure, compile, install, package: a few minutes)"
    jobs=$(nproc 2>/dev/null || echo 2)
    if ! (cd "$tree" && DEB_BUILD_OPTIONS="parallel=$jobs ${DEB_BUILD_OPTIONS:-}" dpkg-buildpackage -us -uc -b) >"$out/build.log" 2>&1; then
        tail -n 40 "$out/build.log" >&2
        say "failed: dpkg-buildpackage (log: $out/build.log)"
        exit 1
    fi
    rm -f "$out"/*.deb
    cp "$work"/*.deb "$out"/
    changes=$(ls "$work"/*.changes)
    say "lintian $(basename "$changes")"
    lintian --fail-on error --display-info "$changes" >"$out/lintian.txt" 2>&1 || {
        cat "$out/lintian.txt" >&2
        say "lintian reports errors ($out/lintian.txt)"
        exit 1
    }
    say "lintian: $(grep -c '^E:' "$out/lintian.txt" || true) errors, $(grep -c '^W:' "$out/lintian.txt" || true) warnings ($out/lintian.txt)"
fi

# Unpacked into a temporary root (no system change): what each package must provide.
root=$work/root
for d in "$out"/*.deb; do dpkg-deb -x "$d" "$root"; done
ma=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
lib=$root/usr/lib/$ma
fail() { say "FAIL: $*"; exit 1; }
# Each file in the package that must hold it (a file in the wrong package would still be in
# the merged root above).
holds() { # PACKAGE FILE...
    local deb list f
    deb=$(ls "$out/$1"_*.deb 2>/dev/null | head -n 1)
    [ -n "$deb" ] || fail "no package $1 in $out"
    list=$(dpkg-deb -c "$deb" | awk '{ print $6 }' | sed 's|^\./|/|')
    shift
    for f in "$@"; do grep -qx "$f" <<<"$list" || fail "$(basename "$deb") does not hold $f"; done
}
inc=/usr/include
headers=$(cd "$src" && { ls include/chute/*.h | sed 's|^include/||'; echo chute/version.h; } | sort -u)
# shellcheck disable=SC2046
holds libchute-dev $(for h in $headers chute/config.h chute/grib.h chute/gdal.h chute_config.h chute_grib.h; do echo $inc/$h; done) \
    /usr/lib/$ma/libchute.so /usr/lib/$ma/libchute.a /usr/lib/$ma/libchute_config.so /usr/lib/$ma/libchute_grib.so \
    /usr/lib/$ma/libchute_gdal.so /usr/lib/$ma/pkgconfig/chute.pc /usr/lib/$ma/pkgconfig/chute-config.pc \
    /usr/lib/$ma/pkgconfig/chute-grib.pc /usr/lib/$ma/pkgconfig/chute-gdal.pc /usr/lib/$ma/cmake/chute/chuteConfig.cmake
holds libchute1 /usr/lib/$ma/libchute.so.1
holds libchute-config1 /usr/lib/$ma/libchute_config.so.1
holds libchute-grib1 /usr/lib/$ma/libchute_grib.so.1
holds libchute-gdal1 /usr/lib/$ma/libchute_gdal.so.1
# shellcheck disable=SC2046
holds chute /usr/bin/chute /usr/share/bash-completion/completions/chute \
    $(for c in "" mc sim carp study sensitivity atmosphere wind config-keys merge report; do echo /usr/share/man/man1/chute${c:+-$c}.1.gz; done)
holds python3-chute /usr/lib/python3/dist-packages/chute/__init__.py /usr/lib/python3/dist-packages/chute/plan.py
LD_LIBRARY_PATH=$lib "$root/usr/bin/chute" --version | grep -q "^chute $version " || fail "chute --version"
LD_LIBRARY_PATH=$lib "$root/usr/bin/chute" mc --version >/dev/null || fail "chute mc --version"
for c in "" mc sim carp study sensitivity atmosphere wind config-keys merge report; do
    [ -s "$root/usr/share/man/man1/chute${c:+-$c}.1.gz" ] || fail "no man page chute${c:+-$c}(1)"
done
[ -s "$root/usr/share/bash-completion/completions/chute" ] || fail "no bash completion"
# terrain.geotiff: the unpacked chute loads the unpacked libchute_gdal.so.1 (at run time,
# by its soname) and lands on a GeoTIFF plane made by tools/make_geotiff.py.
mkdir -p "$work/geo"
/usr/bin/python3 "$src/tools/make_geotiff.py" --centre 46.5 7.5 --base 1500 --slope-east 0.05 --out "$work/geo/t.tif" \
    --half-size 40 40 >/dev/null || fail "tools/make_geotiff.py"
printf 'wind:\n  mean: [5, 0, 0]\n  gust: {mode: 3d, psi_m_s: 4, zone_thickness_m: 100, z_top_m: 2600}\nrelease:\n  altitude_m: 2000\n  ground_altitude_m: 1500\n  latitude_deg: 46.5\n  longitude_deg: 7.5\nmodel: 3dof\nterrain:\n  geotiff: t.tif\n' >"$work/geo/dz.yaml"
(cd "$work/geo" && LD_DEBUG=files LD_LIBRARY_PATH=$lib "$root/usr/bin/chute" sim dz.yaml --out probe --quiet >/dev/null 2>ld.txt) ||
    { grep -v '^ *[0-9]*:' "$work/geo/ld.txt" >&2; fail "chute sim with terrain.geotiff"; }
grep -q "file=$lib/libchute_gdal.so.1 .*dynamically loaded" "$work/geo/ld.txt" || fail "chute did not load the unpacked libchute_gdal.so.1"
{ [ -s "$root/usr/share/doc/chute/cli.md" ] || [ -s "$root/usr/share/doc/chute/cli.md.gz" ]; } &&
    [ -d "$root/usr/share/doc/chute/examples" ] || fail "no manual or examples"
# Every installed header compiles in a consumer (the component headers and their deprecated
# spellings included), and the consumer links against all four libraries.
{
    echo '#include <stdio.h>'
    for h in $headers chute/config.h chute/grib.h chute/gdal.h chute_config.h chute_grib.h; do echo "#include <$h>"; done
    echo 'int main(void) { printf("libchute %s\n", chute_version()); return 0; }'
} >"$work/consumer.c"
flags=$(PKG_CONFIG_PATH=$lib/pkgconfig pkg-config --cflags --libs chute chute-config chute-grib chute-gdal) ||
    fail "pkg-config chute chute-config chute-grib chute-gdal in the unpacked root"
# shellcheck disable=SC2086
cc "$work/consumer.c" -o "$work/consumer" $flags && LD_LIBRARY_PATH=$lib "$work/consumer" | grep -q "libchute $version" ||
    fail "a pkg-config consumer of the unpacked libchute-dev"
mkdir -p "$work/cm" && printf 'cmake_minimum_required(VERSION 3.16)\nproject(c LANGUAGES C)\nfind_package(chute %s CONFIG REQUIRED COMPONENTS config grib gdal)\nadd_executable(consumer ../consumer.c)\ntarget_link_libraries(consumer PRIVATE chute::chute chute::chute_config chute::chute_grib chute::chute_gdal)\n' \
    "$version" >"$work/cm/CMakeLists.txt"
cmake -S "$work/cm" -B "$work/cm/b" -DCMAKE_PREFIX_PATH="$root/usr" >"$work/cm.log" 2>&1 && cmake --build "$work/cm/b" >>"$work/cm.log" 2>&1 ||
    { cat "$work/cm.log" >&2; fail "find_package(chute COMPONENTS config grib gdal) from the unpacked libchute-dev"; }
# Debian's python3 (the one python3-chute is for), not another on PATH.
py=/usr/bin/python3
# The module over the unpacked libraries, found as an installed one finds them (the loader's
# search, no CHUTE_LIBRARY): load a packaged example, and the plan module is there; the
# libraries mapped into the process must be the unpacked ones.
(cd "$work" && PYTHONPATH=$root/usr/lib/python3/dist-packages LD_LIBRARY_PATH=$lib CHUTE_LIBRARY='' CHUTE_CONFIG_LIBRARY='' $py -c "
import chute
assert chute.__file__.startswith('$root/'), chute.__file__
cfg = chute.load_config('$root/usr/share/doc/chute/examples/quick.yaml')
assert callable(chute.carp) and hasattr(chute.plan, 'fraction_in_zone')
maps = {l.split()[-1] for l in open('/proc/self/maps') if 'libchute' in l}
for so in ('libchute.so.1', 'libchute_config.so.1'):
    got = [m for m in maps if m.rsplit('/', 1)[-1].startswith(so)]
    assert got and all(m.startswith('$root/') for m in got), (so, sorted(maps))
print('python3-chute: import chute from', chute.__file__, 'over', sorted(maps))
") >&2 || fail "import chute over the unpacked libraries"
say "unpacked packages: what each holds, program, man pages, completion, docs, GeoTIFF terrain, pkg-config and CMake consumers, Python module: ok"

if [ $install = 1 ]; then
    [ "$(id -u)" = 0 ] || fail "--install needs root"
    say "installing on this system: apt-get install -y $(cd "$out" && ls *.deb | grep -v dbgsym | tr "\n" " ")"
    (cd "$out" && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq -o DPkg::Lock::Timeout=120 $(ls ./*.deb | grep -v dbgsym)) >"$out/install.log" 2>&1 ||
        { cat "$out/install.log" >&2; fail "apt-get install"; }
    chute --version
    man -w chute chute-mc >/dev/null || fail "man -w chute chute-mc after the install"
    bash -c '. /usr/share/bash-completion/bash_completion; . /usr/share/bash-completion/completions/chute; complete -p chute; COMP_WORDS=(chute mc --sa); COMP_CWORD=2; COMP_LINE="chute mc --sa"; COMP_POINT=13; _chute chute --sa mc; [ "${COMPREPLY[*]}" = --samples ]' ||
        fail "bash completion after the install"
    pkg-config --modversion chute | grep -qx "$version" || fail "pkg-config --modversion chute after the install"
    (cd / && $py -c "import chute; s = chute.load_config('/usr/share/doc/chute/examples/quick.yaml'); print('python3-chute:', chute.__file__)") ||
        fail "python3 -c 'import chute; chute.load_config(...)' after the install"
    say "installed: chute, its man pages and completion, pkg-config, python3 -c 'import chute': ok"
fi
say "packages in $out: $(cd "$out" && ls *.deb | tr '\n' ' ')"
