#!/usr/bin/env bash
# The README's test command: installs what the build needs, builds everything, runs every test.
# Usage: scripts/test.sh [PRESET]   (dev by default; onboard builds and tests the core only; arm64 cross-builds
# the onboard preset for aarch64, runs its tests under qemu and compares the detector's outputs with x86-64;
# asan builds everything with clang, AddressSanitizer and UBSan and runs the whole suite, the fuzz targets'
# corpora among it)
# With AUTOLAND_TEST_BRIEF=1 (CI sets it) ctest's whole output goes to build/PRESET/ctest.log and the terminal shows
# only what matters in a long log's tail: every failure with its output, each test that took 60 s or more, every
# 25th result and the summary.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-dev}
case $preset in
  onboard) scripts/install-deps.sh --onboard ;;
  arm64) scripts/install-deps.sh --arm64 ;;
  asan) scripts/install-deps.sh --sanitize ;;
  *) scripts/install-deps.sh --tests ;;
esac
scripts/build.sh "$preset"
jobs=${AUTOLAND_JOBS:-$(nproc)}
if [[ ${AUTOLAND_TEST_BRIEF:-0} == 1 ]]; then
  log=build/$preset/ctest.log
  echo "test.sh: ctest's whole output in $log"
  # A shell loop, not awk: Debian's mawk reads a pipe in blocks and would hold the lines back.
  ctest --preset "$preset" --output-on-failure -j "$jobs" 2>&1 | tee "$log" | while IFS= read -r line; do
    [[ $line =~ ^\ *Start\ +[0-9]+: ]] && continue
    if [[ $line =~ ^\ *([0-9]+)/[0-9]+\ Test.*\ Passed\ +([0-9]+)\.[0-9]+\ sec$ ]] &&
      ((BASH_REMATCH[2] < 60 && BASH_REMATCH[1] % 25 != 0)); then
      continue
    fi
    printf '%s\n' "$line"
  done
else
  ctest --preset "$preset" --output-on-failure -j "$jobs"
fi
if [[ $preset == arm64 ]]; then
  # The detector's outputs on the analytic worlds, aarch64 (under qemu) against x86-64 (docs/onboard.md).
  # The x86-64 side is built from the same sources every time (an earlier build's binary would compare old code).
  cmake --preset onboard >/dev/null
  cmake --build --preset onboard -j "$jobs" --target detector_digest
  scripts/compare-digests.sh build/onboard/libautoland/test/detector_digest build/arm64/libautoland/test/detector_digest
fi
