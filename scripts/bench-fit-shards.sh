#!/bin/sh
# Memory and time of the split fit (docs/scale.md): N phantom bodies (default
# 10000) in K shards (default 10), each shard its own process as a Slurm array
# task would be, then one `shapefactor fit --merge`; the merged model is
# compared with the fit of all N bodies in one shard. Each process runs under
# /usr/bin/time -v; the table gives wall and CPU seconds and peak RSS. Also
# times `shapefactor fit --partial` on the 30 processed public bodies (the
# per-body cost of reading and measuring real body files).
# Usage: scripts/bench-fit-shards.sh [N] [K]   (build: bench_fit_shards shapefactor)
set -eu
cd "$(dirname "$0")/.."
n=${1:-10000}
k=${2:-10}
bin=build/release/bin
work=${SF_SHARD_WORK:-/tmp/sf-bench-shards}
bodies=${SF_BODIES_DIR:-/tmp/model-bodies}
mkdir -p "$work" "$bodies"
[ -f "$bodies/f030.scan.body.ply" ] ||
  "$bin/shapefactor" process ../shared/data/population/f0*.scan.ply --out "$bodies" >"$work/process.log" 2>&1

# timed LABEL COMMAND...: one table row from /usr/bin/time -v.
timed() {
  label=$1
  shift
  /usr/bin/time -v "$@" >"$work/out.txt" 2>"$work/time.txt"
  awk -v label="$label" -F': ' '
    /User time/ {user=$2} /System time/ {sys=$2} /Maximum resident/ {rss=$2}
    /Elapsed/ {n=split($2, t, ":"); wall=(n==3) ? t[1]*3600+t[2]*60+t[3] : t[1]*60+t[2]}
    END {printf "%-34s %8.2f %8.2f %9.0f\n", label, wall, user+sys, rss/1024}' "$work/time.txt"
}

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
printf "%-34s %8s %8s %9s\n" "process" "wall s" "cpu s" "RSS MB"
per=$(( (n + k - 1) / k ))
shards=""
i=0
while [ $i -lt "$k" ]; do
  first=$((i * per))
  count=$(( n - first < per ? n - first : per ))
  timed "shard $i ($count bodies)" "$bin/bench_fit_shards" write "$bodies" $first $count "$work/shard$i.acc"
  shards="$shards $work/shard$i.acc"
  i=$((i + 1))
done
echo "shard file: $(du -m "$work/shard0.acc" | cut -f1) MB each"
# shellcheck disable=SC2086  # $shards is the list of shard files
timed "merge of $k shards" "$bin/shapefactor" fit --merge $shards --out "$work/merged.ply"
timed "one shard of all $n bodies" "$bin/bench_fit_shards" write "$bodies" 0 "$n" "$work/all.acc"
timed "solve of the $n-body shard" "$bin/shapefactor" fit --merge "$work/all.acc" --out "$work/single.ply"
echo "merged vs single fit of $n bodies: $("$bin/bench_fit_shards" compare "$work/single.ply" "$work/merged.ply")"
timed "fit --partial, 30 real body files" "$bin/shapefactor" fit "$bodies"/f0*.scan.body.ply \
  --sizes bust,waist,hip,stature --partial "$work/real30.acc"
timed "fit --partial, 9 real body files" "$bin/shapefactor" fit "$bodies"/f00*.scan.body.ply \
  --sizes bust,waist,hip,stature --partial "$work/real10.acc"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
