#!/usr/bin/env bash
# Installs every Debian package that autoland's build, tests and demo need, with apt-get only.
# Idempotent: packages already present are left as they are. Run as root (or with sudo).
# Usage: scripts/install-deps.sh [--onboard | --tests | --sanitize | --arm64]
#   --onboard: only what autoland::core needs; --tests: everything, ROS 1 and the browser the tests use;
#   --sanitize: --tests and clang with its sanitizer and libFuzzer runtimes (the asan preset, scripts/fuzz.sh);
#   --arm64: the onboard build's arm64 cross toolchain and libraries beside the amd64 ones (multiarch), and qemu
set -euo pipefail

onboard_packages=(
  build-essential cmake ninja-build pkg-config
  ccache                   # the compiler cache scripts/build.sh uses where it is installed
  libeigen3-dev libnanoflann-dev
  libopencv-core-dev libopencv-imgproc-dev
  libgtest-dev libgmock-dev
)
full_packages=(
  "${onboard_packages[@]}"
  libopencv-dev            # OpenCV's CMake package (imgcodecs with OpenEXR, ml, ...)
  nlohmann-json3-dev libcli11-dev libssl-dev
  libbenchmark-dev
  libcgal-dev libgmp-dev libmpfr-dev libassimp-dev   # scenes: hulls, booleans, PLY; glTF and users' meshes
  libgdal-dev              # scenes: elevation rasters (GeoTIFF) and orthophotos as survey sites
  libembree-dev libtbb-dev                            # the ray tracer
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri # the EGL raster backend (Mesa's llvmpipe headless)
  slurmctld slurmd slurm-client munge                 # the single-node Slurm cluster of the scale-out test
  liboctomap-dev libompl-dev libnlopt-cxx-dev         # the landing planner: OctoMap, RRT*, time allocation
  libpcl-dev               # reference normals in benchmarks and tests only, never in core
  libopen3d-dev            # the mission's TSDF mesh (ScalableTSDFVolume, marching cubes)
)

# ROS 1 (Debian's packages): the autoland_detector node, `autoland ros play` and `dataset import-bag`, built by
# the dev preset when found, and the master, launcher, recorder and Python rosbag its test runs against
# (docs/onboard.md). rosbag/bag.h includes pluginlib's headers, packaged here from ROS 2 (pluginlib-dev and
# the headers it includes).
ros_packages=(
  ros-core-dev libroscpp-dev libsensor-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev libnav-msgs-dev
  libdiagnostic-msgs-dev libtf2-ros-dev libcv-bridge-dev libmessage-filters-dev librosbag-dev libroslz4-dev libbz2-dev
  pluginlib-dev libclass-loader-dev librcpputils-dev librcutils-dev libament-index-cpp-dev
  python3-catkin-pkg python3-rosbag python3-roslaunch python3-rosnode python3-rosparam python3-rostopic
)
test_packages=(
  "${full_packages[@]}"
  "${ros_packages[@]}"
  chromium fonts-dejavu-core   # the evaluation report opened headless by its test
  jq                           # metrics.json of sharded and one-process evaluations compared by the tests
  gdal-bin python3-gdal assimp-utils  # other programs' writers: GeoTIFFs by GDAL's tools, a textured OBJ by assimp's exporter
)

# The asan preset: the whole suite under AddressSanitizer and UBSan, and the libFuzzer targets (clang's).
sanitize_packages=(
  "${test_packages[@]}"
  clang-14 libclang-rt-14-dev llvm-14   # llvm-14: llvm-symbolizer, for the reports' stack traces
)

# The arm64 cross build (docs/onboard.md): Debian multiarch. libopencv-dev:arm64 (OpenCVConfig.cmake) cannot
# be installed beside libopencv-dev:amd64; core and imgproc are found by their files instead.
arm64_packages=(
  "${onboard_packages[@]}"
  crossbuild-essential-arm64 qemu-user-static
  libopencv-core-dev:arm64 libopencv-imgproc-dev:arm64 libgtest-dev:arm64
)

packages=("${full_packages[@]}")
case ${1:-} in
  --arm64) packages=("${arm64_packages[@]}") ;;
  --onboard) packages=("${onboard_packages[@]}") ;;
  --tests) packages=("${test_packages[@]}") ;;
  --sanitize) packages=("${sanitize_packages[@]}") ;;
  "") ;;
  *) echo "install-deps: unknown option '$1' (expected --onboard, --tests, --sanitize or --arm64)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  sudo=(sudo)
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
if [[ ${1:-} == --arm64 ]] && ! dpkg --print-foreign-architectures | grep -qx arm64; then
  "${sudo[@]}" dpkg --add-architecture arm64
fi
"${sudo[@]}" apt-get -o DPkg::Lock::Timeout=600 update -qq
"${sudo[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
