#!/usr/bin/env bash
# The README's test command: installs what the build needs, builds everything, runs every test.
# Usage: scripts/test.sh [PRESET]   (dev by default; onboard builds and tests the core only)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-dev}
if [[ $preset == onboard ]]; then
  scripts/install-deps.sh --onboard
else
  scripts/install-deps.sh --tests
fi
scripts/build.sh "$preset"
ctest --preset "$preset" --output-on-failure -j "${AUTOLAND_JOBS:-$(nproc)}"
