// Park et al. 2015: a stereo performance index over candidate windows (docs/baselines.md, section 2).
#include <autoland/baselines/baselines.hpp>
#include <autoland/core/check.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::baselines {

FieldList ParkParams::fields() {
  FieldList f;
  common.addFields(f);
  f.emplace_back("stride_px", &stride_px);
  f.emplace_back("max_invalid_fraction", &max_invalid_fraction);
  f.emplace_back("sigma_f_m", &sigma_f_m);
  f.emplace_back("max_deviation_m", &max_deviation_m);
  f.emplace_back("z_ref_m", &z_ref_m);
  f.emplace_back("d_ref_m", &d_ref_m);
  f.emplace_back("w_d", &w_d);
  f.emplace_back("w_f", &w_f);
  f.emplace_back("w_e", &w_e);
  return f;
}

void ParkParams::validate() const {
  const std::string who = "ParkParams";
  common.validate(who);
  checkRange(who, "stride_px", stride_px, 1, 256);
  checkRange(who, "max_invalid_fraction", max_invalid_fraction, 0, 1);
  checkPositive(who, "sigma_f_m", sigma_f_m);
  checkPositive(who, "max_deviation_m", max_deviation_m);
  checkPositive(who, "z_ref_m", z_ref_m);
  checkPositive(who, "d_ref_m", d_ref_m);
  checkRange(who, "w_d", w_d, 0, 1);
  checkRange(who, "w_f", w_f, 0, 1);
  checkRange(who, "w_e", w_e, 0, 1);
  if (std::fabs(w_d + w_f + w_e - 1.0) > 1e-6) throw std::invalid_argument(who + ": w_d + w_f + w_e must be 1");
}

ParkDetector::ParkDetector(const ParkParams& params) : params_(params) { params_.validate(); }

ParamList ParkDetector::params() const { return listFields(const_cast<ParkParams&>(params_).fields()); }

DetectorOutput ParkDetector::process(const DetectorFrame& frame) {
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
  const int stride = static_cast<int>(p.stride_px);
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
  out.candidates = greedyNms(scored_, 2.0 * reff, static_cast<int>(p.common.max_sites));
  out.maps = {{"PI_score", score_map_}};
  out.decision_map = 0;
  out.valid = valid;
  return out;
}

}  // namespace autoland::baselines
