#!/bin/sh
# Builds the `fuzz` preset (clang, libFuzzer + ASan + UBSan) and runs every
# harness for N seconds (default 60) from its seed corpus in
# tests/fuzz/corpus/<harness>/ (with tests/fuzz/dict/<harness>.dict if there is
# one). Fails on any crash, leak, timeout or sanitizer report; the offending
# input is kept as build/fuzz/artifacts/<harness>-crash-* (docs/robustness.md).
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS...]
#   harnesses: ply obj stl xyz pcd (scan readers), model (model file), project (studio project), shard (fit shard), bodymeta (body-file metadata)
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
harnesses=${*:-ply obj stl xyz pcd model project shard bodymeta}
# A fixed seed makes a CI run reproducible (a finding recurs on a rerun);
# SF_FUZZ_SEED=0 lets libFuzzer pick one, for longer exploratory runs.
seed=${SF_FUZZ_SEED:-1}

start=$(date +%s)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
echo "fuzz build: $(($(date +%s) - start)) s"

failed=""
for harness in $harnesses; do
  work=build/fuzz/corpus-work/$harness   # grows across runs; the seeds stay untouched
  log=build/fuzz/$harness.log
  dict=tests/fuzz/dict/$harness.dict
  mkdir -p "$work" build/fuzz/artifacts
  set -- -max_total_time="$seconds" -seed="$seed" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
         -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$harness-"
  [ -f "$dict" ] && set -- "$@" -dict="$dict"
  echo "== fuzz_$harness for ${seconds}s"
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     "build/fuzz/bin/fuzz_$harness" "$@" "$work" "tests/fuzz/corpus/$harness" >"$log" 2>&1 \
     && ! grep -q "runtime error:" "$log"; then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "   ok: $execs executions, corpus $(ls "$work" | wc -l) files"
  else
    echo "   FAILED (see $log):"
    grep -E "ERROR|runtime error|SUMMARY|Test unit written" "$log" | head -5 | sed 's/^/   /'
    failed="$failed $harness"
  fi
done
[ -z "$failed" ] || { echo "fuzzing found problems in:$failed"; exit 1; }
echo "all harnesses ran ${seconds}s without a finding"
