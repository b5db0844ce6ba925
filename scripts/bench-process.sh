#!/usr/bin/env bash
# Benchmark of the whole `shapefactor process` command on the dense scan
# (issue target: <= 1.5 s wall, <= 400 MB peak memory). Prints each run and the
# medians. Usage: scripts/bench-process.sh [runs] [build dir]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-7}
build=${2:-build/release}
scan=${SF_DENSE_SCAN:-../shared/data/bench/dense.scan.ply}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
walls=() rss=()
for ((i = 1; i <= runs; i++)); do
  /usr/bin/time -f "%e %M" -o "$out/time" "$build/bin/shapefactor" process "$scan" --out "$out" --force 2>/dev/null
  read -r wall kb < "$out/time"
  walls+=("$wall") rss+=("$kb")
  echo "run $i: ${wall} s wall, $((kb / 1024)) MB peak"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "median wall: $(median "${walls[@]}") s   median peak: $(( $(median "${rss[@]}") / 1024 )) MB"
python3 - "$out"/*.report.json <<'PY' 2>/dev/null || true
import json, sys
t = json.load(open(sys.argv[1]))["timings_ms"]
print("step times of the last run (ms): " + ", ".join(f"{k} {v:.0f}" for k, v in t.items()))
PY
