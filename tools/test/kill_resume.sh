#!/usr/bin/env bash
# Kills at seeded random moments (the reliability issue, item 3):
#  - `autoland render` killed with SIGKILL at 20 random moments and resumed after each ends byte-identical to an
#    uninterrupted render;
#  - the same for a render in 2 shards (each killed at random moments) followed by `dataset merge`, itself killed
#    at random moments and run again;
#  - `detect` and `eval` killed at random moments never leave an output that looks complete without its data:
#    sites.json, metrics.json or report.html are either absent or whole; `plan`, `tune` and `train` likewise
#    (trajectory.json with its own waypoints.csv and plan.png, the params file, the model file). `mission` is
#    killed in cli.mission.kill (mission_cli.sh).
# The moments come from bash's RANDOM, seeded with 2026, 2027 and 2028 in the three parts, which ctest runs as three
# tests side by side: render (the render's kills), shards (the shards' and the merge's) and outputs (detect, eval,
# plan, tune, train); each renders the uninterrupted dataset it compares with or works on.
# Usage: kill_resume.sh AUTOLAND WORKDIR render|shards|outputs
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
part=${3:-}
case $part in
  render) RANDOM=2026 ;;
  shards) RANDOM=2027 ;;
  outputs) RANDOM=2028 ;;
  *) echo "usage: kill_resume.sh AUTOLAND WORKDIR render|shards|outputs" >&2; exit 2 ;;
esac

"$bin" scene generate --preset city-block --size 40 --seed 3 --out "$work/scene" >/dev/null || fail "scene"
# 3 positions (24 frames; 48 before the suite had to fit CI's time): the moments scale with the uninterrupted
# render, so the kills land mid-run the same way.
positions=3
# The kills: 20 of the render, 8 rounds of the two shards, 5 of the merge, 6 of each other command. Under the
# sanitizers (AUTOLAND_SANITIZED, the asan preset) 5, 2, 2 and 2: a SIGKILLed process reports nothing to a sanitizer,
# so what runs under them here is the resumes' code and the outputs' checks, which a few kills reach as well.
kills=20 shard_rounds=8 merge_kills=5 each=6
if [[ -n ${AUTOLAND_SANITIZED:-} ]]; then
  kills=5 shard_rounds=2 merge_kills=2 each=2
  echo "note: under the sanitizers $kills render kills, $shard_rounds shard rounds, $merge_kills merge kills, $each of each other command"
fi
render=("$bin" render --scene "$work/scene" --positions $positions --scene-id s --stereo none)
start=$(date +%s%N)
"${render[@]}" --out "$work/whole" >/dev/null || fail "the uninterrupted render"
whole_ms=$((($(date +%s%N) - start) / 1000000))
pass "uninterrupted render: $(wc -l <"$work/whole/s/frames.jsonl") frames in $whole_ms ms"

# kill_at MS COMMAND...: runs the command, SIGKILLs it after MS ms unless it ended; prints "killed" or "finished".
kill_at() {
  local ms=$1
  shift
  "$@" >/dev/null 2>&1 &
  local pid=$!
  sleep "$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))"
  if kill -9 "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null
    echo killed
  else
    wait "$pid" 2>/dev/null
    echo finished
  fi
}

# The moments: uniform in [100 ms, 100 ms + a twelfth of the whole render], so that most kills land mid-run.
moment() { echo $((100 + RANDOM % (whole_ms / 12 + 1))); }

if [[ $part == render ]]; then
killed=0
for i in $(seq $kills); do
  [[ $(kill_at "$(moment)" "${render[@]}" --out "$work/killed") == killed ]] && killed=$((killed + 1))
done
"${render[@]}" --out "$work/killed" >/dev/null || fail "the last resume"
if diff -r "$work/whole" "$work/killed" >/dev/null; then
  pass "render killed $killed times of $kills at random moments and resumed: byte-identical to the uninterrupted render"
else
  fail "render killed and resumed differs"
  diff -rq "$work/whole" "$work/killed" | head
fi
[[ $killed -ge $((kills / 2)) ]] || fail "only $killed of the $kills kills landed before the render finished"

fi

if [[ $part == shards ]]; then
# Two shards, each killed at random moments, then merged; the merge killed at random moments too.
killed=0
for i in $(seq $shard_rounds); do
  for k in 1 2; do
    [[ $(kill_at "$(moment)" "${render[@]}" --shard "$k/2" --out "$work/sharded") == killed ]] && killed=$((killed + 1))
  done
done
for k in 1 2; do "${render[@]}" --shard "$k/2" --out "$work/sharded" >/dev/null || fail "shard $k/2"; done
for i in $(seq $merge_kills); do kill_at $((RANDOM % 40)) "$bin" dataset merge "$work/sharded" >/dev/null; done
"$bin" dataset merge "$work/sharded" >/dev/null || fail "dataset merge"
if diff -r "$work/whole" "$work/sharded" >/dev/null; then
  pass "2 shards killed $killed times of $((2 * shard_rounds)), resumed, merged (the merge killed $merge_kills times): byte-identical"
else
  fail "sharded render differs"
  diff -rq "$work/whole" "$work/sharded" | head
fi

fi

if [[ $part == outputs ]]; then
# detect and eval: an output that exists is whole.
whole_json() { python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); sys.exit(0 if sys.argv[2] in d else 1)' "$1" "$2"; }
bad=0
for i in $(seq $each); do
  kill_at $((RANDOM % 3000)) "$bin" detect --dataset "$work/whole" --out "$work/det" >/dev/null
  f=$work/det/s/sites.json
  [[ ! -e $f ]] || whole_json "$f" clusters || { bad=$((bad + 1)); fail "a killed detect left a torn sites.json"; }
done
[[ $bad -eq 0 ]] && pass "detect killed $each times: sites.json absent or whole each time"
bad=0
for i in $(seq $each); do
  kill_at $((RANDOM % 8000)) "$bin" eval --dataset "$work/whole" --methods mittal --resamples 50 --examples 0 --out "$work/ev" >/dev/null
  f=$work/ev/metrics.json
  [[ ! -e $f ]] || whole_json "$f" methods || { bad=$((bad + 1)); fail "a killed eval left a torn metrics.json"; }
  if [[ -e $work/ev/report.html ]] && ! grep -q '</html>' "$work/ev/report.html"; then
    bad=$((bad + 1))
    fail "a killed eval left a torn report.html"
  fi
done
[[ $bad -eq 0 ]] && pass "eval killed $each times: metrics.json and report.html absent or whole each time"

# plan: the directory holds an earlier run's plan (another site); each killed run leaves either no trajectory.json
# or one whose waypoints are those of waypoints.csv beside it (never an old trajectory beside new waypoints).
"$bin" detect --dataset "$work/whole" --out "$work/det" >/dev/null || fail "detect"
"$bin" plan --dataset "$work/whole" --site 2,3,0 --out "$work/plan" >/dev/null || fail "the first plan"
plan_whole() {
  python3 - "$1" <<'PY'
import csv, json, sys
d = json.load(open(sys.argv[1] + '/trajectory.json'))
assert d['segments'] and d['states_100hz'], 'no segments or states'
rows = [[float(r['x_m']), float(r['y_m']), float(r['z_m'])] for r in csv.DictReader(open(sys.argv[1] + '/waypoints.csv'))]
assert len(rows) == len(d['waypoints']) and all(abs(a - b) < 1e-3 for r, w in zip(rows, d['waypoints']) for a, b in zip(r, w)), \
    'waypoints.csv is not the trajectory\'s'
assert open(sys.argv[1] + '/plan.png', 'rb').read()[-8:-4] == b'IEND', 'plan.png is cut short'
PY
}
bad=0
for i in $(seq $each); do
  kill_at $((RANDOM % 4000)) "$bin" plan --dataset "$work/whole" --from-sites "$work/det/s/sites.json" --out "$work/plan" >/dev/null
  [[ ! -e $work/plan/trajectory.json ]] || plan_whole "$work/plan" || { bad=$((bad + 1)); fail "a killed plan left a trajectory without its data"; }
done
[[ $bad -eq 0 ]] && pass "plan killed $each times: trajectory.json absent or whole, with its own waypoints.csv and plan.png"

# tune and train: the params file and the model file are absent or whole.
bad=0
for i in $(seq $each); do
  kill_at $((RANDOM % 4000)) "$bin" tune --dataset "$work/whole" --method park --out "$work/params.json" >/dev/null
  [[ ! -e $work/params.json ]] || whole_json "$work/params.json" params || { bad=$((bad + 1)); fail "a killed tune left a torn params file"; }
  kill_at $((RANDOM % 3000)) "$bin" train hinzmann --dataset "$work/whole" --out "$work/model.yml" >/dev/null
  if [[ -e $work/model.yml ]] && ! "$bin" detect --method hinzmann --model "$work/model.yml" --dataset "$work/whole" --max-frames 1 \
    --out "$work/det_model" >/dev/null 2>&1; then
    bad=$((bad + 1))
    fail "a killed train left a model file that does not load"
  fi
done
[[ $bad -eq 0 ]] && pass "tune and train killed $each times each: the params file and the model absent or whole"
fi
finish
