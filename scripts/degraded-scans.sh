#!/usr/bin/env bash
# Writes the degraded scans of docs/cleaning.md (phantom/ScanDegrader through
# the degrade-scan tool): the dense bench scan with a floor and 2 % flying
# pixels (the clean step's benchmark: process it against the clean dense scan)
# and public scan f001 with floor, turntable, 2 % flying pixels, a column and a
# second cluster (the figure of a cleaned scan).
# Usage: scripts/degraded-scans.sh [out dir (default /tmp/sf-degraded)] [build dir]
# With SF_FIGURE=1 it also renders docs/images/cleaning-f001.png from the f001 scan.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/tmp/sf-degraded}
build=${2:-build/release}
data=../shared/data
mkdir -p "$out"
"$build/bin/degrade-scan" "$data/bench/dense.scan.ply" "$data/bench/dense.truth.json" \
  "$out/dense-floor-outliers.scan.ply" --floor --outliers 0.02
"$build/bin/degrade-scan" "$data/population/f001.scan.ply" "$data/population/f001.truth.json" \
  "$out/f001-all.scan.ply" --floor --turntable --outliers 0.02 --column --cluster
# The figure of docs/cleaning.md: the cleaned f001, removed points in grey.
if [[ "${SF_FIGURE:-}" == 1 ]]; then
  run=()
  [[ -z "${DISPLAY:-}" ]] && run=(xvfb-run -a -s "-screen 0 1920x1080x24")
  "${run[@]}" "$build/bin/shapefactor" render "$out/f001-all.scan.ply" --view cloud --removed --no-names \
    --camera side --size 900x900 --png docs/images/cleaning-f001.png
fi
