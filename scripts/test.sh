#!/usr/bin/env bash
# The README's test command: installs what the build needs, builds, runs the tests of the chosen tiers (every test
# carries one tier label, docs/testing.md: unit, a library function in seconds; integration, a command or a service
# end to end in about a minute at most; slow, long sweeps, missions and kill loops).
# Usage: scripts/test.sh [PRESET] [--all | --tier TIER[,TIER...]]
#   PRESET: dev (default) builds everything; onboard builds and tests the core only; arm64 cross-builds the onboard
#     preset for aarch64, runs its tests under qemu and compares the detector's outputs with x86-64's; asan builds
#     everything with clang, AddressSanitizer and UBSan.
#   Tiers: dev runs unit and integration unless told (--all adds slow; --tier unit runs one tier). The asan preset
#     runs, unless told, the unit tier (the fuzz targets' corpora and regressions among it) and the tests labelled
#     sanitize: the hostile inputs and the smallest end-to-end case of each command. onboard and arm64 run all
#     they build.
# With AUTOLAND_TEST_BRIEF=1 (CI sets it) ctest's whole output goes to build/PRESET/ctest.log and the terminal shows
# only what matters in a long log's tail: every failure with its output, each test that took 60 s or more, every
# 25th result and the summary.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=dev
tiers=
while (($#)); do
  case $1 in
    --all) tiers=unit,integration,slow ;;
    --tier)
      [[ $# -ge 2 ]] || { echo "test.sh: --tier needs a tier (unit, integration or slow, or several joined by commas)" >&2; exit 2; }
      tiers=$2
      shift
      ;;
    --tier=*) tiers=${1#--tier=} ;;
    dev | onboard | arm64 | asan) preset=$1 ;;
    -h | --help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "test.sh: unknown argument '$1' (a preset: dev, onboard, arm64, asan; or --all, --tier TIER)" >&2; exit 2 ;;
  esac
  shift
done
IFS=, read -r -a tier_list <<<"$tiers"
for t in "${tier_list[@]}"; do
  [[ $t == unit || $t == integration || $t == slow ]] ||
    { echo "test.sh: unknown tier '$t' (unit, integration, slow)" >&2; exit 2; }
done
# ctest's label filter: a test runs when one of its labels matches.
select=()
if [[ -n $tiers ]]; then
  select=(-L "^(${tiers//,/|})\$")
elif [[ $preset == dev ]]; then
  select=(-L '^(unit|integration)$')
elif [[ $preset == asan ]]; then
  select=(-L '^(unit|sanitize)$')
fi
case $preset in
  onboard) scripts/install-deps.sh --onboard ;;
  arm64) scripts/install-deps.sh --arm64 ;;
  asan) scripts/install-deps.sh --sanitize ;;
  *) scripts/install-deps.sh --tests ;;
esac
scripts/build.sh "$preset"
jobs=${AUTOLAND_JOBS:-$(nproc)}
echo "test.sh: preset $preset, tests: ${select[*]:-all}"
if [[ ${AUTOLAND_TEST_BRIEF:-0} == 1 ]]; then
  log=build/$preset/ctest.log
  echo "test.sh: ctest's whole output in $log"
  # A shell loop, not awk: Debian's mawk reads a pipe in blocks and would hold the lines back.
  ctest --preset "$preset" "${select[@]}" --output-on-failure -j "$jobs" 2>&1 | tee "$log" | while IFS= read -r line; do
    [[ $line =~ ^\ *Start\ +[0-9]+: ]] && continue
    if [[ $line =~ ^\ *([0-9]+)/[0-9]+\ Test.*\ Passed\ +([0-9]+)\.[0-9]+\ sec$ ]] &&
      ((BASH_REMATCH[2] < 60 && BASH_REMATCH[1] % 25 != 0)); then
      continue
    fi
    printf '%s\n' "$line"
  done
else
  ctest --preset "$preset" "${select[@]}" --output-on-failure -j "$jobs"
fi
if [[ $preset == arm64 ]]; then
  # The detector's outputs on the analytic worlds, aarch64 (under qemu) against x86-64 (docs/onboard.md).
  # The x86-64 side is built from the same sources every time (an earlier build's binary would compare old code).
  cmake --preset onboard >/dev/null
  cmake --build --preset onboard -j "$jobs" --target detector_digest
  scripts/compare-digests.sh build/onboard/libautoland/core/test/detector_digest build/arm64/libautoland/core/test/detector_digest
fi
