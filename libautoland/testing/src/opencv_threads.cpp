// Linked into the core's test programs: AUTOLAND_TEST_OPENCV_THREADS=N sets OpenCV's thread count before any
// test runs (0 = OpenCV runs everything on the calling thread). The arm64 toolchain's emulator sets it to 0:
// under qemu-user 7.2 (Debian 12) oneTBB, OpenCV's parallel backend there, hangs in a bare tbb::parallel_for,
// while on real aarch64 hardware it does not (docs/onboard.md).
#include <opencv2/core.hpp>

#include <cstdlib>

namespace {

const bool kApplied = [] {
  if (const char* v = std::getenv("AUTOLAND_TEST_OPENCV_THREADS")) cv::setNumThreads(std::atoi(v));
  return true;
}();

}  // namespace
