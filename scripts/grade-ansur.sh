#!/usr/bin/env bash
# The ANSUR II grading run of docs/grading.md, rerunnable: process the 30
# public scans, fit a joint model, grade all 1,986 women of the ANSUR II female
# table (open loop timed three times, closed loop, with PLY bodies), draw the
# figures into docs/images/ and print the numbers; then a size chart made from
# the table (scripts/size-chart-from-ansur.py) is graded in the Studio's
# size-run view, whose screenshot and two figures go to docs/images/ too. Usage:
#   scripts/grade-ansur.sh [BUILD_DIR] [OUT_DIR]
# BUILD_DIR defaults to build/release (targets: apps, with the Studio), OUT_DIR to
# BUILD_DIR/grade-ansur. The body files (about 10 GB) are deleted after the
# timed run unless KEEP_BODIES=1.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/release}"
out="${2:-$build/grade-ansur}"
cli="$build/bin/shapefactor"
data="$root/../shared/data"
table="$data/ansur/ANSUR_II_FEMALE.csv"
[[ -x "$cli" ]] || { echo "no $cli: build the apps target first" >&2; exit 2; }
[[ -f "$table" ]] || { echo "no ANSUR table at $table" >&2; exit 2; }
python=/usr/bin/python3  # Debian's, where python3-matplotlib goes (not a pyenv/venv one on PATH)
if ! "$python" -c "import matplotlib" 2>/dev/null; then  # only for the figures, not in setup.sh
  echo "installing python3-matplotlib for the figures"
  apt-get install -y python3-matplotlib >/dev/null || { apt-get update >/dev/null && apt-get install -y python3-matplotlib >/dev/null; }
fi
mkdir -p "$out"
log="$out/timings.txt"
: > "$log"

"$cli" process "$data"/population/f0[0-9][0-9].scan.ply --out "$out/bodies" > "$out/process.log" 2>&1
# waist_navel (ANSUR's waistcircumference is taken at the navel) when this build measures it.
if "$cli" measure "$out/bodies/f001.scan.body.ply" --json | grep -q '"waist_navel"'; then
  sizes=bust,waist_navel,hip,stature
else
  sizes=bust,waist,hip,stature
fi
echo "sizes: $sizes" | tee -a "$log"
"$cli" fit "$out"/bodies/f0*.scan.body.ply --sizes "$sizes" --out "$out/model.ply" > "$out/fit.log"

timed() {  # label, then the grade arguments
  local label="$1"; shift
  local load; load="$(cut -d' ' -f1-3 /proc/loadavg)"
  /usr/bin/time -v "$cli" grade "$out/model.ply" --table "$table" --columns ansur --force "$@" \
    > "$out/grade.log" 2> "$out/time.log"
  local wall; wall="$(grep 'Elapsed (wall clock)' "$out/time.log" | awk '{print $NF}')"
  local rss; rss="$(grep 'Maximum resident' "$out/time.log" | awk '{print $NF}')"
  local user; user="$(grep 'User time' "$out/time.log" | awk '{print $NF}')"
  local sys; sys="$(grep 'System time' "$out/time.log" | awk '{print $NF}')"
  echo "$label: wall $wall, user ${user} s, sys ${sys} s, max RSS ${rss} KB, load before $load" | tee -a "$log"
}
for run in 1 2 3; do timed "open loop, no bodies, run $run" --out "$out/open"; done
timed "closed loop, no bodies" --closed-loop --out "$out/closed"
timed "open loop, --bodies ply" --bodies ply --out "$out/ply"
du -sh "$out/ply" | tee -a "$log"
[[ "${KEEP_BODIES:-0}" == 1 ]] || find "$out/ply" -name '*.body.ply' -delete

"$python" "$root/scripts/grade-figures.py" "$out/open/grade.csv" "$out/closed/grade.csv" "$root/docs/images" \
  | tee "$out/figures.md"
# The size run: EU 34..44 from ANSUR's bust classes, graded in the Studio.
"$python" "$root/scripts/size-chart-from-ansur.py" "$table" "$out/size-chart.csv"
studio="$build/bin/shapefactor-studio"
if [[ -x "$studio" ]]; then
  run_studio() {  # under Xvfb when there is no display
    if [[ -n "${DISPLAY:-}" ]]; then "$studio" "$@"
    else QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1920x1080x24" "$studio" "$@"; fi
  }
  run_studio --model "$out/model.ply" --size-chart "$out/size-chart.csv" --window 1600x1000 \
    --screenshot "$root/docs/images/studio-sizerun.png" --figure "$root/docs/images/sizerun.png" --quit
  run_studio --model "$out/model.ply" --size-chart "$out/size-chart.csv" --camera side \
    --figure "$out/sizerun-side.png" --quit
  cp "$out/sizerun-side_lineup.png" "$root/docs/images/sizerun_lineup_side.png"
  "$cli" grade "$out/model.ply" --table "$out/size-chart.csv" --out "$out/size-chart" --force > /dev/null 2>&1
  "$cli" grade "$out/model.ply" --table "$out/size-chart.csv" --out "$out/size-chart-closed" --closed-loop --force \
    > /dev/null 2>&1
  echo "size chart: $out/size-chart.csv, graded in $out/size-chart/grade.csv (closed loop: $out/size-chart-closed)"
else
  echo "no $studio: the size-run figures are not redrawn" >&2
fi
echo "wrote $root/docs/images/grading-*.png, sizerun*.png, studio-sizerun.png, $out/figures.md and $log"
