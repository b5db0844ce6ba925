#!/bin/bash
# The last step of the split fit (docs/scale.md): every shard of the array
# -> one model, the one a single fit over all the bodies gives. submit.sh runs
# it after the whole array succeeded (--dependency=afterok). Passes SF_OUT and
# SF_TASKS (the number of shards expected).
#SBATCH --job-name=sf-merge
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=01:00:00
#SBATCH --output=%x-%j.log
set -euo pipefail
: "${SF_OUT:?}" "${SF_TASKS:?}"
shapefactor=${SF_SHAPEFACTOR:-shapefactor}
shopt -s nullglob
shards=("$SF_OUT"/shards/shard-*.acc)
if [ ${#shards[@]} -ne "$SF_TASKS" ]; then
  echo "expected $SF_TASKS shards in $SF_OUT/shards, found ${#shards[@]}" >&2
  exit 3
fi
"$shapefactor" fit --merge "${shards[@]}" --out "$SF_OUT/model.ply"
