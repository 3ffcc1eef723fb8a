#!/bin/sh
# Install tests: `cmake --install` the outer build into a temporary prefix, then
#   layout     check what was installed (public headers only, libraries and links, package files, data);
#   pkgconfig  build and run a consumer with `pkg-config --cflags --libs chute`, from a prefix
#              given to `cmake --install --prefix` (relocated) and from a DESTDIR staging tree,
#              and the README's example (examples/land_case_p.c), which must print what the
#              README shows;
#              and from a prefix moved elsewhere after the install (the .pc files spell their
#              prefix from ${pcfiledir});
#   cmake      configure a fresh project with find_package(chute CONFIG REQUIRED), from a prefix
#              moved after the install, build consumers against chute::chute and
#              chute::chute_static, and run them; find_package(... COMPONENTS config grib gdal)
#              finds the components this build installed and refuses the others, saying why;
#   tool       the chute program's installed man pages (one per command, each naming the
#              command's options), bash completion (in a bash subshell, completing commands,
#              options, values and config keys) and share/doc/chute.
# Usage: check_install.sh MODE CMAKE BUILD_DIR SOURCE_DIR CC VERSION SOVERSION INSTALL_PREFIX LIBDIR
#                         INCLUDEDIR DATADIR GENERATOR [EXTRA_FLAGS]
# (LIBDIR, INCLUDEDIR, DATADIR as configured, normally relative; EXTRA_FLAGS e.g. the sanitizer
# flags the library was built with, used to compile and link the consumers.)
# Exit 0 pass, 1 fail, 77 skip (a tool is missing). CHUTE_KEEP_TMP=1 keeps the temp tree.
set -u
mode=$1 cmake=$2 build=$3 src=$4 cc=$5 version=$6 soversion=$7 cfg_prefix=$8 libdir=$9
shift 9
incdir=$1 datadir=$2 generator=$3
extra=${4:-}

command -v "$cmake" >/dev/null 2>&1 || { echo "SKIP: cmake ($cmake) not found"; exit 77; }
command -v "$cc" >/dev/null 2>&1 || { echo "SKIP: C compiler ($cc) not found"; exit 77; }
if [ "$mode" = pkgconfig ] && ! command -v pkg-config >/dev/null 2>&1; then
    echo "SKIP: pkg-config not found"; exit 77
fi
case "$libdir" in /*) echo "SKIP: absolute CMAKE_INSTALL_LIBDIR ($libdir) cannot be relocated"; exit 77 ;; esac

tmp=$(mktemp -d "${TMPDIR:-/tmp}/chute-abi-install.XXXXXX") || exit 1
if [ "${CHUTE_KEEP_TMP:-0}" = 1 ]; then echo "keeping $tmp"; else trap 'rm -rf "$tmp"' EXIT HUP INT TERM; fi
status=0
fail() { echo "FAIL: $*"; status=1; }

# install DEST [DESTDIR]: cmake --install into DEST (a prefix) or, with DESTDIR, into the staging tree.
install_to() {
    if [ $# -ge 2 ]; then
        DESTDIR=$2 "$cmake" --install "$build" >"$tmp/install.log" 2>&1
    else
        "$cmake" --install "$build" --prefix "$1" >"$tmp/install.log" 2>&1
    fi || { echo "FAIL: cmake --install failed:"; sed 's/^/    /' "$tmp/install.log"; exit 1; }
}

# run NAME LIBPATH PROGRAM: runs a consumer with the installed library first on the search path.
run_consumer() {
    name=$1 libpath=$2 prog=$3
    if ! LD_LIBRARY_PATH="$libpath${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$prog" >"$tmp/run.log" 2>&1; then
        fail "$name consumer did not run:"; sed 's/^/    /' "$tmp/run.log"; return
    fi
    echo "    $name: $(tail -n 1 "$tmp/run.log")"
    # It must have loaded the installed copy, not the build tree's or a system one.
    if command -v ldd >/dev/null 2>&1 && LD_LIBRARY_PATH="$libpath" ldd "$prog" 2>/dev/null | grep -q 'libchute\.so'; then
        where=$(LD_LIBRARY_PATH="$libpath" ldd "$prog" | sed -n 's/.*libchute\.so[^ ]* => \([^ ]*\).*/\1/p')
        case "$where" in
            "$libpath"/*) ;;
            *) fail "$name consumer resolves libchute to '$where', not under $libpath" ;;
        esac
    fi
}

case "$mode" in
layout)
    p=$tmp/prefix
    install_to "$p"
    for f in "$libdir/libchute.so" "$libdir/libchute.so.$soversion" "$libdir/libchute.so.$version" "$libdir/libchute.a" \
        "$libdir/pkgconfig/chute.pc" "$libdir/cmake/chute/chuteConfig.cmake" \
        "$libdir/cmake/chute/chuteConfigVersion.cmake" "$libdir/cmake/chute/chuteTargets.cmake" \
        "$incdir/chute/chute.h" "$incdir/chute/version.h" \
        "$datadir/chute/canopy-T1.csv" "$datadir/chute/canopy-T2.csv" "$datadir/chute/canopy-T3.csv"; do
        [ -e "$p/$f" ] || fail "not installed: $f"
    done
    [ -L "$p/$libdir/libchute.so.$soversion" ] || fail "$libdir/libchute.so.$soversion is not a symbolic link"
    [ -L "$p/$libdir/libchute.so" ] || fail "$libdir/libchute.so is not a symbolic link"
    # Exactly the public headers plus the generated version.h, and the header of each optional
    # component that was built (lib/config/chute/config.h, lib/grib/chute/grib.h, lib/gdal/chute/gdal.h): nothing
    # internal from lib/, no templates.
    (cd "$src/include/chute" && ls -- *.h; echo version.h
     [ -e "$p/$libdir/libchute_config.so" ] && echo config.h
     [ -e "$p/$libdir/libchute_grib.so" ] && echo grib.h
     [ -e "$p/$libdir/libchute_gdal.so" ] && echo gdal.h) | sort -u >"$tmp/want.txt"
    (cd "$p/$incdir/chute" && ls) | sort >"$tmp/got.txt"
    if ! cmp -s "$tmp/want.txt" "$tmp/got.txt"; then
        fail "installed headers differ from include/chute/*.h + version.h (+ config.h, grib.h, gdal.h):"; diff "$tmp/want.txt" "$tmp/got.txt" | sed 's/^/    /'
    fi
    grep -q "CHUTE_VERSION_STRING \"$version\"" "$p/$incdir/chute/version.h" ||
        fail "installed version.h does not define CHUTE_VERSION_STRING \"$version\""
    # (# starts a comment in .pc and .cmake files: configure_package_config_file names @PACKAGE_INIT@ in one)
    grep -q '@[A-Za-z_][A-Za-z_0-9]*@' "$p/$incdir/chute/version.h" && fail "unsubstituted @VAR@ left in version.h"
    for f in "$p/$libdir/pkgconfig/chute.pc" "$p/$libdir/cmake/chute/chuteConfig.cmake"; do
        if grep -v '^[[:space:]]*#' "$f" | grep -q '@[A-Za-z_][A-Za-z_0-9]*@'; then
            fail "unsubstituted @VAR@ left in installed $(basename "$f")"
        fi
    done
    for d in "$p/$datadir/chute"/canopy-T*.csv; do
        cmp -s "$d" "$src/data/$(basename "$d")" || fail "installed $(basename "$d") differs from data/"
    done
    [ $status -eq 0 ] && echo "PASS: installed layout under <prefix>/{$libdir,$incdir,$datadir}"
    ;;

pkgconfig)
    # (1) relocated install: cmake --install --prefix, somewhere else than the configured prefix.
    p=$tmp/prefix
    install_to "$p"
    pc_path=$p/$libdir/pkgconfig
    v=$(PKG_CONFIG_PATH="$pc_path" pkg-config --modversion chute 2>&1) || fail "pkg-config --modversion chute: $v"
    [ "$v" = "$version" ] || fail "pkg-config --modversion chute gives '$v', expected '$version'"
    flags=$(PKG_CONFIG_PATH="$pc_path" pkg-config --cflags --libs chute) || fail "pkg-config --cflags --libs chute"
    echo "    --prefix $p: pkg-config --cflags --libs chute = $flags"
    # Its -I directory must be the installed include directory (possibly spelt via ${pcfiledir}/..).
    pc_inc=$(PKG_CONFIG_PATH="$pc_path" pkg-config --cflags-only-I chute | sed -n 's/^ *-I\([^ ]*\).*/\1/p')
    if [ -z "$pc_inc" ] || [ ! -d "$pc_inc" ] ||
        [ "$(cd "$pc_inc" && pwd -P)" != "$(cd "$p/$incdir" && pwd -P)" ]; then
        fail "chute.pc installed with --prefix $p points elsewhere (-I$pc_inc;" \
             "$(grep '^prefix=' "$pc_path/chute.pc"), the configure-time prefix is $cfg_prefix)"
    fi
    # shellcheck disable=SC2086
    if "$cc" -std=c11 $extra "$src/tests/abi/consumer/consumer.c" -o "$tmp/consumer_pc" $flags >"$tmp/cc.log" 2>&1; then
        run_consumer "pkg-config (--prefix)" "$p/$libdir" "$tmp/consumer_pc"
    else
        fail "building with pkg-config flags from the --prefix install failed:"; sed 's/^/    /' "$tmp/cc.log"
    fi

    # The README's example is examples/land_case_p.c verbatim (its first ```c block), and,
    # built with the README's command line, prints what the README shows.
    awk '/^```c$/ { on = 1; next } on && /^```$/ { exit } on' "$src/README.md" >"$tmp/readme_example.c"
    cmp -s "$tmp/readme_example.c" "$src/examples/land_case_p.c" ||
        fail "the C example in README.md differs from examples/land_case_p.c"
    # shellcheck disable=SC2086
    if "$cc" -std=c11 $extra "$src/examples/land_case_p.c" -o "$tmp/land_case_p" $flags >"$tmp/cc.log" 2>&1; then
        # The command also appears in the example's own comment: the output follows the last one.
        want=$(grep -A 1 -F 'cc land_case_p.c $(pkg-config --cflags --libs chute)' "$src/README.md" | tail -n 1 |
            sed 's/^ *//')
        got=$(LD_LIBRARY_PATH="$p/$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$tmp/land_case_p" 2>&1)
        if [ -z "$want" ]; then
            fail "README.md shows no output line after the land_case_p.c command"
        elif [ "$got" != "$want" ]; then
            fail "examples/land_case_p.c prints '$got', README.md shows '$want'"
        else
            echo "    examples/land_case_p.c: $got (as README.md shows)"
        fi
    else
        fail "building examples/land_case_p.c with pkg-config flags failed:"; sed 's/^/    /' "$tmp/cc.log"
    fi

    # (1b) the same prefix moved elsewhere after the install: every .pc file follows it.
    moved=$tmp/moved/prefix
    mkdir -p "$tmp/moved" && mv "$p" "$moved" || fail "cannot move $p"
    for pc in "$moved/$libdir/pkgconfig"/*.pc; do
        m=$(basename "$pc" .pc)
        got=$(PKG_CONFIG_PATH="$moved/$libdir/pkgconfig" pkg-config --variable=includedir "$m")
        [ -d "$got" ] && [ "$(cd "$got" && pwd -P)" = "$(cd "$moved/$incdir" && pwd -P)" ] ||
            fail "$m.pc in a moved prefix gives includedir '$got', not $moved/$incdir"
    done
    flags=$(PKG_CONFIG_PATH="$moved/$libdir/pkgconfig" pkg-config --cflags --libs chute) || fail "pkg-config (moved)"
    echo "    moved to $moved: pkg-config --cflags --libs chute = $flags"
    # shellcheck disable=SC2086
    if "$cc" -std=c11 $extra "$src/tests/abi/consumer/consumer.c" -o "$tmp/consumer_moved" $flags >"$tmp/cc.log" 2>&1; then
        run_consumer "pkg-config (moved prefix)" "$moved/$libdir" "$tmp/consumer_moved"
    else
        fail "building with pkg-config flags from the moved prefix failed:"; sed 's/^/    /' "$tmp/cc.log"
    fi

    # (2) staged install: DESTDIR + PKG_CONFIG_SYSROOT_DIR, the packagers' route.
    stage=$tmp/stage
    install_to "$stage" "$stage"
    sp=$stage$cfg_prefix
    flags=$(PKG_CONFIG_SYSROOT_DIR="$stage" PKG_CONFIG_PATH="$sp/$libdir/pkgconfig" pkg-config --cflags --libs chute) ||
        fail "pkg-config in the DESTDIR tree"
    echo "    DESTDIR $stage: pkg-config --cflags --libs chute = $flags"
    # shellcheck disable=SC2086
    if "$cc" -std=c11 $extra "$src/tests/abi/consumer/consumer.c" -o "$tmp/consumer_stage" $flags >"$tmp/cc.log" 2>&1; then
        run_consumer "pkg-config (DESTDIR)" "$sp/$libdir" "$tmp/consumer_stage"
    else
        fail "building with pkg-config flags from the DESTDIR tree failed:"; sed 's/^/    /' "$tmp/cc.log"
    fi
    [ $status -eq 0 ] && echo "PASS: pkg-config consumers built and ran"
    ;;

cmake)
    install_to "$tmp/installed"
    p=$tmp/moved/prefix # the package must not depend on where it was installed
    mkdir -p "$tmp/moved" && mv "$tmp/installed" "$p" || fail "cannot move the install"
    cb=$tmp/consumer-build
    if ! "$cmake" -S "$src/tests/abi/consumer" -B "$cb" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$extra" -DCMAKE_EXE_LINKER_FLAGS="$extra" \
        -DCMAKE_PREFIX_PATH="$p" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
        -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >"$tmp/configure.log" 2>&1; then
        echo "FAIL: configuring the find_package(chute) consumer failed:"; sed 's/^/    /' "$tmp/configure.log"; exit 1
    fi
    found=$(sed -n 's/^-- found chute .* in //p' "$tmp/configure.log")
    echo "    find_package(chute CONFIG REQUIRED): $(grep '^-- found chute' "$tmp/configure.log" | sed 's/^-- //')"
    case "$found" in
        "$p"/*) ;;
        *) fail "find_package found chute in '$found', not under the install prefix $p" ;;
    esac
    if ! "$cmake" --build "$cb" >"$tmp/build.log" 2>&1; then
        echo "FAIL: building the find_package(chute) consumer failed:"; sed 's/^/    /' "$tmp/build.log"; exit 1
    fi
    run_consumer "chute::chute" "$p/$libdir" "$cb/consumer_shared"
    run_consumer "chute::chute_static" "$p/$libdir" "$cb/consumer_static"
    if command -v readelf >/dev/null 2>&1 && readelf -d "$cb/consumer_static" | grep -q 'libchute\.so'; then
        fail "consumer_static (chute::chute_static) depends on libchute.so"
    fi
    # Components: those installed are found (and their targets defined), the others refused with why.
    have=""
    [ -e "$p/$libdir/cmake/chute/chuteConfigComponentTargets.cmake" ] && have="$have config"
    [ -e "$p/$libdir/cmake/chute/chuteGribTargets.cmake" ] && have="$have grib"
    [ -e "$p/$libdir/cmake/chute/chuteGdalTargets.cmake" ] && have="$have gdal"
    for comp in config grib gdal nosuch; do
        cc_dir=$tmp/components-$comp
        mkdir -p "$cc_dir"
        cat >"$cc_dir/CMakeLists.txt" <<EOF2
cmake_minimum_required(VERSION 3.16)
project(components LANGUAGES C)
find_package(chute 1.0 CONFIG REQUIRED COMPONENTS $comp)
message(STATUS "chute_${comp}_FOUND=\${chute_${comp}_FOUND}")
EOF2
        "$cmake" -S "$cc_dir" -B "$cc_dir/build" -G "$generator" -DCMAKE_C_COMPILER="$cc" -DCMAKE_PREFIX_PATH="$p" \
            -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$tmp/comp.log" 2>&1
        rc=$?
        case " $have " in
        *" $comp "*)
            [ $rc -eq 0 ] && grep -q "chute_${comp}_FOUND=TRUE" "$tmp/comp.log" ||
                { fail "find_package(chute COMPONENTS $comp) failed with the component installed:"; sed 's/^/    /' "$tmp/comp.log"; }
            echo "    find_package(chute REQUIRED COMPONENTS $comp): found" ;;
        *)
            [ $rc -ne 0 ] || fail "find_package(chute REQUIRED COMPONENTS $comp) succeeded without the component"
            if [ "$comp" = nosuch ]; then want="has no component 'nosuch'"; else want="component $comp: libchute_$comp"; fi
            tr -s ' \n' '  ' <"$tmp/comp.log" | grep -q "$want" ||
                { fail "find_package(chute COMPONENTS $comp) does not say why it failed:"; sed 's/^/    /' "$tmp/comp.log"; }
            echo "    find_package(chute REQUIRED COMPONENTS $comp): refused, saying why" ;;
        esac
    done
    if [ -n "$have" ]; then
        mkdir -p "$tmp/components-all"
        printf 'cmake_minimum_required(VERSION 3.16)\nproject(c LANGUAGES C)\nfind_package(chute CONFIG REQUIRED COMPONENTS%s)\n' \
            "$have" >"$tmp/components-all/CMakeLists.txt"
        "$cmake" -S "$tmp/components-all" -B "$tmp/components-all/build" -G "$generator" -DCMAKE_C_COMPILER="$cc" \
            -DCMAKE_PREFIX_PATH="$p" >"$tmp/comp.log" 2>&1 || fail "find_package(chute COMPONENTS$have) failed"
    fi
    # A prefix without the GRIB2 component (its targets removed, as a build without ecCodes
    # installs): REQUIRED refuses and says how to get it, OPTIONAL_COMPONENTS goes on without.
    rm -f "$p/$libdir/cmake/chute/chuteGribTargets.cmake"
    mkdir -p "$tmp/nogrib" "$tmp/optgrib"
    printf 'cmake_minimum_required(VERSION 3.16)\nproject(c LANGUAGES C)\nfind_package(chute CONFIG REQUIRED COMPONENTS grib)\n' \
        >"$tmp/nogrib/CMakeLists.txt"
    if "$cmake" -S "$tmp/nogrib" -B "$tmp/nogrib/build" -G "$generator" -DCMAKE_C_COMPILER="$cc" -DCMAKE_PREFIX_PATH="$p" \
        >"$tmp/comp.log" 2>&1; then
        fail "find_package(chute REQUIRED COMPONENTS grib) succeeded without chuteGribTargets.cmake"
    elif ! tr -s ' \n' '  ' <"$tmp/comp.log" | grep -q "libchute_grib (GRIB2 forecasts) was not built: it needs ecCodes"; then
        fail "find_package(chute COMPONENTS grib) without the component does not say why:"; sed 's/^/    /' "$tmp/comp.log"
    else
        echo "    without the grib component: REQUIRED COMPONENTS grib refused, saying libchute_grib was not built"
    fi
    printf 'cmake_minimum_required(VERSION 3.16)\nproject(c LANGUAGES C)\nfind_package(chute CONFIG REQUIRED OPTIONAL_COMPONENTS grib)\nmessage(STATUS "grib=${chute_grib_FOUND}")\n' \
        >"$tmp/optgrib/CMakeLists.txt"
    "$cmake" -S "$tmp/optgrib" -B "$tmp/optgrib/build" -G "$generator" -DCMAKE_C_COMPILER="$cc" -DCMAKE_PREFIX_PATH="$p" \
        >"$tmp/comp.log" 2>&1 && grep -q "grib=FALSE" "$tmp/comp.log" ||
        { fail "OPTIONAL_COMPONENTS grib without the component:"; sed 's/^/    /' "$tmp/comp.log"; }
    [ $status -eq 0 ] && echo "PASS: find_package(chute) consumers built and ran"
    ;;

tool)
    p=$tmp/prefix
    install_to "$p"
    [ -x "$p/bin/chute" ] || { echo "SKIP: this build has no chute program"; exit 77; }
    chute=$p/bin/chute
    # share/doc/chute: the manual, the examples, the licence.
    for f in LICENSE README.md cli.md api.md examples/quick.yaml examples/land_case_p.c; do
        [ -s "$p/$datadir/doc/chute/$f" ] || fail "not installed: $datadir/doc/chute/$f"
    done
    cmp -s "$p/$datadir/doc/chute/LICENSE" "$src/LICENSE" || fail "the installed LICENSE differs"
    # Man pages: chute(1) and one per command of `chute --help`, each naming the command's options.
    cmds=$("$chute" --help | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' | grep -vx chute)
    [ -n "$cmds" ] || fail "chute --help lists no commands"
    man1=$p/$datadir/man/man1
    if [ ! -e "$man1/chute.1" ]; then
        echo "    no man pages (built without help2man: CHUTE_BUILD_MAN)"
    else
        for c in "" $cmds; do
            page=$man1/chute${c:+-$c}.1
            [ -s "$page" ] || { fail "no man page $page"; continue; }
            grep -q "^\.TH CHUTE${c:+-$(echo "$c" | tr a-z A-Z)} " "$page" || fail "$page: wrong title"
            # every long option of the --help text appears in the page (roff escapes '-' as '\-')
            for o in $("$chute" $c --help | grep -oE -- '--[a-z][a-z-]*' | sort -u); do
                grep -qF -- "$(echo "$o" | sed 's/-/\\-/g')" "$page" || fail "$page does not name $o"
            done
            if command -v man >/dev/null 2>&1; then
                w=$(MANWIDTH=80 man --warnings -l "$page" 2>&1 >/dev/null)
                [ -z "$w" ] || fail "man --warnings -l $page: $w"
            fi
        done
        echo "    man pages: chute(1) and $(echo $cmds | wc -w) commands, each naming its options"
    fi
    # Bash completion, in a bash subshell without the user's files.
    comp=$p/$datadir/bash-completion/completions/chute
    [ -s "$comp" ] || fail "not installed: $datadir/bash-completion/completions/chute"
    if ! command -v bash >/dev/null 2>&1; then
        echo "    bash not found: completion not tried"
    else
        mkdir -p "$tmp/cw/sub" && touch "$tmp/cw/a.yaml" "$tmp/cw/b.txt" "$tmp/cw/s.samples"
        cat >"$tmp/comp.sh" <<'EOF2'
. "$1" || exit 1
complete -p chute || exit 1
cd "$2" || exit 1
t() { COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMP_LINE="$*"; COMP_POINT=${#COMP_LINE}; COMPREPLY=()
      _chute chute "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"; echo "$*|${COMPREPLY[*]}"; }
t chute m
t chute mc --sa
t chute wind --sa
t chute mc --progress = l
t chute mc --set wind.gust.ps
t chute -
t chute mc ""
t chute merge ""
t chute study --thr
EOF2
        cat >"$tmp/comp.want" <<'EOF2'
complete -o filenames -F _chute chute
chute m|mc merge
chute mc --sa|--samples
chute wind --sa|--sample
chute mc --progress = l|lines
chute mc --set wind.gust.ps|wind.gust.psi_m_s=
chute -|--help --version -h -V
chute mc |a.yaml sub
chute merge |s.samples sub
chute study --thr|--threads
EOF2
        for with in plain bash-completion; do
            pre=""
            if [ $with = bash-completion ]; then
                [ -r /usr/share/bash-completion/bash_completion ] || continue
                pre=". /usr/share/bash-completion/bash_completion;"
            fi
            PATH="$p/bin:$PATH" bash --norc --noprofile -c "$pre . \"$tmp/comp.sh\" \"$comp\" \"$tmp/cw\"" \
                >"$tmp/comp.got" 2>&1
            if cmp -s "$tmp/comp.want" "$tmp/comp.got"; then
                echo "    bash completion ($with): $(($(wc -l <"$tmp/comp.want") - 1)) cases as expected"
            else
                fail "bash completion ($with):"; diff "$tmp/comp.want" "$tmp/comp.got" | sed 's/^/    /'
            fi
        done
    fi
    [ $status -eq 0 ] && echo "PASS: man pages, bash completion and documentation installed"
    ;;

*)
    echo "usage: $0 layout|pkgconfig|cmake|tool ..."; exit 2 ;;
esac
exit $status
