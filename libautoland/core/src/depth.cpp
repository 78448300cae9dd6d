#include <autoland/core/depth.hpp>

#include <stdexcept>

namespace autoland {

void checkDepthImage(const cv::Mat& depth_m, const PinholeCamera& camera, const std::string& who) {
  if (depth_m.empty()) throw std::invalid_argument(who + ": depth image is empty");
  if (depth_m.type() != CV_32FC1) {
    throw std::invalid_argument(who + ": depth must be CV_32FC1 (float metres), got type " +
                                std::to_string(depth_m.type()) + " with " +
                                std::to_string(depth_m.channels()) + " channel(s)");
  }
  if (depth_m.cols != camera.width || depth_m.rows != camera.height) {
    throw std::invalid_argument(who + ": depth is " + std::to_string(depth_m.cols) + "x" +
                                std::to_string(depth_m.rows) + ", the camera is " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
}

int sanitizeDepth(const cv::Mat& depth_m, const DepthRange& range, cv::Mat& clean_m, cv::Mat& valid) {
  clean_m.create(depth_m.size(), CV_32FC1);
  valid.create(depth_m.size(), CV_8UC1);
  const float lo = static_cast<float>(range.min_range_m);
  const float hi = static_cast<float>(range.max_range_m);
  int count = 0;
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* d = depth_m.ptr<float>(v);
    float* c = clean_m.ptr<float>(v);
    unsigned char* m = valid.ptr<unsigned char>(v);
    for (int u = 0; u < depth_m.cols; ++u) {
      // NaN fails both comparisons; +inf fails the upper one.
      const bool ok = d[u] > lo && d[u] <= hi;
      c[u] = ok ? d[u] : 0.0f;
      m[u] = ok ? 255 : 0;
      count += ok;
    }
  }
  return count;
}

}  // namespace autoland
