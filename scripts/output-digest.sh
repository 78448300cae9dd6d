#!/usr/bin/env bash
# The outputs a refactoring must leave as they are, as one digest per file: the demo's pipeline (scenes, render, verify,
# stereo error, training, detect, eval; built binaries only, no install), a mission over the rubble field (both
# strategies, exact depth) and one on stereo depth with its saved frames. Run it before and after a change and diff
# the two lists: every line that differs names a file whose bytes changed.
# JSON, JSONL and CSV files are digested without their wall-clock timings and the git revision, and with the output
# folder's own path replaced (normalise below); mission.html and report.html, which print them, are left out.
# Usage: scripts/output-digest.sh [--digest-only] OUT_DIR > DIGESTS.txt   (uses build/dev; DEMO_POSITIONS as
#        scripts/demo.sh; --digest-only digests what an earlier run left in OUT_DIR)
set -euo pipefail
cd "$(dirname "$0")/.."
digest_only=
if [[ ${1:-} == --digest-only ]]; then digest_only=1; shift; fi
out=${1:?usage: output-digest.sh [--digest-only] OUT_DIR}
bin=build/dev/tools/autoland
positions=${DEMO_POSITIONS:-6}
digest() { python3 scripts/output-digest.py "$out"; }
if [[ -n $digest_only ]]; then digest; exit 0; fi
rm -rf "$out"
mkdir -p "$out"
log=$out/log.txt
run() { "$bin" "$@" >>"$log" 2>&1 || { echo "failed: autoland $*" >&2; exit 1; }; }
for preset in city-block rubble-field; do
  run scene generate --preset "$preset" --seed 1 --out "$out/scenes/$preset"
  run scene preview "$out/scenes/$preset" --out "$out/scenes/$preset/preview.png"
done
run scene generate --preset city-block --seed 2 --size 80 --out "$out/training/scene"
for preset in city-block rubble-field; do
  run render --scene "$out/scenes/$preset" --out "$out/dataset" --sweep quick --positions "$positions" --stereo sgbm
done
run dataset verify "$out/dataset"
run dataset stereo-error "$out/dataset" --json "$out/stereo-error.json"
run render --scene "$out/training/scene" --out "$out/training/dataset" --sweep quick --positions 3 --scene-id training --stereo none
run train hinzmann --dataset "$out/training/dataset" --out "$out/hinzmann-model.yml"
for m in mittal park forster hinzmann px4slp; do
  extra=()
  [[ $m == hinzmann ]] && extra=(--model "$out/hinzmann-model.yml")
  [[ $m == px4slp ]] && extra=(--preset px4-sim)
  run detect --method "$m" "${extra[@]}" --dataset "$out/dataset" --max-frames 4 --save-costmaps --out "$out/detect-$m"
done
run eval --dataset "$out/dataset" --methods mittal,mittal:real,park,forster,hinzmann,px4slp --model "$out/hinzmann-model.yml" \
  --preset px4slp=px4-sim --depth truth,stereo --out "$out/eval"
run mission --scene "$out/scenes/rubble-field" --strategy both --duration-s 30 --seed 1 --out "$out/mission"
run mission --scene "$out/scenes/rubble-field" --strategy nbv --duration-s 20 --seed 1 --depth stereo --save-frames --no-mesh --out "$out/mission-stereo"
run dataset analytic --world mixed --seed 1 --out "$out/analytic"
digest
