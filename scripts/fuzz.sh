#!/bin/sh
# Builds the `fuzz` preset (clang, libFuzzer + ASan + UBSan) and runs every
# reader harness for N seconds (default 60) from its seed corpus in
# tests/fuzz/corpus/<reader>/. Fails on any crash, leak, timeout or sanitizer
# report; the offending input is kept as build/fuzz/artifacts/<reader>-crash-*.
# Usage: scripts/fuzz.sh [SECONDS] [READER...]   (readers: ply obj stl xyz pcd)
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
readers=${*:-ply obj stl xyz pcd}

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

failed=""
for reader in $readers; do
  work=build/fuzz/corpus-work/$reader   # grows across runs; the seeds stay untouched
  log=build/fuzz/$reader.log
  mkdir -p "$work" build/fuzz/artifacts
  echo "== fuzz_$reader for ${seconds}s"
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     "build/fuzz/bin/fuzz_$reader" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$reader-" \
       "$work" "tests/fuzz/corpus/$reader" >"$log" 2>&1 \
     && ! grep -q "runtime error:" "$log"; then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "   ok: $execs executions, corpus $(ls "$work" | wc -l) files"
  else
    echo "   FAILED (see $log):"
    grep -E "ERROR|runtime error|SUMMARY|Test unit written" "$log" | head -5 | sed 's/^/   /'
    failed="$failed $reader"
  fi
done
[ -z "$failed" ] || { echo "fuzzing found problems in:$failed"; exit 1; }
echo "all harnesses ran ${seconds}s without a finding"
