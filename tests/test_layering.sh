#!/bin/sh
# The component layering of lib/ (lib/CMakeLists.txt, chute_component) is enforced by include
# paths: a component sees only its own folder, those below it, lib/shared and include/. A
# relative #include ("../sim/x.h") would walk around that rule, and a source compiled from
# another component's folder would blur which component owns it; this test refuses both.
# lib/shared is the one folder whose sources other binaries compile on purpose.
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
[ $status -eq 0 ] && echo "layering: no include or source crosses a component folder"
exit $status
