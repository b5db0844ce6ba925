#!/bin/bash
# One task of the split fit (docs/scale.md): scans [task * PER_TASK, +PER_TASK)
# of the list -> `shapefactor process` -> `shapefactor fit --partial`.
# Submitted by submit.sh as an array (--array=0-(tasks-1)); it passes
#   SF_LIST      file with one scan path per line
#   SF_OUT       shared folder: bodies/, shards/, logs/ (on a file system every node sees)
#   SF_SIZES     e.g. bust,waist,hip,stature
#   SF_PER_TASK  scans per task
#   SF_FIT_ARGS  extra fit options, the same for every task (e.g. "--mode joint")
#SBATCH --job-name=sf-shard
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=02:00:00
#SBATCH --output=%x-%A_%a.log
set -euo pipefail
: "${SF_LIST:?}" "${SF_OUT:?}" "${SF_SIZES:?}" "${SF_PER_TASK:?}"
shapefactor=${SF_SHAPEFACTOR:-shapefactor}
task=${SLURM_ARRAY_TASK_ID:?run as an array job (submit.sh)}
first=$((task * SF_PER_TASK + 1))
last=$((first + SF_PER_TASK - 1))
mapfile -t scans < <(sed -n "${first},${last}p" "$SF_LIST")
[ ${#scans[@]} -gt 0 ] || { echo "task $task: no scans (lines $first-$last)"; exit 0; }
mkdir -p "$SF_OUT/bodies" "$SF_OUT/shards"

# Scans already processed are skipped, so a task can simply be resubmitted.
"$shapefactor" process "${scans[@]}" --out "$SF_OUT/bodies" --jobs "${SLURM_CPUS_PER_TASK:-2}"

bodies=()
for scan in "${scans[@]}"; do
  stem=$(basename "$scan")
  bodies+=("$SF_OUT/bodies/${stem%.*}.body.ply")
done
# shellcheck disable=SC2086  # SF_FIT_ARGS is a list of options
"$shapefactor" fit "${bodies[@]}" --sizes "$SF_SIZES" ${SF_FIT_ARGS:-} \
  --partial "$SF_OUT/shards/shard-$(printf %05d "$task").acc"
