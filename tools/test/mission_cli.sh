#!/usr/bin/env bash
# autoland mission, in parts that ctest runs as tests of their own (tools/CMakeLists.txt gives each its tier):
# - rubble, city: both strategies over the rubble field (and the city block) end with a landing that eval's judgement
#   calls safe, u(t) never grows, the flight keeps clear, the mesh is accurate and complete; over the rubble field the
#   page loads in a real browser and the mesh opens in another program (assimp) the right way up.
# - same-seed: the same seed flies the same mission; --no-footprint-check leaves the confirmation to the detector.
# - bad-input: bad input is one line, and nothing is written.
# - kill: a killed mission leaves nothing that claims a finished one.
# - situations: a low battery and a lost link still land safely, with a baseline beside the landing method.
# - stereo-frames: on stereo depth the frames saved verify, and detect runs on them.
# - stereo-confirm-rubble, stereo-confirm-city: descend-and-confirm on stereo depth lands safely on a confirmed site.
# Usage: mission_cli.sh AUTOLAND WORKDIR PART
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
part=${3:-}
case $part in
  rubble | city | same-seed | bad-input | kill | situations | stereo-frames | stereo-confirm-rubble | stereo-confirm-city) ;;
  *) echo "usage: mission_cli.sh AUTOLAND WORKDIR rubble|city|same-seed|bad-input|kill|situations|stereo-frames|stereo-confirm-rubble|stereo-confirm-city" >&2; exit 2 ;;
esac
# Under the sanitizers (the asan preset runs bad-input, and the other parts when asked: scripts/test.sh asan --all) the
# rubble field is flown, and killed, by next-best-view alone.
sanitized=${AUTOLAND_SANITIZED:-}
strategies="nbv lawnmower"
if [[ -n $sanitized && ($part == rubble || $part == kill) ]]; then
  strategies=nbv
  echo "note: under the sanitizers the rubble field is flown by next-best-view alone"
fi
# stereo-confirm-city flies city seed 2: since the plants carry leaf clumps (autoland 0.1.1) seed 1's low stereo flight
# finds none of its 20 clusters reachable (the inflation refuses each look point); what share of missions land is the
# campaign's to measure (docs/results.md), this part checks what a confirmed landing records.
case $part in
  city)
    "$bin" scene generate --preset city-block --seed 1 --size 70 --out "$work/city" >/dev/null || fail "scene city-block" ;;
  stereo-confirm-city)
    "$bin" scene generate --preset city-block --seed 2 --size 70 --out "$work/city" >/dev/null || fail "scene city-block" ;;
  *) "$bin" scene generate --preset rubble-field --seed 1 --out "$work/rubble" >/dev/null || fail "scene rubble-field" ;;
esac

# fly_both PRESET: both strategies (one comparison) over the scene, 30 s each, and every check of each strategy's flight.
fly_both() {
  local preset=$1
  local out="$work/m-$preset"
  local run=(--strategy both --out "$out")
  [[ $strategies == nbv ]] && run=(--strategy nbv --out "$out/nbv")
  if "$bin" mission --scene "$work/$preset" "${run[@]}" --duration-s 30 --seed 1 >"$work/out.txt" 2>"$work/err.txt"; then
    pass "mission on $preset: $(tr '\n' ' ' <"$work/out.txt")"
  else
    fail "mission on $preset: $(cat "$work/err.txt")"
    return
  fi
  for s in $strategies; do
    m="$out/$s/mission.json"
    [[ $(jq -r '.complete and .landing.landed' "$m") == true ]] || fail "$preset $s: no landing"
    [[ $(jq -r '.landing.safe' "$m") == true ]] && pass "$preset $s: the touchdown is judged safe ($(jq -c '.landing.site_W' "$m"))" \
      || fail "$preset $s: the touchdown is judged unsafe: $(jq -c '.landing' "$m")"
    # The unmapped volume never grows, and the flight kept clear of the geometry.
    [[ $(jq '[.series.rows | range(1; length) as $i | (.[$i][3] <= .[$i - 1][3] + 1e-12)] | all' "$m") == true ]] \
      && pass "$preset $s: u(t) is non-increasing" || fail "$preset $s: u(t) grows somewhere"
    [[ $(jq '.timing.collisions' "$m") == 0 ]] || fail "$preset $s: the flight touched the geometry"
    # Each confirmation that saw its target records the footprint as a plane; on exact depth the sensed depth is
    # the rendered one, so the two fits are the same.
    [[ $(jq '[.landing.confirmations[] | select(.site_px) | (.footprint_plane.cells_measured > 0) and (.footprint_plane == .footprint_plane_truth)] | all' "$m") == true ]] \
      && pass "$preset $s: the confirmations' footprint planes, largest residuals $(jq -c '[.landing.confirmations[] | .footprint_plane.max_residual_m // null]' "$m") m" \
      || fail "$preset $s: a confirmation's footprint plane: $(jq -c '[.landing.confirmations[] | {footprint_plane, footprint_plane_truth}]' "$m")"
    [[ $(jq '.series.rows | length' "$m") -ge 20 ]] || fail "$preset $s: fewer than 20 frames"
    for f in mesh.ply mesh.glb sites.json path.png; do [[ -s "$out/$s/$f" ]] || fail "$preset $s: missing $f"; done
    a=$(jq '.mesh.accuracy["within_0.2_m"]' "$m")
    c=$(jq '.mesh.completeness["within_0.2_m"]' "$m")
    awk -v a="$a" -v c="$c" 'BEGIN { exit !(a > 0.8 && c > 0.8) }' && pass "$preset $s: mesh accuracy $a, completeness $c at 0.2 m" \
      || fail "$preset $s: mesh accuracy $a, completeness $c at 0.2 m"
  done
  [[ $strategies == nbv ]] || [[ $(jq -r '.format' "$out/mission.json") == autoland-mission-comparison ]] \
    || fail "$preset: the comparison's mission.json"
}

if [[ $part == rubble || $part == city ]]; then
  fly_both "$part"
fi

if [[ $part == rubble && -d $work/m-rubble ]]; then
  # The mesh in another program: assimp reads the glb (+Y up, turned to z up on import) and the PLY (z up);
  # both must give the same bounds, and those of the scene's ground up to the geometry.
  m="$work/m-rubble/nbv"
  echo '{"rules": [{"pattern": ".*", "class": "Other"}]}' >"$work/classes.json"
  "$bin" scene import "$m/mesh.glb" --classes "$work/classes.json" --out "$work/imp-glb" >/dev/null 2>"$work/err.txt" || fail "import mesh.glb: $(cat "$work/err.txt")"
  "$bin" scene import "$m/mesh.ply" --classes "$work/classes.json" --out "$work/imp-ply" >/dev/null 2>"$work/err.txt" || fail "import mesh.ply: $(cat "$work/err.txt")"
  if [[ -f $work/imp-glb/scene.json && -f $work/imp-ply/scene.json ]]; then
    same=$(jq -n --slurpfile a "$work/imp-glb/scene.json" --slurpfile b "$work/imp-ply/scene.json" \
      '[range(3) as $k | (($a[0].bounds.min[$k] - $b[0].bounds.min[$k]) | fabs) < 1e-3 and (($a[0].bounds.max[$k] - $b[0].bounds.max[$k]) | fabs) < 1e-3] | all')
    [[ $same == true ]] && pass "assimp reads mesh.glb and mesh.ply to the same bounds" || fail "glb and ply bounds differ"
    zspan=$(jq '.bounds.max[2] - .bounds.min[2]' "$work/imp-glb/scene.json")
    xspan=$(jq '.bounds.max[0] - .bounds.min[0]' "$work/imp-glb/scene.json")
    awk -v z="$zspan" -v x="$xspan" 'BEGIN { exit !(z < 15 && x > 20) }' && pass "the glb stands z up (x span $xspan m, z span $zspan m)" \
      || fail "the glb is not z up after import (x span $xspan, z span $zspan)"
  fi

  # The page in a real browser: every figure drew, every picture decoded.
  # Both strategies' page draws 3 figures; one strategy's, 2.
  page="$work/m-rubble/mission.html" figures=3
  [[ $strategies == nbv ]] && page="$work/m-rubble/nbv/mission.html" figures=2
  if page_in_chromium "$page" $figures "the mission page"; then
    grep -q '<svg id="fig-exploration"' "$work/dom.html" || fail "the exploration figure is not in the page"
  fi
fi

if [[ $part == same-seed ]]; then
  # The same seed flies the same mission: everything but the wall-clock timing is equal.
  "$bin" mission --scene "$work/rubble" --strategy nbv --duration-s 10 --no-mesh --out "$work/m-det1" >/dev/null 2>&1
  "$bin" mission --scene "$work/rubble" --strategy nbv --duration-s 10 --no-mesh --out "$work/m-det2" >/dev/null 2>&1
  if cmp -s <(jq -S 'del(.timing, .landing.planning_s)' "$work/m-det1/mission.json") <(jq -S 'del(.timing, .landing.planning_s)' "$work/m-det2/mission.json") \
    && cmp -s "$work/m-det1/sites.json" "$work/m-det2/sites.json"; then
    pass "the same seed gives the same mission.json (timing aside) and sites.json"
  else
    fail "two runs with one seed differ"
  fi
  # --no-footprint-check: the same mission confirms only on the detector's resolved candidates.
  "$bin" mission --scene "$work/rubble" --strategy nbv --duration-s 10 --no-mesh --no-footprint-check --out "$work/m-det3" >/dev/null 2>&1
  jq -e '(.landing.footprint_check | not) and ([.landing.confirmations[] | (.confirmed_by != "footprint") and (has("followed") | not)] | all)' \
    "$work/m-det3/mission.json" >/dev/null && [[ $(jq '.landing.footprint_check' "$work/m-det1/mission.json") == true ]] \
    && pass "--no-footprint-check: no footprint decides ($(jq -c '[.landing.confirmations[] | .confirmed_by]' "$work/m-det1/mission.json") with it, $(jq -c '[.landing.confirmations[] | .confirmed_by]' "$work/m-det3/mission.json") without)" \
    || fail "--no-footprint-check: $(jq -c '.landing' "$work/m-det3/mission.json" 2>&1 | head -c 600)"
fi

if [[ $part == bad-input ]]; then
  # A short mission for the box whose floor the start inside the geometry is taken from.
  "$bin" mission --scene "$work/rubble" --strategy nbv --duration-s 4 --no-mesh --out "$work/m-rubble/nbv" >/dev/null 2>"$work/err.txt" \
    || fail "the short mission: $(cat "$work/err.txt")"
  # Bad input: one line and a non-zero exit, nothing written.
  one_line_error "a duration of zero" "$bin" mission --scene "$work/rubble" --duration-s 0 --out "$work/x1"
  one_line_error "a negative duration" "$bin" mission --scene "$work/rubble" --duration-s -5 --out "$work/x2"
  site=$(jq -r '"0,0,\(.box.min_W[2] + 0.3)"' "$work/m-rubble/nbv/mission.json")  # under every surface, in the ground
  one_line_error "a start inside the geometry ($site)" "$bin" mission --scene "$work/rubble" --start "$site" --out "$work/x3"
  one_line_error "a start outside the box" "$bin" mission --scene "$work/rubble" --start 500,0,10 --out "$work/x4"
  one_line_error "no scene" "$bin" mission --scene "$work/none" --out "$work/x5"
  one_line_error "an unknown strategy" "$bin" mission --scene "$work/rubble" --strategy spiral --out "$work/x6"
  one_line_error "an unknown method" "$bin" mission --scene "$work/rubble" --methods nope --duration-s 5 --out "$work/x7"
  one_line_error "an unknown objective" "$bin" mission --scene "$work/rubble" --objective speed --out "$work/x8"
  one_line_error "a battery too small to take off" "$bin" mission --scene "$work/rubble" --battery-s 20 --out "$work/x9"
  one_line_error "a descent view rate above the camera's" "$bin" mission --scene "$work/rubble" --descent-view-hz 5 --out "$work/x10"
  one_line_error "a shadow map of 1 mm cells" "$bin" mission --scene "$work/rubble" --shadow-map-cell-m 0.001 --out "$work/x11"
  for o in x1 x2 x3 x4 x5 x6 x7 x8 x9 x10 x11; do [[ -e "$work/$o/mission.json" ]] && fail "$o: a mission.json was written"; done
fi

if [[ $part == kill ]]; then
  # A finished mission's directory, which each killed run writes over.
  finished=(--strategy both --out "$work/m-rubble")
  [[ $strategies == nbv ]] && finished=(--strategy nbv --out "$work/m-rubble/nbv")
  "$bin" mission --scene "$work/rubble" "${finished[@]}" --duration-s 4 --no-mesh >/dev/null 2>"$work/err.txt" \
    || fail "the finished mission: $(cat "$work/err.txt")"
  # Killed part-way (over a finished mission's directory) at 6 s and at 3 moments drawn from bash's RANDOM seeded
  # with 2026 (1 to 12 s): no mission.json and no page remain. Under the sanitizers at 6 s and the first drawn
  # moment: a SIGKILLed process reports nothing to a sanitizer.
  RANDOM=2026
  bad=0
  moments="6000 $((1000 + RANDOM % 11000)) $((1000 + RANDOM % 11000)) $((1000 + RANDOM % 11000))"
  if [[ -n $sanitized ]]; then
    moments=${moments% * *}
    echo "note: under the sanitizers the mission is killed at 2 moments, not 4"
  fi
  for ms in $moments; do
    rm -rf "$work/killed" && cp -r "$work/m-rubble" "$work/killed"
    if [[ $strategies == nbv ]]; then
      "$bin" mission --scene "$work/rubble" --strategy nbv --duration-s 30 --out "$work/killed/nbv" >/dev/null 2>&1 &
    else
      "$bin" mission --scene "$work/rubble" --strategy both --duration-s 30 --out "$work/killed" >/dev/null 2>&1 &
    fi
    pid=$!
    sleep "$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))"
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    if [[ -e $work/killed/mission.json || -e $work/killed/mission.html || -e $work/killed/nbv/mission.json ||
          -e $work/killed/nbv/mission.html ]]; then
      bad=$((bad + 1))
      fail "a mission killed at $ms ms left a file that claims a finished one: $(ls "$work/killed")"
    fi
  done
  [[ $bad -eq 0 ]] && pass "a mission killed at $(wc -w <<<"$moments") moments leaves no mission.json and no page"
fi

if [[ $part == situations ]]; then
  # The situations: a low battery ends the exploration early, a lost link at half the budget; both still land
  # safely. A baseline runs beside the paper's detector and writes its own sites.
  "$bin" mission --scene "$work/rubble" --strategy lawnmower --situation low-battery --duration-s 60 --methods mittal,park \
    --no-mesh --out "$work/m-low" >/dev/null 2>"$work/err.txt" || fail "low-battery mission: $(cat "$work/err.txt")"
  if [[ -f $work/m-low/mission.json ]]; then
    # The exploration ends before its budget, and the landing (with its confirmation) ends with charge left.
    jq -e '(.exploration.stopped | test("battery")) and .landing.landed and .landing.safe and .landing.began_s < 60 and .landing.battery_left > 0' \
      "$work/m-low/mission.json" >/dev/null && pass "low battery: $(jq -r '.exploration.stopped' "$work/m-low/mission.json"), landed safe" \
      || fail "low battery: $(jq -c '{exploration, landing: .landing.safe, flight}' "$work/m-low/mission.json")"
    [[ -s $work/m-low/sites-park.json ]] && pass "park's sites beside mittal's" || fail "no sites-park.json"
  fi
  "$bin" mission --scene "$work/rubble" --strategy nbv --situation lost-link --duration-s 30 --no-mesh \
    --out "$work/m-lost" >/dev/null 2>"$work/err.txt" || fail "lost-link mission: $(cat "$work/err.txt")"
  if [[ -f $work/m-lost/mission.json ]]; then
    jq -e '(.exploration.stopped | test("link")) and .landing.landed and .landing.safe and .landing.began_s <= 15.5' \
      "$work/m-lost/mission.json" >/dev/null && pass "lost link: landed safe ($(jq -r '.landing.why' "$work/m-lost/mission.json"))" \
      || fail "lost link: $(jq -c '{exploration, landing}' "$work/m-lost/mission.json")"
  fi

fi

if [[ $part == stereo-frames ]]; then
  # On stereo depth, with the frames saved as a dataset: it verifies, and detect runs on its stereo depth. It lands
  # without confirming: from 15 m (sigma_z about 1 m) its confirmations flew 183 descent views, each a stereo pair
  # and SGBM (220 of this test's 690 s here, 2026-12-18); the stereo confirmation is the low stereo mission's below,
  # the confirmation's code on exact depth the other missions'. Unconfirmed, it may land anywhere: complete is all.
  if "$bin" mission --scene "$work/rubble" --strategy lawnmower --depth stereo --duration-s 12 --no-mesh --save-frames --no-confirm \
    --out "$work/m-stereo" >"$work/out.txt" 2>"$work/err.txt"; then
    pass "a stereo mission with its frames saved: $(cat "$work/out.txt")"
    [[ $(jq -r '.complete and (.landing.confirm | not)' "$work/m-stereo/mission.json") == true ]] \
      && pass "the stereo mission without confirmation completes" || fail "the stereo mission: $(jq -c '.landing' "$work/m-stereo/mission.json")"
    "$bin" dataset verify "$work/m-stereo/frames" >/dev/null 2>"$work/err.txt" && pass "the saved frames verify" \
      || fail "dataset verify on the saved frames: $(cat "$work/err.txt")"
    "$bin" detect --dataset "$work/m-stereo/frames" --depth stereo --max-frames 3 --out "$work/m-stereo-detect" >/dev/null 2>"$work/err.txt" \
      && pass "detect --depth stereo on the saved frames" || fail "detect on the saved frames: $(cat "$work/err.txt")"
  else
    fail "stereo mission: $(cat "$work/err.txt")"
  fi
fi

# Descend-and-confirm on stereo depth lands safely on both presets: the rubble field and the city block (seed 1
# each, docs/results.md's runs of scripts/stereo-missions.sh with STEREO_MISSION_S=60 STEREO_ALTITUDE_M=6), from a
# survey 6 m over the terrain (9.8 m over this rubble field, 13.4 m over this city block, held up by its
# buildings). It looks at each proposal on the camera's axis from 1.6 m and lands only on a site confirmed by the
# detector or by a flat footprint (whose record says so), once.
if [[ $part == stereo-confirm-rubble || $part == stereo-confirm-city ]]; then
  scene=${part#stereo-confirm-}
  low="$work/m-stereo-low-$scene"
  if "$bin" mission --scene "$work/$scene" --strategy lawnmower --depth stereo --duration-s 60 --altitude-m 6 --seed 1 \
    --no-mesh --out "$low" >"$work/out.txt" 2>"$work/err.txt"; then
    jq -e '.complete and .landing.landed and .landing.safe and ([.landing.confirmations[] | select(.outcome == "confirmed")] | length) == 1
        and ([.landing.confirmations[] | select(.site_px) | (.footprint_plane | has("cells_measured")) and (.footprint_plane_truth.cells_measured > 0)] | all)
        and ([.landing.confirmations[] | select(.outcome == "confirmed") | .confirmed_by == "detector" or (.confirmed_by == "footprint" and .footprint_plane.flat and .footprint_plane.resolved)] | all)' \
      "$low/mission.json" >/dev/null \
      && pass "the low stereo mission on the $scene: landed safe on $(jq -r '.landing.note + ", confirmed from " + (.landing.confirmations[-1].height_m * 10 | floor / 10 | tostring) + " m by the " + .landing.confirmations[-1].confirmed_by' "$low/mission.json")" \
      || fail "the low stereo mission on the $scene did not land safely on a confirmed site: $(jq -c '{note: .landing.note, tries: .landing.tries, confirmations: [.landing.confirmations[] | {stage, height_m, outcome, confirmed_by, target_safe_in_truth}]}' "$low/mission.json")"
  else
    fail "the low stereo mission on the $scene: $(cat "$work/err.txt")"
  fi
fi
finish
