#!/usr/bin/env bash
# Regenerates the image baselines of tests/rendering/baselines/ from the current
# code (after an intended change of a view). LOOK at every PNG before
# committing: a black or empty image is a bug, not a baseline.
# Usage: scripts/update-baselines.sh [build-dir]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
cmake --build "$build" --target test_render_views
export QT_QPA_PLATFORM=xcb
SF_UPDATE_BASELINES=1 xvfb-run -a -s "-screen 0 1920x1080x24" "$build/bin/test_render_views"
# Then the normal comparison must pass against the new baselines.
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/bin/test_render_views"
git status --short tests/rendering/baselines
