#!/bin/sh
# The component layering of lib/ (lib/CMakeLists.txt, chute_component) is enforced by include
# paths: a component sees only its own folder, those below it, lib/shared and include/. A
# relative #include ("../sim/x.h") would walk around that rule, and a source compiled from
# another component's folder would blur which component owns it; this test refuses both.
# lib/shared is the one folder whose sources other binaries compile on purpose.
# The tool has the same rule inside it (cli/CMakeLists.txt): cli/out, the outputs, is
# compiled with an include path without cli/cmd, the commands; this test also refuses an
# output file that names a command header (by name or as "cmd/..."), an include path of
# chute_cli_out that names cli/cmd, and a source of another folder in chute_cli_out; and
# cli/'s top level holds only its CMakeLists.txt and completion/ (every source has a role
# folder: a file at the top would be seen by neither or compiled outside the rule).
# Usage: test_layering.sh SOURCE_DIR
src=${1:?usage: test_layering.sh SOURCE_DIR}
cd "$src" || exit 1
status=0
bad=$(grep -rn '#include "\.\./\|#include "/' lib cli --include='*.c' --include='*.h')
if [ -n "$bad" ]; then
    echo "relative or absolute #include (walks around the component include paths):"
    echo "$bad"
    status=1
fi
bad=$(grep -n '\.\./[a-z_/]*\.c' lib/*/CMakeLists.txt | grep -v ':[0-9]*: *#' | grep -v '\.\./shared/[a-z_]*\.c')
if [ -n "$bad" ]; then
    echo "a component compiles a source of another component's folder (only lib/shared's may be):"
    echo "$bad"
    status=1
fi
if [ -d cli ]; then
    bad=$(ls -A cli | grep -v '^CMakeLists\.txt$' | grep -v '^completion$' | grep -v '^cmd$' | grep -v '^out$')
    if [ -n "$bad" ]; then
        echo "cli/ holds more than CMakeLists.txt, completion/, cmd/ and out/ (put each file in its role folder):"
        echo "$bad"
        status=1
    fi
fi
# cli/out sees itself and the library (the config component, the public API); never cli/cmd.
if [ -d cli/out ] && [ -d cli/cmd ]; then
    cmd_headers=$(cd cli/cmd && ls -- *.h 2>/dev/null)
    bad=""
    for h in $cmd_headers; do
        hit=$(grep -n "#include \"$h\"" cli/out/*.c cli/out/*.h 2>/dev/null)
        [ -n "$hit" ] && bad="$bad$hit
"
    done
    hit=$(grep -n '#include "cmd/' cli/out/*.c cli/out/*.h 2>/dev/null)
    [ -n "$hit" ] && bad="$bad$hit
"
    if [ -n "$bad" ]; then
        echo "an output file (cli/out) includes a command header (cli/cmd): hand it what it needs as a parameter:"
        printf '%s' "$bad"
        status=1
    fi
    # The target's own lines in cli/CMakeLists.txt: its sources and its include path.
    block=$(awk '/^add_library\(chute_cli_out OBJECT/,/\)$/' cli/CMakeLists.txt)
    if [ -z "$block" ]; then
        echo "cli/CMakeLists.txt has no add_library(chute_cli_out OBJECT ...): cli/out has no include path of its own"
        status=1
    fi
    bad=$(printf '%s\n' "$block" | sed 1d | tr ' ' '\n' | sed 's/)$//' | grep -v '^$' | grep -v '^out/[a-z_]*\.c$' |
        grep -v '^\${CMAKE_CURRENT_BINARY_DIR}/html_assets\.c$')
    if [ -n "$bad" ]; then
        echo "chute_cli_out compiles sources from outside cli/out:"
        echo "$bad"
        status=1
    fi
    incs=$(awk '/^target_include_directories\(chute_cli_out /,/\)$/' cli/CMakeLists.txt)
    if [ -z "$incs" ] || printf '%s\n' "$incs" | grep -q '/cmd'; then
        echo "chute_cli_out's include path is missing or names cli/cmd:"
        echo "$incs"
        status=1
    fi
fi
[ $status -eq 0 ] && echo "layering: no include or source crosses a component folder; cli/out does not see cli/cmd; cli/ holds only its role folders"
exit $status
