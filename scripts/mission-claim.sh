#!/usr/bin/env bash
# The exploration claim (docs/results.md, "Exploration"): next-best-view against lawn-mower on both
# presets and three seeds (scene seed = mission seed), the time until the unmapped share u falls to 0.5
# and 0.1, with a 95 % t interval over the seeds. Usage: scripts/mission-claim.sh OUT [AUTOLAND]
# Budgets: rubble-field 120 s, city-block 180 s simulated (CLAIM_RUBBLE_S, CLAIM_CITY_S).
set -euo pipefail
out=${1:?usage: mission-claim.sh OUT [AUTOLAND]}
bin=${2:-build/dev/tools/autoland}
rubble_s=${CLAIM_RUBBLE_S:-120}
city_s=${CLAIM_CITY_S:-180}
mkdir -p "$out"
for preset in rubble-field city-block; do
  budget=$rubble_s
  [[ $preset == city-block ]] && budget=$city_s
  for seed in 1 2 3; do
    scene="$out/scenes/$preset-$seed"
    [[ -f $scene/scene.ply ]] || "$bin" scene generate --preset "$preset" --seed "$seed" --out "$scene" >/dev/null
    run="$out/$preset-$seed"
    [[ -f $run/mission.json ]] || "$bin" mission --scene "$scene" --strategy both --duration-s "$budget" --seed "$seed" --no-mesh --out "$run"
  done
done
# One row per run, then mean and 95 % t interval (t(0.975, 2) = 4.303) per preset and strategy; a time not
# reached within the budget counts as the budget (a lower bound), and the table says how many.
{
  echo "preset,seed,strategy,t50_s,t10_s,u_end,path_m,landed_safe"
  for preset in rubble-field city-block; do
    for seed in 1 2 3; do
      for s in nbv lawnmower; do
        jq -r --arg p "$preset" --arg seed "$seed" '[$p, $seed, .strategy, (.exploration.t50_s // "none"), (.exploration.t10_s // "none"),
          .exploration.u_end, .flight.path_m, .landing.safe] | @csv' "$out/$preset-$seed/$s/mission.json"
      done
    done
  done
} | tr -d '"' >"$out/claim.csv"
awk -F, -v rubble="$rubble_s" -v city="$city_s" 'NR > 1 {
    k = $1 "," $3; budget = ($1 == "city-block") ? city : rubble
    for (c = 4; c <= 6; ++c) { v = $c; if (v == "none") { v = budget; miss[k "," c]++ } s[k "," c] += v; q[k "," c] += v * v }
    n[k]++
  } END {
    print "preset,strategy,runs,t50_mean_s,t50_ci95,t50_not_reached,t10_mean_s,t10_ci95,t10_not_reached,u_end_mean,u_end_ci95"
    for (k in n) {
      line = k "," n[k]
      for (c = 4; c <= 6; ++c) {
        m = s[k "," c] / n[k]; var = (q[k "," c] - n[k] * m * m) / (n[k] - 1); if (var < 0) var = 0
        line = line "," sprintf("%.1f", m) "," sprintf("%.1f", 4.303 * sqrt(var / n[k]))
        if (c < 6) line = line "," (miss[k "," c] + 0)
      }
      print line
    }
  }' "$out/claim.csv" | sort >"$out/claim-summary.csv"
cat "$out/claim-summary.csv"
