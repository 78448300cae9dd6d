#!/usr/bin/env bash
# `autoland eval` end to end on a small rendered scene: every method, the files it writes, the report
# opened in headless Chromium (it must load without errors and draw every figure), and bad input.
# Usage: eval_cli.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

"$bin" scene generate --preset rubble-field --size 30 --seed 3 --out "$work/scenes/rubble-small" >/dev/null || fail "scene"
"$bin" render --scene "$work/scenes/rubble-small" --out "$work/data" --sweep quick --positions 1 >/dev/null || fail "render"
[[ -f "$work/data/rubble-small/scene.ply" ]] && pass "render keeps the mesh beside the frames" || fail "no scene.ply in the dataset"
"$bin" train hinzmann --dataset "$work/data" --out "$work/model.yml" >/dev/null || fail "train hinzmann"

# The stereo depth measured against the exact depth after the stereo preset's pre-filter, read by jq.
if "$bin" dataset stereo-error "$work/data" --prefilter median5 --json "$work/stereo-error.json" >"$work/se.txt" 2>"$work/err.txt" &&
  jq -e '.format == "autoland-stereo-error" and .prefilter == "median5" and .sigma_calibration.rig.sigma_d_px == 0.2
         and (.sigma_calibration | [.rig, .texture][] | .judged_px > 1000 and .within_1_sigma < .within_2_sigma
              and .within_2_sigma <= .within_3_sigma and .within_3_sigma <= 1)' "$work/stereo-error.json" >/dev/null; then
  pass "stereo-error --prefilter median5: $(grep -m1 'sigma_z with the rig' "$work/se.txt" | cut -c1-90)"
else
  fail "stereo-error --prefilter"; cat "$work/err.txt"
fi
"$bin" dataset stereo-error "$work/data" --prefilter gaussian >/dev/null 2>"$work/err.txt" && fail "an unknown pre-filter was taken"
[[ $(wc -l <"$work/err.txt") -eq 1 ]] && grep -q 'prefilter' "$work/err.txt" && pass "an unknown pre-filter: one line" \
  || { fail "an unknown pre-filter's error"; cat "$work/err.txt"; }

if "$bin" eval --dataset "$work/data" --methods mittal,park,forster,hinzmann --model "$work/model.yml" \
  --preset mittal=sim --resamples 200 --out "$work/report" >"$work/out.txt" 2>"$work/err.txt"; then
  pass "eval: $(grep -c 'frames  top-1' "$work/out.txt") methods summarised"
else
  fail "eval"; cat "$work/err.txt"
fi
for f in metrics.json metrics.csv frames.csv report.html truth/rubble-small/truth.json \
  sites/mittal/rubble-small/sites.json sites/hinzmann/rubble-small/sites.json; do
  [[ -s "$work/report/$f" ]] || fail "missing $f"
done
# 8 frames x 4 methods, plus the header.
[[ $(wc -l <"$work/report/frames.csv") -eq 33 ]] && pass "frames.csv has a row per frame and method" \
  || fail "frames.csv has $(wc -l <"$work/report/frames.csv") lines"
for m in mittal park forster hinzmann; do
  grep -q "^$m,frame_top1,all," "$work/report/metrics.csv" || fail "metrics.csv lacks $m's top-1 rate"
  grep -q "^$m,frame_top1,tilt_deg=30," "$work/report/metrics.csv" || fail "metrics.csv lacks $m by tilt"
done
grep -q '"format": "autoland-eval"' "$work/report/metrics.json" && pass "metrics.json" || fail "metrics.json format"
if grep -o 'https\?://[^" ]*' "$work/report/report.html" | grep -v '^http://www.w3.org/2000/svg$' | grep -q .; then
  fail "the report refers to the network"
else
  pass "the report is self-contained"
fi

# The report in a real browser: loads, its own check says every figure drew and every picture decoded.
if page_in_chromium "$work/report/report.html" 10 "the report"; then
  for id in fig-safe-rate fig-pr fig-safe-vs-tilt fig-safe-vs-height fig-runtime; do
    grep -q "<svg id=\"$id\"" "$work/dom.html" || fail "figure $id is not in the rendered page"
  done
  [[ $(grep -o '<img ' "$work/dom.html" | wc -l) -ge 4 ]] || fail "example pictures are missing"
fi

# A killed run never leaves a report that is not its own: the earlier one is gone or the new one is whole.
touch "$work/before-restart"
"$bin" eval --dataset "$work/data" --methods mittal,park,forster,hinzmann --model "$work/model.yml" --resamples 200 \
  --restart --out "$work/report" >/dev/null 2>&1 &
pid=$!
# Killed once the new evaluation has begun (its first record is written: --restart has started the directory over),
# whatever the build's speed (the asan build's is a quarter of the release build's).
for _ in $(seq 1200); do
  [[ $work/report/shards/shard-1-of-1/records.jsonl -nt $work/before-restart ]] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
if [[ ! -e "$work/report/report.html" ]] || grep -q '</html>' "$work/report/report.html"; then
  pass "killed run: no stale or partial report"
else
  fail "killed run left a partial report"
fi
"$bin" eval --dataset "$work/data" --methods mittal,park,forster,hinzmann --model "$work/model.yml" --resamples 200 \
  --out "$work/report" >"$work/resume.txt" 2>&1 && grep -q '</html>' "$work/report/report.html" \
  && pass "the killed run resumes to a whole report" || fail "resume after kill"
one_line_error "another evaluation into the same directory" "$bin" eval --dataset "$work/data" --methods mittal --resamples 50 --out "$work/report"
grep -q "differs in" "$work/err.txt" || fail "the refusal does not say what differs"
"$bin" eval --dataset "$work/data" --methods mittal --resamples 50 --restart --out "$work/report" >/dev/null 2>&1 \
  && grep -q '</html>' "$work/report/report.html" && pass "--restart starts the directory over" || fail "--restart"

# Sharded: three shards and the merge give the one-process metrics (run times aside) and sites.
"$bin" eval --dataset "$work/data" --methods mittal,forster --resamples 100 --out "$work/one" >/dev/null 2>&1 || fail "one-process eval"
for k in 1 2 3; do
  "$bin" eval --dataset "$work/data" --methods mittal,forster --resamples 100 --shard "$k/3" --out "$work/sharded" >"$work/shard$k.txt" 2>&1 \
    || { fail "shard $k/3"; cat "$work/shard$k.txt"; }
done
one_line_error "merge of a directory without shards" "$bin" eval merge "$work/none"
one_line_error "an absurd --shard" "$bin" eval --dataset "$work/data" --methods mittal --shard 5/4 --out "$work/x11"
[[ -e "$work/x11" ]] && fail "x11: output written despite the bad --shard"
mv "$work/sharded/shards/shard-3-of-3" "$work/shard3.away"
one_line_error "merge with a shard missing" "$bin" eval merge "$work/sharded"
grep -q "shard 3 of 3 is missing" "$work/err.txt" || fail "the missing shard is not named"
mv "$work/shard3.away" "$work/sharded/shards/shard-3-of-3"
"$bin" eval merge "$work/sharded" >/dev/null 2>&1 || fail "eval merge"
strip='del(.results[].runtime)'
if [[ $(jq -S "$strip" "$work/one/metrics.json") == "$(jq -S "$strip" "$work/sharded/metrics.json")" ]] \
  && diff -r "$work/one/sites" "$work/sharded/sites" >/dev/null; then
  pass "3 shards merged equal the one-process metrics.json and sites"
else
  fail "sharded metrics differ"
fi
cp -r "$work/data" "$work/cut"
depth=$(ls "$work/cut/rubble-small/depth/"*.exr | head -n1)
head -c 1000 "$depth" >"$depth.part" && mv "$depth.part" "$depth"
one_line_error "a depth file cut short" "$bin" eval --dataset "$work/cut" --methods mittal --out "$work/x10"
grep -q "$(basename "$depth")" "$work/err.txt" || fail "the error does not name the cut file"
[[ -e "$work/x10/report.html" ]] && fail "a report was written despite the cut file"

# Bad input: one line, non-zero, nothing written.
one_line_error "no dataset" "$bin" eval --dataset "$work/none" --methods mittal --out "$work/x1"
one_line_error "unknown method" "$bin" eval --dataset "$work/data" --methods mittal,magic --out "$work/x2"
one_line_error "method twice" "$bin" eval --dataset "$work/data" --methods mittal,mittal --out "$work/x3"
one_line_error "preset of an unlisted method" "$bin" eval --dataset "$work/data" --methods park --preset mittal=sim --out "$work/x4"
one_line_error "unknown preset" "$bin" eval --dataset "$work/data" --methods mittal --preset mittal=lunar --out "$work/x5"
one_line_error "hinzmann with a missing model" "$bin" eval --dataset "$work/data" --methods hinzmann --model "$work/none.yml" --out "$work/x6"
one_line_error "no --out" "$bin" eval --dataset "$work/data" --methods mittal
one_line_error "absurd tolerance" "$bin" eval --dataset "$work/data" --methods mittal --surface-tolerance -1 --out "$work/x7"
mv "$work/data/rubble-small/scene.ply" "$work/scene.ply.away"
one_line_error "no mesh for the ground truth" "$bin" eval --dataset "$work/data" --methods mittal --out "$work/x8"
"$bin" eval --dataset "$work/data" --scenes "$work/scenes" --methods mittal --resamples 50 --examples 0 --out "$work/x9" >/dev/null \
  && [[ -s "$work/x9/report.html" ]] && pass "--scenes finds the mesh elsewhere" || fail "--scenes"
mv "$work/scene.ply.away" "$work/data/rubble-small/scene.ply"
for o in x1 x2 x3 x4 x5 x6 x7 x8; do [[ -e "$work/$o" ]] && fail "$o: output written despite the error"; done
finish
