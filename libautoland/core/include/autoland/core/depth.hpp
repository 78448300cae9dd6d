// Depth images: planar depth z_C in metres as CV_32FC1, held as cv::Mat headers that view the caller's
// memory (no copies). A pixel is valid when its depth is finite, above min_range_m and at most
// max_range_m; NaN, inf, 0 and negative values are invalid and are skipped, never an error.
#pragma once

#include <autoland/core/camera.hpp>

#include <opencv2/core.hpp>

#include <cmath>
#include <string>

namespace autoland {

struct DepthRange {
  double min_range_m = 0.05;  // nearer than this is treated as no measurement
  double max_range_m = 60.0;  // farther than this is treated as no measurement
};

inline bool isValidDepth(float z_m, const DepthRange& range) {
  return std::isfinite(z_m) && z_m > range.min_range_m && z_m <= range.max_range_m;
}

// Checks that depth is a CV_32FC1 image of the camera's size; throws std::invalid_argument starting with
// `who` and naming the size or type found. Pixel values are never checked here.
void checkDepthImage(const cv::Mat& depth_m, const PinholeCamera& camera, const std::string& who);

// valid (CV_8UC1, 255 = valid) and clean_m (CV_32FC1, invalid pixels set to 0) from raw depth.
// Returns the number of valid pixels.
int sanitizeDepth(const cv::Mat& depth_m, const DepthRange& range, cv::Mat& clean_m, cv::Mat& valid);

}  // namespace autoland
