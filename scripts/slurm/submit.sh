#!/usr/bin/env bash
# Runs a sweep on a Slurm cluster: a job array with one task per shard, then a merge job that
# starts when every shard succeeded (--dependency=afterok).
#
#   scripts/slurm/submit.sh SCENARIO OUT_DIR SHARDS [hrisim run options, e.g. --trials 100 --set k=v]
#
# Environment:
#   HRISIM              hrisim binary visible from the compute nodes (default: build/hrisim of
#                       this checkout if it exists, else `hrisim` on PATH)
#   HRISIM_SBATCH_ARGS  extra sbatch options for both jobs, e.g. "--partition=cpu --time=2:00:00"
#   HRISIM_CPUS         CPUs (and hrisim --jobs) per shard task (default 1)
# Prints the two job ids ("array <id>", "merge <id>"). Results: OUT_DIR/trials.csv, summary.csv,
# manifest.yaml; per shard OUT_DIR/shard-I/; logs in OUT_DIR/logs/.
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,15p' "$0" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
scenario=$(realpath "$1")
out=$(realpath -m "$2")
shards=$3
shift 3
run_options=("$@")
case $shards in '' | *[!0-9]* | 0) echo "submit.sh: SHARDS must be a positive integer, got '$shards'" >&2; exit 2 ;; esac
if [ -z "${HRISIM:-}" ]; then
  if [ -x "$here/../../build/hrisim" ]; then HRISIM=$(realpath "$here/../../build/hrisim"); else HRISIM=$(command -v hrisim); fi
fi
export HRISIM
# Bad input fails here, not in N array tasks: validate with the options that change the sweep.
check=()
while [ $# -gt 0 ]; do
  case $1 in
    --set | --trials | --seed) check+=("$1" "${2:-}"); shift ;;
    --set=* | --trials=* | --seed=*) check+=("$1") ;;
  esac
  shift
done
"$HRISIM" validate "$scenario" "${check[@]}" >/dev/null
mkdir -p "$out/logs"
read -r -a extra <<<"${HRISIM_SBATCH_ARGS:-}"
cpus=${HRISIM_CPUS:-1}
array=$(sbatch --parsable --array="0-$((shards - 1))" --cpus-per-task="$cpus" --output="$out/logs/shard-%a.out" \
  "${extra[@]}" "$here/hrisim-array.sbatch" "$scenario" "$out" "$shards" "${run_options[@]}")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes --output="$out/logs/merge.out" \
  "${extra[@]}" "$here/hrisim-merge.sbatch" "$out" "$shards")
merge=${merge%%;*}
echo "array $array"
echo "merge $merge"
