// Park et al. 2015: a stereo performance index over candidate windows (docs/baselines.md, section 2).
#include <autoland/base/check.hpp>
#include <autoland/core/nms.hpp>

#include "factory.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::baselines {

const ParamTable<ParkParams>& ParkParams::table() {
  using P = ParkParams;
  static const ParamTable<P> t = [] {
    ParamTable<P> t;
    appendParams<P, CommonParams>(t, CommonParams::table(), [](P& p) -> CommonParams& { return p.common; });
    t.insert(t.end(), {
        {"stride_px", "px", 1, 256, "candidate centres on this grid", [](P& p) -> ParamRef { return &p.stride_px; }},
        {"max_invalid_fraction", "", 0, 1, "windows with more invalid pixels are rejected",
         [](P& p) -> ParamRef { return &p.max_invalid_fraction; }},
        {"sigma_f_m", "m", 1e-9, 1e3, "flatness normaliser (height std)", [](P& p) -> ParamRef { return &p.sigma_f_m; }},
        {"max_deviation_m", "m", 1e-9, 1e3, "reject a window with a height this far from its median",
         [](P& p) -> ParamRef { return &p.max_deviation_m; }},
        {"z_ref_m", "m", 1e-9, 1e5, "depth normaliser", [](P& p) -> ParamRef { return &p.z_ref_m; }},
        {"d_ref_m", "m", 1e-9, 1e5, "distance normaliser (energy)", [](P& p) -> ParamRef { return &p.d_ref_m; }},
        {"w_d", "", 0, 1, "weight of the depth cost", [](P& p) -> ParamRef { return &p.w_d; }},
        {"w_f", "", 0, 1, "weight of the flatness cost", [](P& p) -> ParamRef { return &p.w_f; }},
        {"w_e", "", 0, 1, "weight of the energy cost", [](P& p) -> ParamRef { return &p.w_e; }},
    });
    return t;
  }();
  return t;
}

void ParkParams::validate() const {
  const std::string who = "ParkParams";
  common.validate(who);
  checkParams(*this, table(), who);
  if (std::fabs(w_d + w_f + w_e - 1.0) > 1e-6) throw std::invalid_argument(who + ": w_d + w_f + w_e must be 1");
}

ParkDetector::ParkDetector(const ParkParams& params) : params_(params) { params_.validate(); }

ParamList ParkDetector::params() const { return listParams(params_, ParkParams::table()); }

DetectorOutput ParkDetector::run(const DetectorFrame& frame) {
  const PinholeCamera& cam = frame.camera;
  checkDepthImage(frame.depth_m, cam, "ParkDetector::process");
  cv::Mat clean, valid;
  sanitizeDepth(frame.depth_m, params_.common.range(), clean, valid);
  const ParkParams& p = params_;
  const double reff = p.common.reff();
  const Eigen::Matrix3d R = frame.T_W_C.linear();
  const Eigen::Vector3d t = frame.T_W_C.translation();
  // World height of every pixel (row of R times p_C, plus t_z).
  cv::Mat height(clean.size(), CV_32FC1);
  for (int v = 0; v < cam.height; ++v) {
    const float* d = clean.ptr<float>(v);
    float* h = height.ptr<float>(v);
    for (int u = 0; u < cam.width; ++u) {
      const double z = d[u];
      h[u] = static_cast<float>(R(2, 0) * z * (u - cam.cx) / cam.fx + R(2, 1) * z * (v - cam.cy) / cam.fy + R(2, 2) * z + t.z());
    }
  }
  score_map_.create(clean.size(), CV_32FC1);
  score_map_.setTo(0);
  scored_.clear();
  const int stride = p.stride_px;
  std::vector<float> hs;
  for (int vc = stride / 2; vc < cam.height; vc += stride) {
    for (int uc = stride / 2; uc < cam.width; uc += stride) {
      if (!valid.at<unsigned char>(vc, uc)) continue;
      const double zc = clean.at<float>(vc, uc);
      const int r = static_cast<int>(std::ceil(cam.fx * reff / zc));
      if (uc - r < 0 || vc - r < 0 || uc + r >= cam.width || vc + r >= cam.height) continue;  // leaves the image
      hs.clear();
      int total = 0, invalid = 0;
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          if (du * du + dv * dv > r * r) continue;
          ++total;
          if (!valid.at<unsigned char>(vc + dv, uc + du)) {
            ++invalid;
            continue;
          }
          hs.push_back(height.at<float>(vc + dv, uc + du));
        }
      }
      if (total == 0 || invalid > p.max_invalid_fraction * total || hs.size() < 3) continue;
      double mean = 0;
      for (float h : hs) mean += h;
      mean /= hs.size();
      double var = 0;
      for (float h : hs) var += (h - mean) * (h - mean);
      const double stddev = std::sqrt(var / hs.size());
      std::nth_element(hs.begin(), hs.begin() + hs.size() / 2, hs.end());
      const double median = hs[hs.size() / 2];
      double max_dev = 0;
      for (float h : hs) max_dev = std::max(max_dev, std::fabs(h - median));
      if (max_dev > p.max_deviation_m) continue;
      const Eigen::Vector3d p_W = frame.T_W_C * cam.backProject(uc, vc, zc);
      const double J_f = std::min(1.0, stddev / p.sigma_f_m);
      const double J_d = std::min(1.0, zc / p.z_ref_m);
      const double J_e = std::min(1.0, (p_W - t).norm() / p.d_ref_m);
      const double pi = p.w_d * J_d + p.w_f * J_f + p.w_e * J_e;
      Candidate c;
      c.u = uc;
      c.v = vc;
      c.p_W = p_W;
      c.score = std::min(1.0, std::max(0.0, 1.0 - pi));
      scored_.push_back(c);
      cv::circle(score_map_, cv::Point(uc, vc), std::max(1, stride / 2), cv::Scalar(c.score), -1);
    }
  }
  std::stable_sort(scored_.begin(), scored_.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  DetectorOutput out;
  out.candidates = suppressNearbyByScore(scored_, 2.0 * reff, static_cast<std::size_t>(p.common.max_sites));
  out.maps = {{"PI_score", score_map_}};
  out.decision_map = 0;
  out.valid = valid;
  return out;
}

DetectorInfo parkDetectorInfo() {
  DetectorInfo i;
  i.name = "park";
  i.description = "Park et al. 2015: stereo performance index over candidate windows";
  i.presets = defaultPresetOnly();
  i.tuning_grid = {{"sigma_f_m", {0.03, 0.05, 0.1}}, {"max_deviation_m", {0.05, 0.1}}};
  i.colour_rgb = {255, 40, 40};
  i.colour_hex = "#e53935";
  i.params = paramDocs(ParkParams(), ParkParams::table());
  i.factory = [](const DetectorConfig& c) -> std::unique_ptr<Detector> {
    return std::make_unique<ParkDetector>(paramsFromConfig<ParkParams>(c, "park"));
  };
  return i;
}

}  // namespace autoland::baselines
