#!/bin/sh
# Writes the bad-input corpus (issue 6, docs/robustness.md) for looking at by
# hand: tests/data/bad/generated/ by default (not committed: the phantom-derived
# scans are megabytes; the robustness tests generate their own copy in the
# build tree). Usage: scripts/make-bad-corpus.sh [OUT_DIR] [BUILD_DIR]
set -eu
cd "$(dirname "$0")/.."
out=${1:-tests/data/bad/generated}
build=${2:-build/release}
[ -f "$build/CMakeCache.txt" ] || cmake --preset release >/dev/null
cmake --build "$build" --target make_bad_corpus
rm -rf "$out"
"$build/bin/make_bad_corpus" "$out"
echo "corpus written to $out (manifest.tsv: name, file, expected outcome, reason, note)"
