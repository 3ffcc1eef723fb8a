#!/usr/bin/env bash
# The test command: installs what the tests need, then builds and runs the whole suite
# twice, once in a normal optimised build and once under AddressSanitizer +
# UndefinedBehaviorSanitizer, runs the tests that use threads (the Monte Carlo driver, the
# thread contract, interrupts) under ThreadSanitizer, and finally a few quick tests under
# valgrind. The normal build carries the ABI check: symbol versions against
# abi/symbols-in-versions, and abidiff against the committed baseline abi/libchute.so.1.abi
# (ctest -L abi; docs/api.md, "Versioning"). Then libFuzzer runs every fuzz harness for a
# bounded time (tools/fuzz.sh; CHUTE_FUZZ_SECONDS per harness, default 30).
#   bash tools/test.sh            (from the project root)
# Build trees go to build-test/, build-asan/, build-tsan/, build-fuzz/ (override with CHUTE_BUILD_ROOT).
set -euo pipefail
cd "$(dirname "$0")/.."
CHUTE_DEPS_VALGRIND=1 CHUTE_DEPS_ABI=1 CHUTE_DEPS_BROWSER=1 CHUTE_DEPS_GDAL=1 bash tools/deps.sh
root=${CHUTE_BUILD_ROOT:-.}
jobs=$(nproc 2>/dev/null || echo 2)

echo "== normal build (Release; the library with -g for abidiff, same code) =="
# ON, not AUTO: a missing dependency must fail here, not quietly drop tests.
cmake -S . -B "$root/build-test" -DCMAKE_BUILD_TYPE=Release -DCHUTE_BUILD_TESTS=ON -DCHUTE_BUILD_CLI=ON \
    -DCHUTE_ABI_CHECK=ON -DCHUTE_WITH_GDAL=ON
cmake --build "$root/build-test" -j "$jobs"
(cd "$root/build-test" && ctest --output-on-failure -j "$jobs")

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build =="
cmake -S . -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCHUTE_SANITIZE=ON -DCHUTE_BUILD_TESTS=ON \
    -DCHUTE_BUILD_CLI=ON
cmake --build "$root/build-asan" -j "$jobs"
(cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --output-on-failure -j "$jobs" -LE valgrind)  # valgrind and ASan do not mix

echo "== ThreadSanitizer build: the Monte Carlo driver, interrupts from other threads =="
cmake -S . -B "$root/build-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCHUTE_SANITIZE_THREAD=ON \
    -DCHUTE_BUILD_TESTS=ON -DCHUTE_BUILD_CLI=OFF -DCHUTE_BUILD_BENCH=OFF
# test_mc: chute_mc_run_sample from 4 threads on one handle, cancel from another thread;
# test_mc_api: threaded runs, ranges and counts, a second run of one handle refused (CHUTE_E_STATE);
# test_sim_control: chute_sim_interrupt from another thread, a second run_to_landing refused.
# test_weather_mc: ensembles and wind uncertainty in threaded runs.
# test_mc_caller_thread: a 1-thread run on the calling thread, cancelled from another one.
cmake --build "$root/build-tsan" -j "$jobs" --target test_mc test_mc_api test_mc_caller_thread test_sim_control test_weather_mc
(cd "$root/build-tsan" && TSAN_OPTIONS=halt_on_error=1 ctest --output-on-failure -R '^(test_mc|test_mc_api|test_mc_caller_thread|test_sim_control|test_weather_mc)$')

if command -v valgrind >/dev/null 2>&1; then
    echo "== valgrind (memcheck) on the quick tests =="
    for t in test_case_p test_validation test_stats; do
        [ -x "$root/build-test/tests/$t" ] || continue
        valgrind -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
            "$root/build-test/tests/$t" >/dev/null
        echo "valgrind clean: $t"
    done
    # The I/O fault program under memcheck too (the allocation sweep runs under ASan above).
    valgrind -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
        "$root/build-test/tests/fault/fault_io" "$root/build-test/tests/fault/work-io-valgrind" >/dev/null
    echo "valgrind clean: fault_io"
fi

# libFuzzer on every reader, the config loader and the command line, under ASan + UBSan, for a
# bounded time: 30 s per harness by default, two at a time (about 2 minutes for the 7
# harnesses, plus the clang build); docs/reliability.md gives a developer's longer run.
echo "== fuzzing (tools/fuzz.sh, ${CHUTE_FUZZ_SECONDS:-30} s per harness) =="
CHUTE_FUZZ_SECONDS=${CHUTE_FUZZ_SECONDS:-30} bash tools/fuzz.sh
echo "all test runs passed"
