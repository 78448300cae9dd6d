#!/usr/bin/env bash
# Submits a sharded evaluation as a Slurm array of N tasks and the merge after it (afterok: the merge runs
# only when every shard succeeded; re-submitting resumes the shards that did not finish).
# Usage: scripts/slurm/submit-eval.sh N DATASET OUT [autoland eval options]
# Prints the array job id and the merge job id.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
n=${1:?N}
dataset=${2:?DATASET}
out=${3:?OUT}
shift 3
[[ $n =~ ^[0-9]+$ && $n -ge 1 ]] || { echo "submit-eval.sh: N must be a positive integer" >&2; exit 2; }
array=$(sbatch --parsable --export=ALL --array=0-$((n - 1)) "$here/eval-array.sbatch" "$dataset" "$out" "$@")
merge=$(sbatch --parsable --export=ALL --dependency=afterok:"$array" "$here/eval-merge.sbatch" "$out")
echo "$array $merge"
