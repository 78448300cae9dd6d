#!/usr/bin/env bash
# The real-site benchmark (docs/results.md, "Real sites"): the two airborne lidar surveys in test/data/real/ (PDAL's
# test data, test/data/real/README.md) imported as scenes, beside three generated presets, each rendered with the
# quick sweep (Embree, the stereo camera: SGBM depth), every detector run on exact and on stereo depth and evaluated
# against the scene's own geometry. Prints one table (markdown) and writes it to OUT/real-sites.md.
# Usage: scripts/real-sites.sh [OUT_DIR]   (default: out/real-sites)
#   REAL_POSITIONS=N  camera positions per scene (default 6: 48 views per scene)
#   AUTOLAND=PATH     the autoland binary (default: install the packages and build preset dev, as the demo does)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/real-sites}
positions=${REAL_POSITIONS:-6}
start=$(date +%s)
stage() { printf '[real-sites %4ds] %s\n' "$(($(date +%s) - start))" "$*"; }

if [[ -z ${AUTOLAND:-} ]]; then
  stage "installing Debian packages and building (preset dev)"
  scripts/install-deps.sh
  scripts/build.sh dev
  AUTOLAND=build/dev/tools/autoland
fi
bin=$AUTOLAND
rm -rf "$out"
mkdir -p "$out"

stage "1/4 scenes: two surveys imported (cells chosen from their density), three presets generated (seed 1)"
"$bin" scene import-survey test/data/real/warsaw_small.las --out "$out/scenes/warsaw"
"$bin" scene import-survey test/data/real/4_6_crop.las --out "$out/scenes/crop"
for preset in rubble-field city-block open-area; do
  "$bin" scene generate --preset "$preset" --seed 1 --out "$out/scenes/$preset"
done
"$bin" scene generate --preset city-block --seed 2 --size 80 --out "$out/training/scene"

stage "2/4 rendering the quick sweep of each scene ($positions positions, stereo pair and SGBM depth)"
scenes=(warsaw crop rubble-field city-block open-area)
for s in "${scenes[@]}"; do
  "$bin" render --scene "$out/scenes/$s" --out "$out/datasets/$s" --sweep quick --positions "$positions" --stereo sgbm
done

stage "3/4 training hinzmann's texture forest on a generated training scene"
"$bin" render --scene "$out/training/scene" --out "$out/training/dataset" --sweep quick --positions 3 --scene-id training --stereo none
"$bin" train hinzmann --dataset "$out/training/dataset" --out "$out/hinzmann-model.yml"

stage "4/4 evaluating mittal, park, forster, hinzmann and px4slp on exact and on stereo depth, scene by scene"
for s in "${scenes[@]}"; do
  "$bin" eval --dataset "$out/datasets/$s" --methods mittal,park,forster,hinzmann,px4slp --model "$out/hinzmann-model.yml" \
    --preset px4slp=px4-sim --depth truth,stereo --out "$out/eval/$s" > "$out/eval-$s.log"
done

python3 - "$out" "${scenes[@]}" <<'EOF' | tee "$out/real-sites.md"
import csv, json, sys
out, scenes = sys.argv[1], sys.argv[2:]
methods = ["mittal", "park", "forster", "hinzmann", "px4slp"]
def fmt(row):
    if row is None or row["value"] in ("", "nan"):
        return "-"
    return "%.2f [%.2f, %.2f]" % (float(row["value"]), float(row["lo"]), float(row["hi"]))
print("| scene | source | landable share | views | method | views with a site, exact / stereo | top-1 safe, exact depth | "
      "top-1 safe, stereo | AP exact | AP stereo |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for s in scenes:
    scene = json.load(open(f"{out}/scenes/{s}/scene.json"))
    truth = json.load(open(f"{out}/eval/{s}/truth/{s}/truth.json"))
    geo = truth["georeference"]
    cells = geo.get("columns", 0) * geo.get("rows", 0)
    share = "%.2f" % (truth["landable_cells"] / cells) if cells else "-"
    src = scene.get("source", {})
    origin = (src.get("format", "") + ", %.2g m cells, " % src["cell_m"] + ("colours" if src.get("colours", "").startswith("the points") else "no colours")) if src else "generated, seed 1"
    rows = {}
    for r in csv.DictReader(open(f"{out}/eval/{s}/metrics.csv")):
        if r["group"] == "all":
            rows[(r["method"], r["metric"])] = r
    views = max(int(r["n"]) for (m, k), r in rows.items() if k == "frames_without_sites") if rows else 0
    def with_site(label):
        r = rows.get((label, "frames_without_sites"))
        return "-" if r is None else str(int(r["n"]) - int(float(r["value"])))
    for m in methods:
        print(f"| {s} | {origin} | {share} | {views} | {m} | {with_site(m)} / {with_site(m + '@stereo')} | "
              f"{fmt(rows.get((m, 'frame_top1')))} | "
              f"{fmt(rows.get((m + '@stereo', 'frame_top1')))} | {fmt(rows.get((m, 'average_precision')))} | "
              f"{fmt(rows.get((m + '@stereo', 'average_precision')))} |")
EOF
stage "done: $out/real-sites.md; reports $out/eval/<scene>/report.html"
