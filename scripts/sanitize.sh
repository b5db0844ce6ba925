#!/bin/sh
# Builds the `sanitize` preset (gcc, ASan + UBSan, no GUI) and runs every unit,
# integration and robustness test under it. Any sanitizer report fails its test:
# UBSan is built with -fno-sanitize-recover, ASan aborts on its first error.
# Leak detection is off here (Qt's and the plugin loader's process-lifetime
# allocations); the fuzzers (scripts/fuzz.sh) run with it on.
# Usage: scripts/sanitize.sh [CTEST-ARGS...]   (e.g. -R ModelFile)
set -eu
cd "$(dirname "$0")/.."
# Also for the build: nothing instrumented runs during it, but keep one setting.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
start=$(date +%s)
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
built=$(date +%s)
status=0
ctest --preset sanitize -L 'unit|integration|robustness' "$@" || status=$?
echo "sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
exit $status
