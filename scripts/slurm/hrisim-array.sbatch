#!/usr/bin/env bash
# One array task = one shard of a sweep: `hrisim run SCENARIO --shard $SLURM_ARRAY_TASK_ID/N
# --out OUT/shard-$SLURM_ARRAY_TASK_ID`. Submitted by submit.sh:
#   sbatch --array=0-$((N-1)) hrisim-array.sbatch SCENARIO OUT N [hrisim run options...]
# A requeued task resumes its shard. Trials that end in outcome "error" are results, not a
# failed task: the task fails only when the shard did not complete.
#SBATCH --job-name=hrisim-shard
#SBATCH --cpus-per-task=1
set -euo pipefail
scenario=$1 out=$2 shards=$3
shift 3
id=${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-$((shards - 1)) ...}
hrisim=${HRISIM:-hrisim}
dir="$out/shard-$id"
resume=()
[ -f "$dir/manifest.yaml" ] && resume=(--resume)
status=0
"$hrisim" run "$scenario" --shard "$id/$shards" --out "$dir" --jobs "${SLURM_CPUS_PER_TASK:-1}" "${resume[@]}" "$@" ||
  status=$?
if [ "$status" -eq 1 ] && grep -q '^complete: true' "$dir/manifest.yaml" 2>/dev/null; then
  status=0  # some trials ended in "error"; they are recorded in trials.csv
fi
exit "$status"
