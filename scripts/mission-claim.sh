#!/usr/bin/env bash
# The exploration claim (docs/results.md, "Exploration"): next-best-view, lawn-mower and frontier exploration on both
# presets over seeds (scene seed = mission seed), the time until the unmapped share u falls to 0.5 and 0.1 and u at
# the end, with a 95 % t interval over the seeds. Usage: scripts/mission-claim.sh OUT [AUTOLAND]
# Budgets: rubble-field 120 s, city-block 180 s simulated (CLAIM_RUBBLE_S, CLAIM_CITY_S); CLAIM_SEEDS (default
# "1 2 3"), CLAIM_STRATEGIES (default "nbv lawnmower frontier"), CLAIM_JOBS missions side by side (default 2).
# Each mission: OUT/<preset>-<seed>/<strategy>/mission.json (a finished one is not flown again).
set -euo pipefail
out=${1:?usage: mission-claim.sh OUT [AUTOLAND]}
bin=${2:-build/dev/tools/autoland}
rubble_s=${CLAIM_RUBBLE_S:-120}
city_s=${CLAIM_CITY_S:-180}
seeds=${CLAIM_SEEDS:-1 2 3}
strategies=${CLAIM_STRATEGIES:-nbv lawnmower frontier}
jobs=${CLAIM_JOBS:-2}
mkdir -p "$out"
for preset in rubble-field city-block; do
  for seed in $seeds; do
    scene="$out/scenes/$preset-$seed"
    [[ -f $scene/scene.ply ]] || "$bin" scene generate --preset "$preset" --seed "$seed" --out "$scene" >/dev/null
  done
done
# The missions, CLAIM_JOBS at a time.
for preset in rubble-field city-block; do
  budget=$rubble_s
  [[ $preset == city-block ]] && budget=$city_s
  for seed in $seeds; do
    for s in $strategies; do
      run="$out/$preset-$seed/$s"
      [[ -f $run/mission.json ]] || echo "$bin mission --scene $out/scenes/$preset-$seed --strategy $s --duration-s $budget --seed $seed --no-mesh --out $run"
    done
  done
done | xargs -P "$jobs" -I{} sh -c '{} >/dev/null'
# One row per run, then mean and 95 % t interval per preset and strategy; a time not reached within the budget counts
# as the budget (a lower bound), and the table says how many.
{
  echo "preset,seed,strategy,t50_s,t10_s,u_end,path_m,landed_safe"
  for preset in rubble-field city-block; do
    for seed in $seeds; do
      for s in $strategies; do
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
    # t(0.975, n - 1) for n = 2 to 31 runs
    split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228 2.201 2.179 2.160 2.145 2.131 2.120 2.110 2.101 2.093 2.086 2.080 2.074 2.069 2.064 2.060 2.056 2.052 2.048 2.045 2.042", t, " ")
    print "preset,strategy,runs,t50_mean_s,t50_ci95,t50_not_reached,t10_mean_s,t10_ci95,t10_not_reached,u_end_mean,u_end_ci95"
    for (k in n) {
      line = k "," n[k]
      tq = (n[k] >= 2 && n[k] <= 31) ? t[n[k] - 1] : 1.96
      for (c = 4; c <= 6; ++c) {
        m = s[k "," c] / n[k]; var = n[k] > 1 ? (q[k "," c] - n[k] * m * m) / (n[k] - 1) : 0; if (var < 0) var = 0
        line = line "," sprintf(c == 6 ? "%.3f" : "%.1f", m) "," sprintf(c == 6 ? "%.3f" : "%.1f", tq * sqrt(var / n[k]))
        if (c < 6) line = line "," (miss[k "," c] + 0)
      }
      print line
    }
  }' "$out/claim.csv" | sort >"$out/claim-summary.csv"
cat "$out/claim-summary.csv"
