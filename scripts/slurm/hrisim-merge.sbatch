#!/usr/bin/env bash
# The dependent merge job: OUT/shard-0 ... OUT/shard-(N-1) → OUT/trials.csv, summary.csv,
# manifest.yaml (byte-identical trials.csv and summary.csv to a single run's).
#   sbatch --dependency=afterok:<array job id> hrisim-merge.sbatch OUT N
#SBATCH --job-name=hrisim-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
out=$1 shards=$2
hrisim=${HRISIM:-hrisim}
dirs=()
for ((i = 0; i < shards; i++)); do dirs+=("$out/shard-$i"); done
exec "$hrisim" merge "${dirs[@]}" --out "$out"
