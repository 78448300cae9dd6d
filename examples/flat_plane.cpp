// The smallest program against the installed library (find_package(autoland COMPONENTS core)): the paper's detector
// on the depth a nadir camera 12 m over a level plane sees. A level plane is landable everywhere: it must give landing
// candidates. Usage: flat_plane
#include <autoland/config.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/pose.hpp>

#include <cstdlib>
#include <iostream>

int main() {
  // Under qemu-user the arm64 test sets this to 0 (oneTBB, OpenCV's parallel backend, hangs there).
  if (const char* v = std::getenv("AUTOLAND_TEST_OPENCV_THREADS")) cv::setNumThreads(std::atoi(v));
  const autoland::PinholeCamera camera = autoland::PinholeCamera::defaultCamera();
  cv::Mat depth(camera.height, camera.width, CV_32FC1, cv::Scalar(12.0f));
  const Eigen::Isometry3d T_W_C = autoland::cameraPoseFromMount({0.0, 0.0, 12.0}, 0.0, 0.0);
  autoland::MittalDetector detector(autoland::MittalParams::sim());
  const auto result = detector.detect(depth, camera, T_W_C);
  std::cout << "autoland " << AUTOLAND_VERSION_STRING << " candidates=" << result.candidates.size()
            << "\n";
  return result.candidates.empty() ? 1 : 0;
}
