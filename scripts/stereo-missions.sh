#!/usr/bin/env bash
# Missions on stereo depth (docs/results.md, "Detection that knows its sensor"): both scene presets, three seeds
# (scene seed = mission seed), descend-and-confirm against landing straight on the best cluster, the lawn-mower
# for a short budget. Writes OUT/stereo-missions.csv: one row per run (landed, safe in the truth, the landing's
# time from its start to touchdown, confirmations and how many confirmed, the clusters among the 20 best that
# are safe in the truth). Usage: scripts/stereo-missions.sh OUT [AUTOLAND]
# Budget: STEREO_MISSION_S simulated seconds (30); city-block scenes are STEREO_CITY_SIZE m (70); the survey's
# altitude above the terrain STEREO_ALTITUDE_M (15, the mission's default; raised to clear the box's tallest
# geometry); the detectors STEREO_METHODS (mittal; the first lands: mittal+map for the terrain map, whose
# confirmations are then by "map" where a resolved-safe site near the target confirms); STEREO_CONFIRM_LOOKS looks
# at the confirmation height (1); STEREO_CONFIRM the runs ("on off").
set -euo pipefail
out=${1:?usage: stereo-missions.sh OUT [AUTOLAND]}
bin=${2:-build/dev/tools/autoland}
budget=${STEREO_MISSION_S:-30}
city_size=${STEREO_CITY_SIZE:-70}
altitude=${STEREO_ALTITUDE_M:-15}
methods=${STEREO_METHODS:-mittal}
looks=${STEREO_CONFIRM_LOOKS:-1}       # looks at the confirmation height (mission --confirm-looks)
confirms=${STEREO_CONFIRM:-on off}     # the runs: descend-and-confirm on, off
mkdir -p "$out"
echo "preset,seed,confirm,flight_altitude_z,landed,safe,landing_s,confirmations,confirmed,confirmed_by_map,safe_clusters_of_20,clusters,note" >"$out/stereo-missions.csv"
for preset in rubble-field city-block; do
  for seed in 1 2 3; do
    scene="$out/scenes/$preset-$seed"
    size=()
    [[ $preset == city-block ]] && size=(--size "$city_size")
    [[ -f $scene/scene.ply ]] || "$bin" scene generate --preset "$preset" --seed "$seed" "${size[@]}" --out "$scene" >/dev/null
    for confirm in $confirms; do
      run="$out/$preset-$seed-confirm-$confirm"
      flag=()
      [[ $confirm == off ]] && flag=(--no-confirm)
      [[ -f $run/mission.json ]] || "$bin" mission --scene "$scene" --strategy lawnmower --depth stereo --duration-s "$budget" \
        --seed "$seed" --altitude-m "$altitude" --methods "$methods" --confirm-looks "$looks" --no-mesh "${flag[@]}" --out "$run" >/dev/null
      jq -r --arg p "$preset" --arg s "$seed" --arg c "$confirm" '[$p, $s, $c, .box.flight_altitude_z, .landing.landed, .landing.safe,
          (if .landing.landed then (.flight.flight_s - .landing.began_s) else "none" end),
          (.landing.confirmations | length), ([.landing.confirmations[] | select(.outcome == "confirmed")] | length),
          ([.landing.confirmations[] | select(.confirmed_by == "map")] | length),
          ([.clusters_best_first[] | select(.safe_in_truth)] | length), (.clusters_best_first | length), .landing.note] | @csv' "$run/mission.json" \
        >>"$out/stereo-missions.csv"
    done
  done
done
cat "$out/stereo-missions.csv"
