// The paper's detector on one depth image from a file (find_package(autoland COMPONENTS core), and OpenCV's imgcodecs
// to read it): a 16-bit PNG in millimetres or a float EXR in metres, seen by the conventions' default camera
// (640 x 480, 90 degrees) pointing straight down from a height. Prints the best landing sites, best first, in the
// world frame of the camera's pose.
// Usage: detect_depth_image DEPTH.png|DEPTH.exr HEIGHT_M [SITES]
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/pose.hpp>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

// Planar depth in metres (CV_32FC1, 0 = no measurement) from a 16-bit PNG in millimetres or a float EXR in metres.
cv::Mat readDepth(const std::string& path) {
  const cv::Mat raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw std::runtime_error(path + ": not an image OpenCV reads");
  if (raw.type() == CV_16UC1) {
    cv::Mat m;
    raw.convertTo(m, CV_32FC1, 1e-3);
    return m;
  }
  if (raw.type() == CV_32FC1) return raw;
  throw std::runtime_error(path + ": not a one-channel depth image (16-bit millimetres or float metres)");
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: detect_depth_image DEPTH.png|DEPTH.exr HEIGHT_M [SITES]\n");
    return 2;
  }
  try {
    const cv::Mat depth = readDepth(argv[1]);
    const double height_m = std::stod(argv[2]);
    const std::size_t shown = argc > 3 ? static_cast<std::size_t>(std::stoul(argv[3])) : 5;
    const autoland::PinholeCamera camera = autoland::PinholeCamera::defaultCamera();
    if (depth.cols != camera.width || depth.rows != camera.height) {
      std::fprintf(stderr, "%s: %dx%d, the default camera is %dx%d\n", argv[1], depth.cols, depth.rows, camera.width,
                   camera.height);
      return 1;
    }
    const Eigen::Isometry3d T_W_C = autoland::cameraPoseFromMount({0.0, 0.0, height_m}, 0.0, 0.0);
    autoland::MittalDetector detector(autoland::MittalParams::sim());
    const autoland::MittalResult result = detector.detect(depth, camera, T_W_C);
    std::printf("candidates=%zu\n", result.candidates.size());
    for (std::size_t i = 0; i < std::min(shown, result.candidates.size()); ++i) {
      const autoland::Candidate& c = result.candidates[i];
      std::printf("site %zu: pixel (%d, %d), p_W (%.2f, %.2f, %.2f) m, score %.3f\n", i + 1, c.u, c.v, c.p_W.x(), c.p_W.y(),
                  c.p_W.z(), c.score);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "detect_depth_image: %s\n", e.what());
    return 1;
  }
}
