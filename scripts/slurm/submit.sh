#!/usr/bin/env bash
# Submits a sharded render as a Slurm array of N tasks and the merge-and-verify step after it.
# Usage: scripts/slurm/submit.sh N SCENE_DIR DATASET [autoland render options]
# Prints the array job id and the merge job id.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
n=${1:?N}
scene=${2:?SCENE_DIR}
out=${3:?DATASET}
shift 3
[[ $n =~ ^[0-9]+$ && $n -ge 1 ]] || { echo "submit.sh: N must be a positive integer" >&2; exit 2; }
array=$(sbatch --parsable --export=ALL --array=0-$((n - 1)) "$here/render-array.sbatch" "$scene" "$out" "$@")
merge=$(sbatch --parsable --export=ALL --dependency=afterok:"$array" "$here/merge-verify.sbatch" "$out")
echo "$array $merge"
