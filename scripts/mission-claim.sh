#!/usr/bin/env bash
# The exploration claim (docs/results.md, "Exploration"): next-best-view, lawn-mower and frontier exploration on both
# presets over seeds (scene seed = mission seed), the time until the unmapped share u falls to 0.5 and 0.1 and u at
# the end, the time to the first site resolved safe and to a safe touchdown, with a 95 % t interval over the seeds.
# Usage: scripts/mission-claim.sh OUT [AUTOLAND]
# Budgets: rubble-field 120 s, city-block 180 s simulated (CLAIM_RUBBLE_S, CLAIM_CITY_S); CLAIM_SEEDS (default
# "1 2 3"), CLAIM_STRATEGIES (default "nbv lawnmower frontier"), CLAIM_OBJECTIVES (default "volume"; "volume landing"
# flies each strategy for both), CLAIM_DEPTH (default truth; stereo), CLAIM_METHODS (default mittal; mittal+map lands
# on the terrain map), CLAIM_JOBS missions side by side (default 2).
# Each mission: OUT/<preset>-<seed>/<strategy>[-<objective> unless volume]/mission.json (a finished one is not flown
# again).
set -euo pipefail
out=${1:?usage: mission-claim.sh OUT [AUTOLAND]}
bin=${2:-build/dev/tools/autoland}
rubble_s=${CLAIM_RUBBLE_S:-120}
city_s=${CLAIM_CITY_S:-180}
seeds=${CLAIM_SEEDS:-1 2 3}
strategies=${CLAIM_STRATEGIES:-nbv lawnmower frontier}
objectives=${CLAIM_OBJECTIVES:-volume}
depth=${CLAIM_DEPTH:-truth}
methods=${CLAIM_METHODS:-mittal}
jobs=${CLAIM_JOBS:-2}
mkdir -p "$out"
for preset in rubble-field city-block; do
  for seed in $seeds; do
    scene="$out/scenes/$preset-$seed"
    [[ -f $scene/scene.ply ]] || "$bin" scene generate --preset "$preset" --seed "$seed" --out "$scene" >/dev/null
  done
done
run_dir() { [[ $3 == volume ]] && echo "$out/$1/$2" || echo "$out/$1/$2-$3"; }
# The missions, CLAIM_JOBS at a time.
for preset in rubble-field city-block; do
  budget=$rubble_s
  [[ $preset == city-block ]] && budget=$city_s
  for seed in $seeds; do
    for s in $strategies; do
      for o in $objectives; do
        run=$(run_dir "$preset-$seed" "$s" "$o")
        [[ -f $run/mission.json ]] || echo "$bin mission --scene $out/scenes/$preset-$seed --strategy $s --objective $o --depth $depth --methods $methods --duration-s $budget --seed $seed --no-mesh --out $run"
      done
    done
  done
done | xargs -P "$jobs" -I{} sh -c '{} >/dev/null'
# One row per run, then mean and 95 % t interval per preset, strategy and objective; a time not reached counts as a
# lower bound, and the table says how many: the budget for t50 and t10, the whole flight (its landing included) for
# the first safe site and the safe touchdown.
{
  echo "preset,seed,strategy,objective,t50_s,t10_s,u_end,t_first_safe_s,t_safe_touchdown_s,path_m,landed_safe,first_safe_in_truth,flight_s"
  for preset in rubble-field city-block; do
    for seed in $seeds; do
      for s in $strategies; do
        for o in $objectives; do
          jq -r --arg p "$preset" --arg seed "$seed" --arg o "$o" '[$p, $seed, .strategy, $o, (.exploration.t50_s // "none"),
            (.exploration.t10_s // "none"), .exploration.u_end, (.objective.t_first_safe_s // "none"),
            (.objective.t_safe_touchdown_s // "none"), .flight.path_m, .landing.safe, (.objective.first_safe_in_truth // "none"),
            .flight.flight_s] | @csv' \
            "$(run_dir "$preset-$seed" "$s" "$o")/mission.json"
        done
      done
    done
  done
} | tr -d '"' >"$out/claim.csv"
awk -F, -v rubble="$rubble_s" -v city="$city_s" 'NR > 1 {
    k = $1 "," $3 "," $4; budget = ($1 == "city-block") ? city : rubble
    for (c = 5; c <= 9; ++c) { v = $c; if (v == "none") { v = (c >= 8) ? $13 : budget; miss[k "," c]++ } s[k "," c] += v; q[k "," c] += v * v }
    n[k]++
  } END {
    # t(0.975, n - 1) for n = 2 to 31 runs
    split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228 2.201 2.179 2.160 2.145 2.131 2.120 2.110 2.101 2.093 2.086 2.080 2.074 2.069 2.064 2.060 2.056 2.052 2.048 2.045 2.042", t, " ")
    print "preset,strategy,objective,runs,t50_mean_s,t50_ci95,t50_not_reached,t10_mean_s,t10_ci95,t10_not_reached,u_end_mean,u_end_ci95,first_safe_mean_s,first_safe_ci95,first_safe_not_reached,safe_touchdown_mean_s,safe_touchdown_ci95,safe_touchdown_not_reached"
    for (k in n) {
      line = k "," n[k]
      tq = (n[k] >= 2 && n[k] <= 31) ? t[n[k] - 1] : 1.96
      for (c = 5; c <= 9; ++c) {
        m = s[k "," c] / n[k]; var = n[k] > 1 ? (q[k "," c] - n[k] * m * m) / (n[k] - 1) : 0; if (var < 0) var = 0
        line = line "," sprintf(c == 7 ? "%.3f" : "%.1f", m) "," sprintf(c == 7 ? "%.3f" : "%.1f", tq * sqrt(var / n[k]))
        if (c != 7) line = line "," (miss[k "," c] + 0)
      }
      print line
    }
  }' "$out/claim.csv" | sort >"$out/claim-summary.csv"
cat "$out/claim-summary.csv"
