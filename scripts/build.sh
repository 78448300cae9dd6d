#!/usr/bin/env bash
# Configures and builds one CMake preset (default: dev). Used by demo.sh and test.sh.
# Usage: scripts/build.sh [PRESET]
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-dev}
jobs=${AUTOLAND_JOBS:-$(nproc)}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
