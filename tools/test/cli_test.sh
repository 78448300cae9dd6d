#!/usr/bin/env bash
# The command line on bad input: each case must exit non-zero with exactly one line on stderr, and a
# good run must succeed. Usage: cli_test.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

expect_fail() {  # name, then the program's arguments
  local name=$1
  shift
  one_line_error "$name" "$bin" "$@"
}

expect_ok() {
  local name=$1
  shift
  if "$bin" "$@" >"$work/out.txt" 2>"$work/err.txt"; then
    pass "$name"
  else
    fail "$name: exit $?"
    cat "$work/err.txt"
  fi
}

expect_ok "version" --version
grep -q "^autoland [0-9]" "$work/out.txt" || fail "version text"
expect_ok "help" detect --help
expect_ok "make the pole dataset" dataset analytic --world pole --out "$work/pole"

expect_fail "missing dataset" detect --dataset "$work/nope" --out "$work/o1"
expect_fail "no subcommand"
expect_fail "unknown method" detect --method magic --dataset "$work/pole" --out "$work/o2"
expect_fail "bad preset" detect --preset fast --dataset "$work/pole" --out "$work/o3"
expect_fail "weights not summing to 1" detect --weights 0.5,0.5,0.5,0.5 --dataset "$work/pole" --out "$work/o4"
expect_fail "three weights" detect --weights 0.5,0.25,0.25 --dataset "$work/pole" --out "$work/o5"
expect_fail "absurd threshold" detect --threshold 7 --dataset "$work/pole" --out "$work/o6"
expect_fail "negative UAV radius" detect --uav-radius -1 --dataset "$work/pole" --out "$work/o7"
expect_fail "non-numeric radius" detect --uav-radius big --dataset "$work/pole" --out "$work/o8"
expect_fail "lost link without station" detect --situation lost-link --dataset "$work/pole" --out "$work/o9"
expect_fail "unknown world" dataset analytic --world moon --out "$work/moon"
for o in o2 o3 o4 o6 o7; do
  if [[ -e "$work/$o" ]]; then fail "$o: output written despite the error"; fi
done

# A corrupt depth file: valid frames.jsonl, garbage bytes in the EXR.
cp -r "$work/pole" "$work/corrupt"
first_exr=$(ls "$work"/corrupt/*/depth/*.exr | head -n1)
head -c 300 /dev/urandom >"$first_exr"
expect_fail "corrupt depth file" detect --dataset "$work/corrupt" --out "$work/o10"
grep -q "$(basename "$first_exr")" "$work/err.txt" || fail "corrupt depth: file not named"

# A truncated frames.jsonl line and a wrong version.
cp -r "$work/pole" "$work/torn"
jsonl=$(ls "$work"/torn/*/frames.jsonl)
head -c 100 "$jsonl" >"$jsonl.tmp" && mv "$jsonl.tmp" "$jsonl"
expect_fail "torn frames.jsonl" detect --dataset "$work/torn" --out "$work/o11"
cp -r "$work/pole" "$work/v2"
sed -i 's/"version": [0-9]*/"version": 99/' "$work/v2/dataset.json"
expect_fail "version mismatch" detect --dataset "$work/v2" --out "$work/o12"
grep -q "version" "$work/err.txt" || fail "version mismatch not said"
# The analytic dataset has exact depth and pose only: the sensor's are refused, in one line.
expect_fail "--depth stereo without stereo depth" detect --dataset "$work/pole" --depth stereo --out "$work/o13"
grep -q "no stereo depth" "$work/err.txt" || fail "missing stereo depth not said"
expect_fail "--pose estimated without estimates" detect --dataset "$work/pole" --pose estimated --out "$work/o14"
grep -q "no pose estimates" "$work/err.txt" || fail "missing estimates not said"

# A depth image of the wrong size.
cp -r "$work/pole" "$work/size"
sed -i 's/"width": 640/"width": 320/' "$work/size/dataset.json"
expect_fail "wrong image size" detect --dataset "$work/size" --out "$work/o13"

# An output directory that cannot be made (a file is in the way).
touch "$work/afile"
expect_fail "unwritable output" detect --dataset "$work/pole" --out "$work/afile/sub"

# Scenes.
expect_fail "unknown scene preset" scene generate --preset moon --out "$work/s1"
expect_fail "negative scene size" scene generate --size -5 --out "$work/s2"
expect_fail "absurd scene size" scene generate --size 1e9 --out "$work/s3"
expect_fail "bad scene param" scene generate --param wings=2 --out "$work/s4"
expect_fail "non-numeric scene param" scene generate --param size_m=big --out "$work/s5"
expect_fail "unwritable scene dir" scene generate --preset test-pole --out "$work/afile/scene"
expect_fail "preview of no scene" scene preview "$work/nothing" --out "$work/p.png"
expect_fail "import of a missing mesh" scene import "$work/none.obj" --classes "$work/none.json" --out "$work/s6"
printf 'o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$work/tri.obj"
echo '{"rules": [{"pattern": "nomatch", "class": "Rocks"}]}' >"$work/map.json"
expect_fail "import with no matching class" scene import "$work/tri.obj" --classes "$work/map.json" --out "$work/s7"
for o in s1 s2 s3 s4 s5 s6 s7; do
  if [[ -e "$work/$o" ]]; then fail "$o: scene output written despite the error"; fi
done
expect_ok "scene test-ramps" scene generate --preset test-ramps --param ramp_angles_deg=5,20 --out "$work/ramps"
expect_ok "scene preview" scene preview "$work/ramps" --out "$work/ramps.png"
[[ -s "$work/ramps.png" && -s "$work/ramps/scene.glb" && -s "$work/ramps/scene.ply" ]] || fail "scene files"
grep -q '"ramp_angles_deg": \[' "$work/ramps/scene.json" || fail "ramp angles not in scene.json"

# Ground truth of a scene.
expect_fail "truth of no scene" eval truth "$work/nothing"
expect_fail "truth with an absurd cell" eval truth "$work/ramps" --cell 0
expect_ok "truth of the ramps" eval truth "$work/ramps" --out "$work/truth"
[[ -s "$work/truth/truth.json" && -s "$work/truth/landable.png" && -s "$work/truth/landability.png" ]] || fail "truth files"

# The good run writes sites.json and pictures.
expect_ok "detect on the pole" detect --dataset "$work/pole" --out "$work/good" --save-costmaps \
  --situation lost-link --remote-station 0,0,0
[[ -s "$work/good/analytic-pole/sites.json" ]] || fail "no sites.json"
ls "$work"/good/analytic-pole/pictures/*_J.png >/dev/null 2>&1 || fail "no decision-map picture"

# Depth noise in an analytic dataset (sigma_z = k z^2): recorded in dataset.json, and detect gives every candidate
# and site its sigma; the stereo preset calls only resolvable footprints resolved.
expect_fail "absurd noise" dataset analytic --world flat-roof --noise-k 5 --out "$work/noisy-bad"
expect_ok "a noisy flat roof" dataset analytic --world flat-roof --noise-k 0.0026 --out "$work/noisy"
python3 - "$work/noisy/dataset.json" <<'PY' || fail "dataset.json's depth_noise"
import json, sys
d = json.load(open(sys.argv[1]))
assert d['depth_noise']['k_per_m'] == 0.0026, d.get('depth_noise')
PY
expect_ok "detect with the stereo preset on noisy depth" detect --preset stereo --dataset "$work/noisy" --out "$work/noisy-det"
python3 - "$work/noisy-det/analytic-flat-roof/sites.json" <<'PY' || fail "the sites' sigmas"
import json, sys
s = json.load(open(sys.argv[1]))
cands = [c for f in s['frames'] for c in f['candidates']]
assert cands, 'no candidates'
for c in cands:
    assert c['sigma_height_m'] > 0 and c['sigma_flatness_m'] > 0, c
    # resolved exactly where edge_noise_k (2) sigma_flatness <= canny_low_m (0.08 m)
    assert c['resolved'] == (2 * c['sigma_flatness_m'] <= 0.08 + 1e-12), c
assert all('observations' in x for x in s['sites']), 'sites without observations'
assert s['params']['edge_noise_k'] == 2 and s['preset'] == 'stereo'
PY

finish
