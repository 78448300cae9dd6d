#!/usr/bin/env bash
#SBATCH --job-name=autoland-eval-merge
#SBATCH --output=autoland-eval-merge-%j.log
# After every shard task: join the shards' records into metrics.json, metrics.csv, frames.csv, the sites
# and report.html in OUT.
# Usage: sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/eval-merge.sbatch OUT
set -euo pipefail
bin=${AUTOLAND_BIN:-autoland}
exec "$bin" eval merge "${1:?OUT}"
