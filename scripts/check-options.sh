#!/usr/bin/env bash
# Configures the sensible combinations of the AUTOLAND_BUILD_* options (docs/architecture.md) and checks
# which subcommands each would build; with --build, builds each too (minutes each on 2 cores).
# Usage: scripts/check-options.sh [--build]
set -euo pipefail
cd "$(dirname "$0")/.."
build=0
[[ ${1:-} == --build ]] && build=1
root=build/options
fails=0
check() {  # NAME EXPECTED-SUBCOMMAND ABSENT-SUBCOMMAND CMAKE-ARGS...
  local name=$1 want=$2 absent=$3
  shift 3
  local dir=$root/$name log=$root/$name.log
  mkdir -p "$root"
  if ! cmake --preset dev -B "$dir" -DAUTOLAND_BUILD_BENCHMARKS=OFF "$@" >"$log" 2>&1; then
    echo "check-options: $name: configure failed (see $log)"
    fails=$((fails + 1))
    return
  fi
  local subs
  subs=$(sed -n 's/^-- autoland subcommands: //p' "$log")
  if [[ -n $want && ",$subs," != *", $want,"* && $subs != "$want,"* ]]; then
    echo "check-options: $name: no '$want' among: $subs"
    fails=$((fails + 1))
    return
  fi
  if [[ -n $absent && ",$subs," == *" $absent,"* ]]; then
    echo "check-options: $name: '$absent' is built although its part is off"
    fails=$((fails + 1))
    return
  fi
  if ((build)) && ! cmake --build "$dir" -j "${AUTOLAND_JOBS:-$(nproc)}" >>"$log" 2>&1; then
    echo "check-options: $name: build failed (see $log)"
    fails=$((fails + 1))
    return
  fi
  echo "check-options: $name: ok (subcommands: $subs)"
}
# Everything is the dev preset that scripts/test.sh builds and tests; these are the parts left out.
# Configured two at a time (a configure is mostly waiting on find_package); built one at a time.
if ((build)); then
  check plan-off "train hinzmann" plan -DAUTOLAND_BUILD_PLAN=OFF
  check baselines-off plan "train hinzmann" -DAUTOLAND_BUILD_BASELINES=OFF
  check scenes-off-plan-on plan render -DAUTOLAND_BUILD_SCENES=OFF -DAUTOLAND_BUILD_EVAL=OFF -DAUTOLAND_BUILD_PLAN=ON
else
  results=$(mktemp -d)
  check plan-off "train hinzmann" plan -DAUTOLAND_BUILD_PLAN=OFF >"$results/1" &
  check baselines-off plan "train hinzmann" -DAUTOLAND_BUILD_BASELINES=OFF >"$results/2" &
  wait
  check scenes-off-plan-on plan render -DAUTOLAND_BUILD_SCENES=OFF -DAUTOLAND_BUILD_EVAL=OFF -DAUTOLAND_BUILD_PLAN=ON >"$results/3" &
  wait
  cat "$results"/*
  grep -qv ": ok (" "$results"/* && fails=$((fails + 1))
  rm -rf "$results"
fi
# A combination that cannot work stops at configure time with one line that says what it needs.
if cmake --preset dev -B "$root/eval-without-scenes" -DAUTOLAND_BUILD_SCENES=OFF >"$root/eval-without-scenes.log" 2>&1; then
  echo "check-options: eval without scenes configured (it should say what it needs)"
  fails=$((fails + 1))
elif ! grep -q "AUTOLAND_BUILD_EVAL needs AUTOLAND_BUILD_SCENES" "$root/eval-without-scenes.log"; then
  echo "check-options: eval without scenes failed without saying why"
  fails=$((fails + 1))
else
  echo "check-options: eval-without-scenes: refused as it should be"
fi
((fails == 0))
