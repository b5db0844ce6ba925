#!/usr/bin/env bash
# Times commands as whole processes with /usr/bin/time: one warm-up run of
# each, then RUNS runs, A and B in turn (A B A B ...), and prints the medians
# of wall and CPU seconds and peak memory and, with B, the median of the
# pairwise ratios A/B (a ratio holds while the machine's speed drifts).
# Quote medians with the load average (printed): the machine may be shared.
# Usage: scripts/bench-ab.sh RUNS 'COMMAND A' ['COMMAND B']
#   e.g. scripts/bench-ab.sh 10 \
#     'build/release/bin/shapefactor process ../shared/data/bench/dense.scan.ply --out /tmp/a --force' \
#     '/other/tree/build/release/bin/shapefactor process ../shared/data/bench/dense.scan.ply --out /tmp/b --force'
set -euo pipefail
[[ $# -ge 2 ]] || { sed -n '2,10p' "$0"; exit 2; }
runs=$1 a=$2 b=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
once() {  # once NAME COMMAND: appends "wall cpu peak_kb" to $tmp/NAME
  /usr/bin/time -f "%e %U %S %M" -o "$tmp/t" bash -c "exec $2" >/dev/null 2>&1 ||
    { echo "bench-ab: '$2' failed" >&2; exit 1; }
  awk '{printf "%s %.3f %s\n", $1, $2 + $3, $4}' "$tmp/t" >> "$tmp/$1"
}
once warm "$a"
[[ -n $b ]] && once warm "$b"
for ((i = 0; i < runs; ++i)); do
  once A "$a"
  [[ -n $b ]] && once B "$b"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores, $runs runs each"
python3 - "$tmp" "$b" <<'PY'
import statistics as st, sys, os
tmp, b = sys.argv[1], sys.argv[2]
def rows(name):
    return [tuple(map(float, l.split())) for l in open(os.path.join(tmp, name))]
A = rows("A")
B = rows("B") if b else []
def line(label, rs):
    return f"{label}: wall {st.median(r[0] for r in rs):.3f} s, cpu {st.median(r[1] for r in rs):.3f} s, peak {st.median(r[2] for r in rs) / 1024:.1f} MB"
print(line("A", A))
if B:
    print(line("B", B))
    print(f"A/B: wall x{st.median(x[0] / y[0] for x, y in zip(A, B)):.3f}, cpu x{st.median(x[1] / y[1] for x, y in zip(A, B)):.3f}")
PY
