#!/usr/bin/env bash
#SBATCH --job-name=autoland-eval
#SBATCH --cpus-per-task=2
#SBATCH --output=autoland-eval-%A_%a.log
# One shard of an evaluation per array task: task i of an N-task array evaluates shard i+1/N into
# OUT/shards/shard-(i+1)-of-N (its own directory; the shards share OUT/truth-cache, where the first to
# need a scene's ground truth computes it under a lock and the others read it). A re-run task resumes.
# Usage: sbatch --array=0-$((N-1)) scripts/slurm/eval-array.sbatch DATASET OUT [autoland eval options]
# AUTOLAND_BIN names the program (default: autoland on PATH).
set -euo pipefail
if [[ $# -lt 2 || -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  echo "eval-array.sbatch: submit as an array job: sbatch --array=0-(N-1) $0 DATASET OUT [options]" >&2
  exit 2
fi
bin=${AUTOLAND_BIN:-autoland}
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
n=${SLURM_ARRAY_TASK_COUNT:?}
exec "$bin" eval --dataset "$1" --out "$2" --shard "$k/$n" "${@:3}"
