#!/usr/bin/env bash
#SBATCH --job-name=autoland-campaign
#SBATCH --cpus-per-task=1
#SBATCH --output=autoland-campaign-%A_%a.log
# One shard of a mission campaign per array task: task i of an N-task array flies shard i+1/N (mission j of the grid
# when j mod N = i) into OUT/shards/shard-(i+1)-of-N, the missions' files in OUT/missions (each mission belongs to one
# shard) and the scenes in OUT/scenes (the first task to need one generates it). A re-run task resumes: it flies only
# what it has not recorded.
# Usage: sbatch --array=0-$((N-1)) scripts/slurm/campaign-array.sbatch OUT [autoland campaign options]
# AUTOLAND_BIN names the program (default: autoland on PATH).
set -euo pipefail
if [[ $# -lt 1 || -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  echo "campaign-array.sbatch: submit as an array job: sbatch --array=0-(N-1) $0 OUT [options]" >&2
  exit 2
fi
bin=${AUTOLAND_BIN:-autoland}
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
n=${SLURM_ARRAY_TASK_COUNT:?}
exec "$bin" campaign --out "$1" --shard "$k/$n" "${@:2}"
