#!/usr/bin/env bash
# The README's main job: installs, builds, generates a city-block and a rubble-field scene with previews,
# makes a small analytic depth sequence (the one the tests use:
# a flat roof among rubble, ramps of 10 to 25 degrees and a thin pole), runs `autoland detect` on it
# with costmap pictures, and says where the results are.
# Usage: scripts/demo.sh [OUT_DIR]   (default: out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
stage() { echo "[demo] $*"; }

stage "1/6 installing Debian packages"
scripts/install-deps.sh
stage "2/6 building (preset dev)"
scripts/build.sh dev
bin=build/dev/tools/autoland
rm -rf "$out"
stage "3/6 generating scenes (city-block, rubble-field) and their previews"
for preset in city-block rubble-field; do
  "$bin" scene generate --preset "$preset" --seed 1 --out "$out/scenes/$preset"
  "$bin" scene preview "$out/scenes/$preset" --out "$out/scenes/$preset/preview.png"
done
stage "4/6 rendering a quick sweep of the city block (Embree), verifying it"
"$bin" render --scene "$out/scenes/city-block" --out "$out/dataset-city" --sweep quick --positions 2
"$bin" dataset verify "$out/dataset-city"
stage "5/6 making the analytic depth sequence 'mixed'"
"$bin" dataset analytic --world mixed --seed 1 --out "$out/dataset"
stage "6/6 detecting landing sites (mittal, sim preset) on both"
"$bin" detect --method mittal --dataset "$out/dataset" --preset sim --save-costmaps \
  --remote-station 0,0,0 --out "$out/detect"
"$bin" detect --method mittal --dataset "$out/dataset-city" --preset sim --save-costmaps --out "$out/detect"
stage "6/6 and the three baselines on the city block (hinzmann's texture forest trained on it first)"
"$bin" train hinzmann --dataset "$out/dataset-city" --out "$out/hinzmann-model.yml"
for m in park forster hinzmann; do
  model=()
  [[ $m == hinzmann ]] && model=(--model "$out/hinzmann-model.yml")
  "$bin" detect --method "$m" "${model[@]}" --dataset "$out/dataset-city" --save-costmaps --out "$out/detect-$m"
done
echo
echo "[demo] done."
echo "[demo]   scenes:           $out/scenes/{city-block,rubble-field}/ (scene.json, scene.glb, scene.ply, preview.png)"
echo "[demo]   rendered dataset: $out/dataset-city/ (verified)"
echo "[demo]   sites:            $out/detect/analytic-mixed/sites.json, $out/detect/city-block/sites.json"
echo "[demo]   baselines:        $out/detect-{park,forster,hinzmann}/city-block/sites.json"
echo "[demo]   costmap pictures: $out/detect/analytic-mixed/pictures/ (<frame>_J_DE, _J_FL, _J_N, _J_EC, _J, _candidates .png)"
