#!/bin/bash
# Submits the split fit of a scan list to Slurm (docs/scale.md): an array of
# shard.sbatch tasks, then merge.sbatch once they all succeeded.
# Usage: scripts/slurm/submit.sh SCAN_LIST OUT_DIR SIZES [SCANS_PER_TASK] [FIT_ARGS]
#   e.g. scripts/slurm/submit.sh scans.txt /shared/sizing bust,waist,hip,stature 200
# Environment: SF_SHAPEFACTOR (path of the shapefactor binary), SF_MAX_PARALLEL
# (array tasks running at once, default 50), extra sbatch options in SF_SBATCH.
set -euo pipefail
[ $# -ge 3 ] || { sed -n 3,4p "$0"; exit 2; }
list=$(realpath "$1") out=$(realpath -m "$2") sizes=$3 per=${4:-200} fitArgs=${5:-}
here=$(dirname "$(realpath "$0")")
scans=$(grep -c . "$list")
tasks=$(( (scans + per - 1) / per ))
mkdir -p "$out"
export SF_LIST=$list SF_OUT=$out SF_SIZES=$sizes SF_PER_TASK=$per SF_FIT_ARGS=$fitArgs SF_TASKS=$tasks
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SF_SBATCH:-} --export=ALL --chdir="$out" \
  --array="0-$((tasks - 1))%${SF_MAX_PARALLEL:-50}" "$here/shard.sbatch")
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SF_SBATCH:-} --export=ALL --chdir="$out" \
  --dependency="afterok:$array" "$here/merge.sbatch")
echo "$scans scans in $tasks tasks of $per: array job $array, merge job $merge -> $out/model.ply"
