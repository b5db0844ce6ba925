#!/usr/bin/env bash
# README command (2): set up, build, and run the whole test suite under Xvfb.
# Extra arguments go to ctest (e.g. -L rendering, -R Ply).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
preset=${SF_PRESET:-release}
scripts/build.sh "$preset"
export QT_QPA_PLATFORM=xcb
# -noreset: ctest starts and ends many X clients; an Xvfb left with none
# resets and refuses the next one for a moment (a CI run lost a test to it).
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --preset "$preset" "$@"
