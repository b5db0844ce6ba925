#!/usr/bin/env bash
# Regenerates the user-guide screenshots (docs/images/studio-*.png) with the
# studio's scriptable start, under Xvfb. Usage:
#   scripts/screenshots.sh [BUILD_DIR] [SCAN] [MODEL]
# BUILD_DIR defaults to build/release; SCAN to the first population scan;
# MODEL (from `shapefactor fit`) is fitted on all 30 population scans
# into a temporary folder when not given.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/release}"
scan="${2:-$root/../shared/data/population/f001.scan.ply}"
studio="$build/bin/shapefactor-studio"
model="${3:-}"
out="$root/docs/images"
[[ -x "$studio" ]] || { echo "no $studio: build the shapefactor-studio target first" >&2; exit 2; }
[[ -f "$scan" ]] || { echo "no scan at $scan" >&2; exit 2; }
mkdir -p "$out"
export QT_QPA_PLATFORM=xcb
# A throw-away settings folder: screenshots must not depend on a user's layout.
export XDG_CONFIG_HOME="$(mktemp -d)"
work="$(mktemp -d)"
trap 'rm -rf "$XDG_CONFIG_HOME" "$work"' EXIT
if [[ -z "$model" ]]; then
  population="$(dirname "$scan")"
  mapfile -t members < <(ls "$population"/f0[0-9][0-9].scan.ply)
  "$build/bin/shapefactor" fit "${members[@]}" --sizes bust,waist,hip,stature --work "$work/bodies" \
    --out "$work/model.ply"
  model="$work/model.ply"
fi

shoot() {  # view camera file
  xvfb-run -a -s "-screen 0 1920x1080x24" "$studio" "$scan" --model "$model" --run --view "$1" \
    --camera "$2" --window 1600x1000 --screenshot "$out/$3" --quit
  echo "wrote $out/$3"
}
shoot cloud front studio-cloud.png
shoot contours iso studio-contours.png
shoot heatmap front studio-heatmap.png
shoot morph front studio-morph.png
# A figure through the export path (same renderer as `shapefactor render`).
xvfb-run -a -s "-screen 0 1920x1080x24" "$studio" "$scan" --run --view contours --camera front \
  --figure "$out/studio-figure-contours.png" --quit
echo "wrote $out/studio-figure-contours.png"
