#!/usr/bin/env bash
# The README's main job, the whole pipeline on a fresh machine: installs, builds, generates a city-block
# and a rubble-field scene, renders a quick sweep of each (Embree, with the stereo camera: SGBM depth and
# drifting pose estimates), trains hinzmann's texture forest on a third scene, runs all five detectors,
# evaluates them against the scenes' exact geometry on exact depth and on the stereo camera's depth, side
# by side, and prints where the report is. Each stage prints a progress line with the time since the start.
# Usage: scripts/demo.sh [OUT_DIR]   (default: out/demo)
#   DEMO_POSITIONS=N  camera positions per scene (default 6: 48 views per scene)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
positions=${DEMO_POSITIONS:-6}
start=$(date +%s)
stage() { printf '[demo %4ds] %s\n' "$(($(date +%s) - start))" "$*"; }

stage "1/8 installing Debian packages"
# The test command's packages too (ROS 1, Chromium, jq): the build then finds what scripts/test.sh's finds, and the
# test command after the demo runs on this build instead of reconfiguring and rebuilding it.
scripts/install-deps.sh --tests
stage "2/8 building (preset dev)"
scripts/build.sh dev
bin=build/dev/tools/autoland
rm -rf "$out"
stage "3/8 generating scenes: city-block and rubble-field (seed 1), and a training scene (city-block, seed 2)"
for preset in city-block rubble-field; do
  "$bin" scene generate --preset "$preset" --seed 1 --out "$out/scenes/$preset"
  "$bin" scene preview "$out/scenes/$preset" --out "$out/scenes/$preset/preview.png"
done
"$bin" scene generate --preset city-block --seed 2 --size 80 --out "$out/training/scene"
stage "4/8 rendering a quick sweep of both scenes ($positions positions each, stereo pair and SGBM depth), verifying it, measuring the stereo depth"
for preset in city-block rubble-field; do
  "$bin" render --scene "$out/scenes/$preset" --out "$out/dataset" --sweep quick --positions "$positions" --stereo sgbm
done
"$bin" dataset verify "$out/dataset"
"$bin" dataset stereo-error "$out/dataset" --json "$out/stereo-error.json"
stage "5/8 training hinzmann's texture forest on the training scene (not on the evaluated ones)"
"$bin" render --scene "$out/training/scene" --out "$out/training/dataset" --sweep quick --positions 3 --scene-id training --stereo none
"$bin" train hinzmann --dataset "$out/training/dataset" --out "$out/hinzmann-model.yml"
stage "6/8 detecting with each method on its own (sites.json and costmap pictures)"
for m in mittal park forster hinzmann px4slp; do
  extra=()
  [[ $m == hinzmann ]] && extra=(--model "$out/hinzmann-model.yml")
  [[ $m == px4slp ]] && extra=(--preset px4-sim)  # the setting PX4's simulation loads (its .cfg finds nothing here)
  "$bin" detect --method "$m" "${extra[@]}" --dataset "$out/dataset" --max-frames 4 --save-costmaps --out "$out/detect-$m"
done
stage "7/8 evaluating mittal (sim and real presets), park, forster, hinzmann and px4slp on exact and on stereo depth"
"$bin" eval --dataset "$out/dataset" --methods mittal,mittal:real,park,forster,hinzmann,px4slp --model "$out/hinzmann-model.yml" \
  --preset px4slp=px4-sim --depth truth,stereo --out "$out/eval"
stage "8/8 a short mission over the rubble field: next-best-view against lawn-mower, OctoMap, TSDF mesh, landing"
"$bin" mission --scene "$out/scenes/rubble-field" --strategy both --duration-s 30 --out "$out/mission"
echo
stage "done."
echo "[demo]   report:           $out/eval/report.html (self-contained; open it in a browser)"
echo "[demo]   metrics:          $out/eval/metrics.json, metrics.csv, frames.csv"
echo "[demo]   mission:          $out/mission/mission.html (u(t), paths, landings), {nbv,lawnmower}/mission.json, mesh.ply, mesh.glb"
echo "[demo]   scenes:           $out/scenes/{city-block,rubble-field}/ (scene.json, scene.glb, scene.ply, preview.png)"
echo "[demo]   rendered dataset: $out/dataset/ (verified; rgb_right, depth_stereo, T_W_C_est)"
echo "[demo]   stereo depth:     $out/stereo-error.json (error per range, class and texture against exact depth)"
echo "[demo]   sites:            $out/eval/sites/<method>/<scene>/sites.json"
echo "[demo]   ground truth:     $out/eval/truth/<scene>/landability.png (landable green, mission-relevant cyan)"
echo "[demo]   costmap pictures: $out/detect-mittal/<scene>/pictures/ (<frame>_J_DE, _J_FL, _J_N, _J_EC, _J, _candidates .png)"
