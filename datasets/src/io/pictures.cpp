#include <autoland/base/files.hpp>
#include <autoland/io/pictures.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace autoland::io {

cv::Mat colourizeMap(const cv::Mat& map01, const cv::Mat& valid) {
  cv::Mat grey, colour;
  map01.convertTo(grey, CV_8UC1, 255.0);
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  if (!valid.empty()) colour.setTo(cv::Scalar(0, 0, 0), valid == 0);
  return colour;
}

cv::Mat drawCandidates(const cv::Mat& rgb, const cv::Mat& depth_m, const PinholeCamera& camera,
                       const std::vector<Candidate>& candidates, double uav_radius_m) {
  cv::Mat canvas;
  if (!rgb.empty()) {
    cv::cvtColor(rgb, canvas, cv::COLOR_RGB2BGR);
  } else {
    // Depth as grey, near bright; invalid black.
    cv::Mat valid = (depth_m > 0.0f) & (depth_m < 1e6f);
    double lo = 0.0, hi = 1.0;
    cv::minMaxLoc(depth_m, &lo, &hi, nullptr, nullptr, valid);
    cv::Mat grey;
    const double span = hi > lo ? hi - lo : 1.0;
    depth_m.convertTo(grey, CV_8UC1, -200.0 / span, 230.0 + 200.0 * lo / span);
    grey.setTo(0, ~valid);
    cv::cvtColor(grey, canvas, cv::COLOR_GRAY2BGR);
  }
  const cv::Scalar cyan(255, 255, 0);  // BGR: the paper's colour for its own sites
  for (std::size_t i = candidates.size(); i-- > 0;) {
    const Candidate& c = candidates[i];
    const float z = depth_m.at<float>(c.v, c.u);
    const int r = std::max(2, static_cast<int>(std::lround(camera.fx * uav_radius_m / std::max(z, 1e-3f))));
    cv::circle(canvas, cv::Point(c.u, c.v), r, cyan, i == 0 ? 3 : 1, cv::LINE_AA);
    if (i == 0) cv::drawMarker(canvas, cv::Point(c.u, c.v), cyan, cv::MARKER_CROSS, 2 * r + 8, 2);
  }
  return canvas;
}

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", image, buf)) throw IoError("cannot encode PNG " + path.string());
  writeFileAtomic(path, buf.data(), buf.size());
}

}  // namespace autoland::io
