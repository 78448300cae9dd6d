#!/usr/bin/env bash
#SBATCH --job-name=autoland-campaign-merge
#SBATCH --output=autoland-campaign-merge-%j.log
# After every shard task: join the shards' records into campaign.json, missions.csv and report.html in OUT.
# Usage: sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/campaign-merge.sbatch OUT
set -euo pipefail
bin=${AUTOLAND_BIN:-autoland}
exec "$bin" campaign merge "${1:?OUT}"
