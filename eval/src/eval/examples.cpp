// The report's example frames (examples.hpp).
#include "examples.hpp"

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/io/pictures.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace autoland::eval {

namespace fs = std::filesystem;

std::set<std::pair<std::string, std::string>> chooseExamples(
    const std::vector<std::pair<std::string, std::vector<io::FrameRecord>>>& scenes, int count) {
  std::set<std::pair<std::string, std::string>> chosen;
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [scene, frames] : scenes) {
      if (static_cast<int>(chosen.size()) >= count || frames.empty()) continue;
      const auto cmp = [](const io::FrameRecord& a, const io::FrameRecord& b) { return a.tilt_deg < b.tilt_deg; };
      const io::FrameRecord& f = pass == 0 ? *std::min_element(frames.begin(), frames.end(), cmp)
                                           : *std::max_element(frames.begin(), frames.end(), cmp);
      chosen.insert({scene, f.frame_id});
    }
  }
  return chosen;
}

cv::Mat baseBgr(const cv::Mat& rgb, const cv::Mat& depth) {
  cv::Mat bgr;
  if (!rgb.empty()) {
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    return bgr;
  }
  cv::Mat grey;
  cv::Mat d = depth.clone();
  cv::patchNaNs(d, 0.0);
  double lo = 0, hi = 1;
  cv::minMaxLoc(d, &lo, &hi);
  d.convertTo(grey, CV_8UC1, hi > 0 ? 255.0 / hi : 1.0);
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

cv::Mat truthOverlay(const cv::Mat& bgr, const cv::Mat& mask, const cv::Mat& judged) {
  cv::Mat overlay = bgr.clone();
  overlay.setTo(cv::Scalar(40, 40, 40), judged == 0);
  const cv::Mat green(bgr.size(), CV_8UC3, cv::Scalar(60, 200, 60)), red(bgr.size(), CV_8UC3, cv::Scalar(60, 60, 200));
  cv::Mat blend;
  cv::addWeighted(bgr, 0.4, green, 0.6, 0.0, blend);
  blend.copyTo(overlay, mask);
  cv::addWeighted(bgr, 0.5, red, 0.5, 0.0, blend);
  blend.copyTo(overlay, (judged != 0) & (mask == 0));
  return overlay;
}

void markSite(cv::Mat& bgr, const Candidate& c, const Eigen::Isometry3d& T_W_C, const PinholeCamera& camera, double radius_m,
              const std::string& method) {
  const Eigen::Vector3d p_C = T_W_C.inverse() * c.p_W;
  if (!(p_C.z() > 0.1)) return;
  const Eigen::Vector2d uv = camera.project(p_C);
  const cv::Point at(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
  if (at.x < 0 || at.y < 0 || at.x >= bgr.cols || at.y >= bgr.rows) return;
  const double z = std::max(0.5, p_C.z());
  const int r = std::max(4, static_cast<int>(std::lround(camera.fx * radius_m / z)));
  const cv::Scalar rgb = methodColour(method);
  const cv::Scalar colour(rgb[2], rgb[1], rgb[0]);
  cv::circle(bgr, at, r + 3, cv::Scalar(0, 0, 0), 5, cv::LINE_AA);
  cv::circle(bgr, at, r + 3, colour, 3, cv::LINE_AA);
  cv::drawMarker(bgr, at, colour, cv::MARKER_CROSS, 10, 2);
}

std::vector<unsigned char> encodeJpeg(const cv::Mat& bgr, int width) {
  cv::Mat small;
  cv::resize(bgr, small, cv::Size(width, bgr.rows * width / bgr.cols), 0, 0, cv::INTER_AREA);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".jpg", small, bytes, {cv::IMWRITE_JPEG_QUALITY, 88})) throw IoError("JPEG encoding failed");
  return bytes;
}

fs::path exampleDir(const fs::path& shard_dir, const std::string& scene, const std::string& frame_id) {
  return shard_dir / "examples" / scene / frame_id;
}

fs::path exampleMapPath(const fs::path& dir, std::size_t entry, std::size_t k) {
  return dir / ("entry" + std::to_string(entry) + "-map" + std::to_string(k) + ".jpg");
}

namespace {

void writeBytes(const fs::path& path, const std::vector<unsigned char>& bytes) { writeFileAtomic(path, bytes.data(), bytes.size()); }

}  // namespace

void writeExampleFrame(const fs::path& dir, const DetectorFrame& frame, const cv::Mat& mask, const cv::Mat& judged) {
  const cv::Mat base = baseBgr(frame.rgb, frame.depth_m);
  io::writePng(dir / "base.png", base);
  writeBytes(dir / "truth.jpg", encodeJpeg(truthOverlay(base, mask, judged)));
}

std::vector<std::string> writeExampleMaps(const fs::path& dir, std::size_t entry, const DetectorOutput& out, const cv::Mat& input_depth) {
  const cv::Mat valid = out.valid.empty() ? cv::Mat(input_depth > 0) : out.valid;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < out.maps.size(); ++k) {
    writeBytes(exampleMapPath(dir, entry, k), encodeJpeg(io::colourizeMap(out.maps[k].map, valid)));
    names.push_back(out.maps[k].name);
  }
  return names;
}

cv::Mat readExampleBase(const fs::path& dir) {
  cv::Mat base = cv::imread((dir / "base.png").string(), cv::IMREAD_COLOR);
  if (base.empty()) throw IoError((dir / "base.png").string() + ": missing or not a picture");
  return base;
}

std::vector<unsigned char> readPictureBytes(const fs::path& path) {
  const std::string t = readTextFile(path);
  return std::vector<unsigned char>(t.begin(), t.end());
}

}  // namespace autoland::eval
