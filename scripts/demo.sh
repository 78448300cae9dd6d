#!/usr/bin/env bash
# The README's main job: installs, builds, makes a small analytic depth sequence (the one the tests use:
# a flat roof among rubble, ramps of 10 to 25 degrees and a thin pole), runs `autoland detect` on it
# with costmap pictures, and says where the results are.
# Usage: scripts/demo.sh [OUT_DIR]   (default: out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
stage() { echo "[demo] $*"; }

stage "1/4 installing Debian packages"
scripts/install-deps.sh
stage "2/4 building (preset dev)"
scripts/build.sh dev
bin=build/dev/tools/autoland
stage "3/4 making the analytic depth sequence 'mixed'"
rm -rf "$out"
"$bin" dataset analytic --world mixed --seed 1 --out "$out/dataset"
stage "4/4 detecting landing sites (mittal, sim preset)"
"$bin" detect --method mittal --dataset "$out/dataset" --preset sim --save-costmaps \
  --remote-station 0,0,0 --out "$out/detect"
echo
echo "[demo] done."
echo "[demo]   sites:           $out/detect/analytic-mixed/sites.json"
echo "[demo]   costmap pictures: $out/detect/analytic-mixed/pictures/ (<frame>_J_DE, _J_FL, _J_N, _J_EC, _J, _candidates .png)"
