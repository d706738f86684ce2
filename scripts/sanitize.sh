#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer (gcc)
# in build-asan/ and runs it with ctest.
#   scripts/sanitize.sh [CTEST_ARGS...]      e.g. scripts/sanitize.sh -R Cli
#   TARGETS="arisim test_cli test_io" scripts/sanitize.sh -R 'Cli|Robust|Recorder'
#     builds only those targets (default: everything) and runs the tests named.
# Any UB report aborts the test (-fno-sanitize-recover=undefined).
# Leak checking is off (detect_leaks=0): Simbody's and SUNDIALS' libraries are
# not instrumented and keep static allocations alive at exit (see
# docs/validation.md, "Robustness"); ASan's memory-error checks stay on.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-2}
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
  -DCMAKE_C_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  >/dev/null
# shellcheck disable=SC2086
cmake --build build-asan -j"$JOBS" ${TARGETS:+--target $TARGETS}
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan -j"$JOBS" --output-on-failure ${TARGETS:+-E NOT_BUILT} "$@"
