#!/usr/bin/env bash
# Each subcommand once on the smallest input that runs it end to end: a 30 m scene, one camera position, one frame
# per detector, a 4 s mission. Every command must exit 0 and write what it promises. This is what the asan preset runs
# of the command line (label sanitize): the other CLI tests fly the same code on larger inputs, with the checks of
# what comes out; here a sanitizer sees each command's whole path once. `ros play` and `dataset import-bag` need a
# ROS master: ros_cli.sh runs them.
# Usage: smoke_cli.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

# ok NAME FILE COMMAND...: the command exits 0 and FILE exists and is not empty.
ok() {
  local name=$1 file=$2
  shift 2
  if "$@" >"$work/out.txt" 2>"$work/err.txt" && [[ -s $file ]]; then
    pass "$name"
  else
    fail "$name: $(tail -n 3 "$work/err.txt")"
  fi
}
has() { "$bin" "$@" --help >/dev/null 2>&1; }
# The baselines where they are built (AUTOLAND_BUILD_BASELINES: train hinzmann is their subcommand).
baselines=
has train hinzmann && baselines=1

ok "--version" "$work/out.txt" "$bin" --version
"$bin" --version >"$work/version.txt"
ok "dataset analytic" "$work/analytic/dataset.json" "$bin" dataset analytic --world flat-roof --out "$work/analytic"
ok "detect on the analytic frames" "$work/det-analytic/analytic-flat-roof/sites.json" \
  "$bin" detect --dataset "$work/analytic" --max-frames 2 --out "$work/det-analytic"
if has plan; then
  ok "plan to the roof" "$work/plan/trajectory.json" "$bin" plan --dataset "$work/analytic" --site 0,0,6 --start -8,0,15 --out "$work/plan"
fi
if has scene generate; then
  ok "scene generate" "$work/scene/scene.json" "$bin" scene generate --preset rubble-field --size 30 --seed 3 --out "$work/scene"
  ok "scene preview" "$work/preview.png" "$bin" scene preview "$work/scene" --out "$work/preview.png"
  echo '{"rules": [{"pattern": ".*", "class": "Other"}]}' >"$work/classes.json"
  ok "scene import (the scene's own PLY)" "$work/imported/scene.json" \
    "$bin" scene import "$work/scene/scene.ply" --classes "$work/classes.json" --out "$work/imported"
  ok "render, stereo (1 position)" "$work/data/s/frames.jsonl" \
    "$bin" render --scene "$work/scene" --out "$work/data" --sweep quick --positions 1 --scene-id s --stereo sgbm
  ok "render shard 1/2" "$work/sharded/dataset.json" \
    "$bin" render --scene "$work/scene" --out "$work/sharded" --sweep quick --positions 1 --scene-id s --stereo none --shard 1/2
  ok "render shard 2/2" "$work/sharded/dataset.json" \
    "$bin" render --scene "$work/scene" --out "$work/sharded" --sweep quick --positions 1 --scene-id s --stereo none --shard 2/2
  ok "dataset merge" "$work/sharded/s/frames.jsonl" "$bin" dataset merge "$work/sharded"
  ok "dataset verify" "$work/out.txt" "$bin" dataset verify "$work/data"
  ok "dataset stereo-error" "$work/stereo-error.json" "$bin" dataset stereo-error "$work/data" --json "$work/stereo-error.json"
  methods=mittal
  [[ -n $baselines ]] && methods="mittal park forster px4slp"
  for m in $methods; do
    ok "detect --method $m --depth stereo" "$work/det-$m/s/sites.json" \
      "$bin" detect --method "$m" --dataset "$work/data" --max-frames 1 --depth stereo --out "$work/det-$m"
  done
  if [[ -n $baselines ]]; then
    ok "train hinzmann" "$work/model.yml" "$bin" train hinzmann --dataset "$work/data" --out "$work/model.yml"
    ok "detect --method hinzmann" "$work/det-hinzmann/s/sites.json" \
      "$bin" detect --method hinzmann --model "$work/model.yml" --dataset "$work/data" --max-frames 1 --out "$work/det-hinzmann"
  fi
  if has eval; then
    ok "eval truth" "$work/truth/landability.png" "$bin" eval truth "$work/scene" --out "$work/truth"
    eval_methods=mittal
    [[ -n $baselines ]] && eval_methods=mittal,park
    ok "eval, one shard of 2" "$work/ev-sharded/shards/shard-1-of-2/shard.json" \
      "$bin" eval --dataset "$work/data" --methods $eval_methods --resamples 20 --shard 1/2 --out "$work/ev-sharded"
    ok "eval, the other shard" "$work/ev-sharded/shards/shard-2-of-2/shard.json" \
      "$bin" eval --dataset "$work/data" --methods $eval_methods --resamples 20 --shard 2/2 --out "$work/ev-sharded"
    ok "eval merge" "$work/ev-sharded/report.html" "$bin" eval merge "$work/ev-sharded"
    ok "eval regress --update (a new golden file)" "$work/golden.json" \
      "$bin" eval regress --golden "$work/golden.json" --sites "$work/det-mittal/s/sites.json" --update
    ok "eval regress" "$work/out.txt" "$bin" eval regress --golden "$work/golden.json" --sites "$work/det-mittal/s/sites.json"
    tune_method=mittal
    [[ -n $baselines ]] && tune_method=park
    ok "tune $tune_method" "$work/params.json" "$bin" tune --method $tune_method --dataset "$work/analytic" --out "$work/params.json"
  fi
  if has mission; then
    ok "mission (4 s, lawn-mower, no mesh)" "$work/mission/mission.json" \
      "$bin" mission --scene "$work/scene" --strategy lawnmower --duration-s 4 --no-mesh --out "$work/mission"
  fi
fi
finish
