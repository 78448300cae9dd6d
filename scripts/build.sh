#!/usr/bin/env bash
# Configures and builds one CMake preset (default: dev). Used by demo.sh and test.sh, which install the same
# packages first (scripts/install-deps.sh --tests), so that the test command after the demo finds the build the
# demo configured and rebuilds nothing.
# Compiler cache: with ccache installed (install-deps.sh installs it) every compile goes through it, with the paths
# under this checkout made relative (CCACHE_BASEDIR) and the working directory left out of the hash, so that a clone in
# another folder hits what this one compiled. AUTOLAND_CCACHE=0 builds without it.
# Usage: scripts/build.sh [PRESET]
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-dev}
jobs=${AUTOLAND_JOBS:-$(nproc)}
launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=
if [[ ${AUTOLAND_CCACHE:-1} != 0 ]] && command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=true CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-include_file_mtime,include_file_ctime,time_macros}
  launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=ccache
fi
cmake --preset "$preset" "$launcher" -DCMAKE_C_COMPILER_LAUNCHER="${launcher#*=}" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
