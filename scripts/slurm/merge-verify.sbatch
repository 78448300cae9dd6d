#!/usr/bin/env bash
#SBATCH --job-name=autoland-merge
#SBATCH --output=autoland-merge-%j.log
# After every shard task: join the shard manifests into frames.jsonl and poses.txt, then verify every file.
# Usage: sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge-verify.sbatch DATASET
set -euo pipefail
bin=${AUTOLAND_BIN:-autoland}
exec "$bin" dataset merge "${1:?DATASET}"
