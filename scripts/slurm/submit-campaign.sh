#!/usr/bin/env bash
# Submits a mission campaign as a Slurm array of N tasks and the merge after it (afterok: the merge runs only when
# every shard succeeded; re-submitting resumes the shards that did not finish).
# Usage: scripts/slurm/submit-campaign.sh N OUT [autoland campaign options]
# Prints the array job id and the merge job id.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
n=${1:?N}
out=${2:?OUT}
shift 2
[[ $n =~ ^[0-9]+$ && $n -ge 1 ]] || { echo "submit-campaign.sh: N must be a positive integer" >&2; exit 2; }
array=$(sbatch --parsable --export=ALL --array=0-$((n - 1)) "$here/campaign-array.sbatch" "$out" "$@")
merge=$(sbatch --parsable --export=ALL --dependency=afterok:"$array" "$here/campaign-merge.sbatch" "$out")
echo "$array $merge"
