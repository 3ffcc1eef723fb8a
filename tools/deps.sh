#!/usr/bin/env bash
# Installs what building and testing libchute needs on Debian/Ubuntu, if it is missing:
# a C compiler, CMake, make, pkg-config, cmocka (tests), libyaml (the chute tool's config
# parser), xmllint (tests check the SVG/KML outputs are well-formed), ecCodes (the GRIB2
# component), Debian's python3 with numpy, pytest, matplotlib, setuptools and pip (the
# Python package's tests; CHUTE_DEPS_PYTHON=0 skips them), OpenMPI (chute mc over MPI ranks;
# CHUTE_DEPS_MPI=0 skips it), locales-all (a decimal-comma locale for the locale tests;
# CHUTE_DEPS_LOCALES=0 skips it), help2man (the man pages; CHUTE_DEPS_MAN=0 skips it) and, with
# CHUTE_DEPS_DEB=1, the Debian packaging tools (tools/build-deb.sh), with
# CHUTE_DEPS_ABI=1, abigail-tools (abidiff, the ABI check of tools/test.sh) and binutils, and,
# with CHUTE_DEPS_BROWSER=1, libjs-leaflet (the map library report.html inlines, read at build
# time) and chromium (the test cli_report loads the page in it headless), and, with
# CHUTE_DEPS_GDAL=1, GDAL (libgdal-dev: the GeoTIFF terrain component lib/gdal and its tests).
# Runs apt-get only when something is missing, and only as root (otherwise it says what to
# install).
set -euo pipefail
need=()
command -v cc >/dev/null 2>&1 || need+=(gcc)
command -v cmake >/dev/null 2>&1 || need+=(cmake)
command -v make >/dev/null 2>&1 || need+=(make)
command -v pkg-config >/dev/null 2>&1 || need+=(pkg-config)
[ -f /usr/include/cmocka.h ] || need+=(libcmocka-dev)
[ -f /usr/include/yaml.h ] || need+=(libyaml-dev)
command -v xmllint >/dev/null 2>&1 || need+=(libxml2-utils)
# ecCodes: the optional GRIB2 component (lib/grib) and its test; a build without it refuses
# GRIB2 profiles with CHUTE_E_UNSUPPORTED.
[ -f /usr/include/eccodes.h ] || [ -f /usr/include/x86_64-linux-gnu/eccodes.h ] || ls /usr/include/*/eccodes.h >/dev/null 2>&1 || need+=(libeccodes-dev)
# The Python package's tests (tests/python, docs/python.md) use Debian's python3 with numpy,
# pytest and matplotlib; python3-setuptools and python3-pip let `pip install
# --no-build-isolation ./python` work offline (a test does it); python3-venv and python3-pip
# let the wheel test (python_wheel) install the wheel into a fresh virtual environment;
# python3-xarray is for Results.to_xarray (test_xarray).
# CHUTE_DEPS_PYTHON=0 leaves them out (the tests python_pytest and python_wheel are then
# skipped).
if [ "${CHUTE_DEPS_PYTHON:-1}" = 1 ]; then
    [ -x /usr/bin/python3 ] || need+=(python3)
    for m in numpy:python3-numpy pytest:python3-pytest matplotlib:python3-matplotlib pandas:python3-pandas setuptools:python3-setuptools pip:python3-pip ensurepip:python3-venv xarray:python3-xarray; do
        /usr/bin/python3 -c "import ${m%%:*}" >/dev/null 2>&1 || need+=("${m#*:}")
    done
fi
# The geodesy test (cli_geodesy) checks long drifts against scipy's ODE integration and
# GeographicLib's geodesic distance; without them it skips, saying so. CHUTE_DEPS_GEODESY=0
# leaves them out.
if [ "${CHUTE_DEPS_GEODESY:-1}" = 1 ]; then
    [ -x /usr/bin/python3 ] || need+=(python3)
    for m in scipy:python3-scipy geographiclib:python3-geographiclib; do
        /usr/bin/python3 -c "import ${m%%:*}" >/dev/null 2>&1 || need+=("${m#*:}")
    done
fi
# OpenMPI: `chute mc` over MPI ranks (issue 14, CHUTE_WITH_MPI=AUTO finds it) and its test
# cli_mpi, which runs mpirun; CHUTE_DEPS_MPI=0 leaves it out (the tool then runs in one process).
if [ "${CHUTE_DEPS_MPI:-1}" = 1 ]; then
    command -v mpicc >/dev/null 2>&1 || need+=(libopenmpi-dev)
    command -v mpirun >/dev/null 2>&1 || need+=(openmpi-bin)
fi
# A decimal-comma locale (de_DE, fr_FR: locales-all) for the tests that the library reads and
# writes numbers the same in any locale (tests/test_locale.c, test_config_api); without one
# they skip, saying so. CHUTE_DEPS_LOCALES=0 leaves it out.
if [ "${CHUTE_DEPS_LOCALES:-1}" = 1 ]; then
    locale -a 2>/dev/null | grep -qiE '^(de_DE|fr_FR)\.utf-?8$' || need+=(locales-all)
fi
# GDAL: the optional GeoTIFF terrain component (lib/gdal) and its tests test_gdal and
# cli_geotiff (skipped, saying so, without it). Big: libgdal-dev pulls in ~200 packages
# (about 230 MB to download, 1.2 GB installed with everything it needs on a bare system), so
# it is opt-in; tools/test.sh (CI) turns it on.
if [ "${CHUTE_DEPS_GDAL:-0}" = 1 ]; then
    [ -f /usr/include/gdal/gdal.h ] || [ -f /usr/include/gdal.h ] || need+=(libgdal-dev)
fi
if [ "${CHUTE_DEPS_VALGRIND:-0}" = 1 ]; then command -v valgrind >/dev/null 2>&1 || need+=(valgrind); fi
# CHUTE_DEPS_FUZZ=1 (tools/fuzz.sh): clang and its libFuzzer runtime (libclang-rt-dev).
if [ "${CHUTE_DEPS_FUZZ:-0}" = 1 ]; then
    command -v clang >/dev/null 2>&1 || need+=(clang)
    ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-*.a >/dev/null 2>&1 || need+=(libclang-rt-dev)
fi
# report.html: Leaflet is read into the program when it is built (cli/CMakeLists.txt; without
# it the page draws its own SVG view), and the browser test needs chromium and python3.
if [ "${CHUTE_DEPS_BROWSER:-0}" = 1 ]; then
    [ -f /usr/share/javascript/leaflet/leaflet.css ] || need+=(libjs-leaflet)
    command -v chromium >/dev/null 2>&1 || need+=(chromium)
    [ -x /usr/bin/python3 ] || need+=(python3)
fi
# CHUTE_DEPS_DEB=1 (tools/build-deb.sh): the Debian packaging tools and the Build-Depends
# of debian/control; help2man (the man pages, which any build makes when it is there) comes
# with them.
if [ "${CHUTE_DEPS_DEB:-0}" = 1 ]; then
    command -v dpkg-buildpackage >/dev/null 2>&1 || need+=(dpkg-dev)
    command -v dh >/dev/null 2>&1 || need+=(debhelper)
    [ -e /usr/share/perl5/Debian/Debhelper/Sequence/python3.pm ] || need+=(dh-python)
    command -v lintian >/dev/null 2>&1 || need+=(lintian)
    # Build-Depends of debian/control that the default set leaves out: the packages are
    # built with every component (GDAL) and the report's Leaflet.
    [ -f /usr/include/gdal/gdal.h ] || [ -f /usr/include/gdal.h ] || need+=(libgdal-dev)
    [ -f /usr/share/javascript/leaflet/leaflet.css ] || need+=(libjs-leaflet)
fi
if [ "${CHUTE_DEPS_MAN:-1}" = 1 ] || [ "${CHUTE_DEPS_DEB:-0}" = 1 ]; then
    command -v help2man >/dev/null 2>&1 || need+=(help2man)
fi
if [ "${CHUTE_DEPS_ABI:-0}" = 1 ]; then
    command -v abidiff >/dev/null 2>&1 || need+=(abigail-tools)
    { command -v nm && command -v readelf; } >/dev/null 2>&1 || need+=(binutils)
fi
[ ${#need[@]} -eq 0 ] && exit 0
if [ "$(id -u)" != 0 ]; then
    echo "missing packages: ${need[*]}; install them with: sudo apt-get install -y ${need[*]}" >&2
    exit 1
fi
echo "deps.sh: installing with apt-get (system-wide): ${need[*]}" >&2
for p in "${need[@]}"; do
    case $p in
    locales-all) echo "deps.sh: locales-all adds every locale to the system (about 230 MB in /usr/lib/locale): the" \
        "locale tests need a decimal-comma locale (de_DE/fr_FR); CHUTE_DEPS_LOCALES=0 leaves it out" >&2 ;;
    esac
done
export DEBIAN_FRONTEND=noninteractive
echo "deps.sh: apt-get update" >&2
apt-get update -qq
echo "deps.sh: apt-get install -y ${need[*]} (a minute or more)" >&2
apt-get install -y -qq "${need[@]}" >/dev/null
echo "deps.sh: installed ${need[*]}" >&2
