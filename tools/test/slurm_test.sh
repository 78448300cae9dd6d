#!/usr/bin/env bash
# On a single-node Slurm cluster: a small dataset rendered as a 4-task array, merged and verified, must be
# identical (files and hashes) to the same dataset rendered in one process; and its evaluation as a 4-task
# array with the merge after it must give the one-process metrics.json (run times aside) and sites; a campaign of two
# missions as a 2-task array must give the one-process campaign.json. Every
# daemon started here is stopped again, also on failure. Usage: slurm_test.sh AUTOLAND WORKDIR REPO
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$2
repo=$3
rm -rf "$work"
mkdir -p "$work"
# The cluster's directory is deeper than a Unix socket's path may be long (108 bytes), as under a clone in a deep
# folder: the cluster must start all the same (local-cluster.sh keeps slurmd's sockets in a short directory).
cluster=$work/cluster/a-folder-as-deep-as-a-clone-in-a-long-home-directory-of-some-user-may-be
trap '"$repo/scripts/slurm/local-cluster.sh" stop "$cluster"' EXIT
# shellcheck source=lib.sh
source "$repo/tools/test/lib.sh"

"$bin" scene generate --preset city-block --size 40 --seed 5 --out "$work/scene" >/dev/null || fail "scene"
"$bin" render --scene "$work/scene" --out "$work/one" --positions 2 --scene-id s >/dev/null || fail "one-process render"

env_line=$("$repo/scripts/slurm/local-cluster.sh" start "$cluster") || { fail "cluster start"; echo "0 passed, 1 failed"; exit 1; }
eval "$env_line"
pass "single-node cluster up in a directory of ${#cluster} bytes ($SLURM_CONF)"
((${#cluster} > 108)) || fail "the cluster's directory ($cluster) is not deeper than a socket's path may be"
export AUTOLAND_BIN=$bin
cd "$work"
ids=$("$repo/scripts/slurm/submit.sh" 4 "$work/scene" "$work/array" --positions 2 --scene-id s) || fail "sbatch"
state() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' '; }
# wait_jobs IDS SECONDS: the array and merge job ids that a submit script printed; waits until both have
# left the queue (or SECONDS pass) and sets $array, $merge and their states $s_array, $s_merge.
wait_jobs() {
  array=${1% *}
  merge=${1#* }
  for _ in $(seq 1 $(($2 * 5))); do
    [[ -z $(squeue -h -j "$array,$merge" 2>/dev/null) ]] && break
    sleep 0.2
  done
  s_array=$(state "$array")
  s_merge=$(state "$merge")
}
wait_jobs "$ids" 120
[[ $s_array == "JobState=COMPLETED " ]] && pass "array job $array: 4 tasks completed" || fail "array job: $s_array"
[[ $s_merge == "JobState=COMPLETED " ]] && pass "merge-and-verify job $merge completed" || { fail "merge job: $s_merge"; cat "$work"/autoland-merge-*.log; }
"$bin" dataset verify "$work/array" >/dev/null && pass "verify of the array's dataset" || fail "verify of the array's dataset"
if diff -r "$work/one" "$work/array" >/dev/null; then pass "array dataset identical to the one-process dataset"; else
  fail "datasets differ"; diff -rq "$work/one" "$work/array" | head; fi

# The evaluation of the one-process dataset, in one process and as a 4-task array.
methods=mittal,park,forster
"$bin" eval --dataset "$work/one" --methods $methods --resamples 100 --out "$work/eval-one" >/dev/null 2>&1 || fail "one-process eval"
ids=$("$repo/scripts/slurm/submit-eval.sh" 4 "$work/one" "$work/eval-array" --methods $methods --resamples 100) || fail "sbatch eval"
wait_jobs "$ids" 180
[[ $s_array == "JobState=COMPLETED " ]] && pass "eval array job $array: 4 shards completed" || { fail "eval array job: $s_array"; cat "$work"/autoland-eval-*.log; }
[[ $s_merge == "JobState=COMPLETED " ]] && pass "eval merge job $merge completed" || { fail "eval merge job: $s_merge"; cat "$work"/autoland-eval-merge-*.log; }
[[ $(ls -d "$work/eval-array/shards/shard-"*-of-4 | wc -l) -eq 4 ]] || fail "the array did not write 4 shards"
strip='del(.results[].runtime)'
if [[ -s $work/eval-array/metrics.json && $(jq -S "$strip" "$work/eval-one/metrics.json") == "$(jq -S "$strip" "$work/eval-array/metrics.json")" ]]; then
  pass "merged metrics.json of the array equals the one-process one"
else
  fail "the array's metrics.json differs from the one-process one"
fi
diff -r "$work/eval-one/sites" "$work/eval-array/sites" >/dev/null && pass "the array's sites equal the one-process ones" || fail "sites differ"

# A campaign of two short missions, in one process and as a 2-task array with the merge after it.
grid=(--presets rubble-field --seeds 7-8 --depth truth --duration-s 8 --altitude-m 15 --methods mittal --confirm-looks 1)
"$bin" campaign "${grid[@]}" --out "$work/campaign-one" >/dev/null 2>&1 || fail "one-process campaign"
ids=$("$repo/scripts/slurm/submit-campaign.sh" 2 "$work/campaign-array" "${grid[@]}") || fail "sbatch campaign"
wait_jobs "$ids" 300
[[ $s_array == "JobState=COMPLETED " ]] && pass "campaign array job $array: 2 shards completed" || { fail "campaign array job: $s_array"; cat "$work"/autoland-campaign-*.log; }
[[ $s_merge == "JobState=COMPLETED " ]] && pass "campaign merge job $merge completed" || { fail "campaign merge job: $s_merge"; cat "$work"/autoland-campaign-merge-*.log; }
if [[ -s $work/campaign-array/campaign.json ]] && diff <(jq -S . "$work/campaign-one/campaign.json") <(jq -S . "$work/campaign-array/campaign.json") >/dev/null; then
  pass "the array's campaign.json equals the one-process one"
else
  fail "the array's campaign.json differs from the one-process one"
fi
finish
