#!/usr/bin/env bash
#SBATCH --job-name=autoland-render
#SBATCH --cpus-per-task=2
#SBATCH --output=autoland-render-%A_%a.log
# One shard of a render per array task: task i of an N-task array renders shard i+1/N into the same
# dataset directory (every shard writes its own manifest, so tasks never write the same file).
# Usage: sbatch --array=0-$((N-1)) scripts/slurm/render-array.sbatch SCENE_DIR DATASET [autoland render options]
# AUTOLAND_BIN names the program (default: autoland on PATH).
set -euo pipefail
if [[ $# -lt 2 || -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  echo "render-array.sbatch: submit as an array job: sbatch --array=0-(N-1) $0 SCENE_DIR DATASET [options]" >&2
  exit 2
fi
bin=${AUTOLAND_BIN:-autoland}
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
n=${SLURM_ARRAY_TASK_COUNT:?}
exec "$bin" render --scene "$1" --out "$2" --shard "$k/$n" "${@:3}"
