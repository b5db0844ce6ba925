#!/usr/bin/env bash
# Where `shapefactor process` of the dense scan spends its CPU time, per step:
# perf samples (all threads, user and kernel) attributed to the innermost
# ShapeFactor library on their call stack (libsf_clean.so -> clean, ...);
# samples with none are start-up (loading libraries and plugins) or the CLI
# (reading arguments, writing the outputs). Also the main thread's CPU: it
# runs every serial part, so on free cores the wall is about that long (the
# figure a loaded machine moves least). Needs perf (Debian: linux-perf).
# Usage: scripts/profile-process.sh [runs] [build dir]   (docs/performance.md)
set -euo pipefail
cd "$(dirname "$0")/.."
DEFAULT_RUNS=5
source scripts/dense-scan-runs.sh
for ((i = 1; i <= runs; i++)); do
  perf record -q --call-graph dwarf,16384 -F 2000 -o "$out/perf.$i" \
    "$build/bin/shapefactor" process "$scan" --out "$out" --force >/dev/null 2>&1
  perf script -i "$out/perf.$i" -F comm,tid,ip,sym,dso 2>/dev/null > "$out/script.$i"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
python3 - "$out"/script.* <<'PY'
import re, statistics, sys
per_run, main_run = [], []
for path in sys.argv[1:]:
    counts, stack = {}, []
    main_tid, main_samples = None, 0
    def flush():
        if not stack: return
        where = "start-up / CLI"
        for dso in stack:  # innermost first
            m = re.search(r"libsf_(\w+)\.so", dso)
            if m:
                where = m.group(1); break
            if "ld-linux" in dso and where == "start-up / CLI":
                where = "start-up / CLI"; break
        counts[where] = counts.get(where, 0) + 1
    for line in open(path, errors="replace"):
        if not line.strip():
            flush(); stack = []; continue
        if line.startswith((" ", "\t")):
            m = re.search(r"\(([^)]*)\)\s*$", line)
            stack.append(m.group(1) if m else "")
        else:
            flush(); stack = []
            tid = line.split()[1] if len(line.split()) > 1 else ""
            main_tid = main_tid or tid
            main_samples += tid == main_tid
    flush()
    per_run.append(counts)
    main_run.append(main_samples)
steps = sorted({k for r in per_run for k in r}, key=lambda k: -statistics.median(r.get(k, 0) for r in per_run))
total = statistics.median(sum(r.values()) for r in per_run)
print(f"median CPU per run: {total / 2000 * 1000:.0f} ms (2000 samples/s, all threads)")
print(f"  of it the main thread: {statistics.median(main_run) / 2000 * 1000:.0f} ms")
for k in steps:
    ms = statistics.median(r.get(k, 0) for r in per_run) / 2000 * 1000
    print(f"  {k:16s} {ms:6.0f} ms")
PY
