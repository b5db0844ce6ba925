#!/usr/bin/env bash
# Benchmark of the whole `shapefactor process` command on the dense scan
# (issue target: <= 1.5 s wall, <= 400 MB peak memory). Prints each run and the
# medians, per step too (the reports' timings_ms), with the load average: the
# machine is shared, so compare medians of many runs taken at similar load.
# Usage: scripts/bench-process.sh [runs] [build dir]
set -euo pipefail
cd "$(dirname "$0")/.."
DEFAULT_RUNS=7
source scripts/dense-scan-runs.sh
walls=() rss=()
for ((i = 1; i <= runs; i++)); do
  /usr/bin/time -f "%e %M" -o "$out/time" "$build/bin/shapefactor" process "$scan" --out "$out" --force 2>/dev/null
  read -r wall kb < "$out/time"
  cp "$out"/*.report.json "$out/run$i.json.saved"
  walls+=("$wall") rss+=("$kb")
  echo "run $i: ${wall} s wall, $((kb / 1024)) MB peak"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "median wall: $(median "${walls[@]}") s   median peak: $(( $(median "${rss[@]}") / 1024 )) MB"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
python3 - "$out"/run*.json.saved <<'PY' 2>/dev/null || true
import json, statistics, sys
runs = [json.load(open(p))["timings_ms"] for p in sys.argv[1:]]
print("median step times (ms): " + ", ".join(
    f"{k} {statistics.median(r[k] for r in runs):.0f}" for k in runs[0]))
PY
