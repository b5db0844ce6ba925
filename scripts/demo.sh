#!/usr/bin/env bash
# README command (1): set up, build, and run the demo on built-in phantom scans.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release apps
export QT_QPA_PLATFORM=xcb
out=${1:-demo-output}
xvfb-run -a -s "-screen 0 1920x1080x24" build/release/bin/shapefactor demo --out "$out"
