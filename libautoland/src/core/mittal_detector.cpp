#include <autoland/core/check.hpp>
#include <autoland/core/costmaps.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/pose.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace autoland {

namespace {

// The names of list() and set(), in the order sites.json shows them.
const std::vector<const char*>& fieldNames() {
  static const std::vector<const char*> names = {
      "c1", "c2", "c3", "c4", "threshold", "uav_radius_m", "theta_th_rad", "max_slope_rad",
      "min_range_m", "max_range_m", "canny_low_m", "canny_high_m", "border_is_edge",
      "normal_window_px", "nms_cell_px", "nms_radius_m", "max_candidates", "dedup_radius_m",
      "cluster_distance_m", "cluster_dz_m", "max_sites"};
  return names;
}

double getField(const MittalParams& p, const std::string& n) {
  if (n == "c1") return p.c1;
  if (n == "c2") return p.c2;
  if (n == "c3") return p.c3;
  if (n == "c4") return p.c4;
  if (n == "threshold") return p.threshold;
  if (n == "uav_radius_m") return p.uav_radius_m;
  if (n == "theta_th_rad") return p.theta_th_rad;
  if (n == "max_slope_rad") return p.max_slope_rad;
  if (n == "min_range_m") return p.range.min_range_m;
  if (n == "max_range_m") return p.range.max_range_m;
  if (n == "canny_low_m") return p.canny_low_m;
  if (n == "canny_high_m") return p.canny_high_m;
  if (n == "border_is_edge") return p.border_is_edge ? 1.0 : 0.0;
  if (n == "normal_window_px") return p.normal_window_px;
  if (n == "nms_cell_px") return p.nms_cell_px;
  if (n == "nms_radius_m") return p.nms_radius_m;
  if (n == "max_candidates") return p.max_candidates;
  if (n == "dedup_radius_m") return p.sites.dedup_radius_m;
  if (n == "cluster_distance_m") return p.sites.cluster_distance_m;
  if (n == "cluster_dz_m") return p.sites.cluster_dz_m;
  if (n == "max_sites") return static_cast<double>(p.sites.max_sites);
  throw std::invalid_argument("MittalParams: unknown parameter '" + n + "'");
}

int toInt(const std::string& n, double value) {
  if (!std::isfinite(value) || value != std::floor(value) || std::fabs(value) > 1e9) {
    throw std::invalid_argument("MittalParams::set: " + n + " must be an integer, got " +
                                std::to_string(value));
  }
  return static_cast<int>(value);
}

}  // namespace

MittalParams MittalParams::sim() { return MittalParams(); }

MittalParams MittalParams::real() {
  MittalParams p;
  p.c1 = 0.15;
  p.c2 = 0.35;
  p.c3 = 0.40;
  p.c4 = 0.10;
  p.threshold = 0.70;
  p.sites.cluster_distance_m = 0.5;
  p.sites.cluster_dz_m = 0.05;
  return p;
}

MittalParams MittalParams::emergency() {
  MittalParams p;
  p.c1 = 0.10;
  p.c2 = 0.10;
  p.c3 = 0.10;
  p.c4 = 0.70;
  p.threshold = 0.70;
  return p;
}

MittalParams MittalParams::preset(const std::string& name) {
  if (name == "sim" || name.empty()) return sim();
  if (name == "real") return real();
  if (name == "emergency") return emergency();
  throw std::invalid_argument("MittalParams::preset: unknown preset '" + name +
                              "' (expected sim, real or emergency)");
}

void MittalParams::setUavRadius(double radius_m) {
  uav_radius_m = radius_m;
  nms_radius_m = radius_m;
}

std::vector<std::pair<std::string, double>> MittalParams::list() const {
  std::vector<std::pair<std::string, double>> out;
  for (const char* n : fieldNames()) out.emplace_back(n, getField(*this, n));
  return out;
}

void MittalParams::set(const std::string& n, double value) {
  if (n == "c1") c1 = value;
  else if (n == "c2") c2 = value;
  else if (n == "c3") c3 = value;
  else if (n == "c4") c4 = value;
  else if (n == "threshold") threshold = value;
  else if (n == "uav_radius_m") setUavRadius(value);
  else if (n == "theta_th_rad") theta_th_rad = value;
  else if (n == "max_slope_rad") max_slope_rad = value;
  else if (n == "min_range_m") range.min_range_m = value;
  else if (n == "max_range_m") range.max_range_m = value;
  else if (n == "canny_low_m") canny_low_m = value;
  else if (n == "canny_high_m") canny_high_m = value;
  else if (n == "border_is_edge") border_is_edge = toInt(n, value) != 0;
  else if (n == "normal_window_px") normal_window_px = toInt(n, value);
  else if (n == "nms_cell_px") nms_cell_px = toInt(n, value);
  else if (n == "nms_radius_m") nms_radius_m = value;
  else if (n == "max_candidates") max_candidates = toInt(n, value);
  else if (n == "dedup_radius_m") sites.dedup_radius_m = value;
  else if (n == "cluster_distance_m") sites.cluster_distance_m = value;
  else if (n == "cluster_dz_m") sites.cluster_dz_m = value;
  else if (n == "max_sites") sites.max_sites = static_cast<std::size_t>(toInt(n, value));
  else throw std::invalid_argument("MittalParams::set: unknown parameter '" + n + "'");
}

void MittalParams::validate() const {
  auto fail = [](const std::string& what, double value, const std::string& rule) {
    throw std::invalid_argument("MittalParams::validate: " + what + " = " + std::to_string(value) +
                                " (" + rule + ")");
  };
  auto inRange = [](const char* name, double v, double lo, double hi) { checkRange("MittalParams::validate", name, v, lo, hi); };
  inRange("c1", c1, 0.0, 1.0);
  inRange("c2", c2, 0.0, 1.0);
  inRange("c3", c3, 0.0, 1.0);
  inRange("c4", c4, 0.0, 1.0);
  const double sum = c1 + c2 + c3 + c4;
  if (std::fabs(sum - 1.0) > 1e-6) fail("c1 + c2 + c3 + c4", sum, "the weights must sum to 1");
  inRange("threshold", threshold, 0.0, 1.0);
  inRange("uav_radius_m", uav_radius_m, 1e-3, 50.0);
  inRange("theta_th_rad", theta_th_rad, 1e-3, kPi / 2);
  inRange("max_slope_rad", max_slope_rad, 0.0, kPi);
  inRange("min_range_m", range.min_range_m, 0.0, 1e4);
  inRange("max_range_m", range.max_range_m, range.min_range_m + 1e-6, 1e5);
  inRange("canny_low_m", canny_low_m, 1e-4, 30.0);
  inRange("canny_high_m", canny_high_m, canny_low_m, 30.0);
  if (normal_window_px < 1 || normal_window_px > 31 || normal_window_px % 2 == 0) {
    fail("normal_window_px", normal_window_px, "must be odd, 1 to 31");
  }
  inRange("nms_cell_px", nms_cell_px, 1, 512);
  inRange("nms_radius_m", nms_radius_m, 0.0, 1e3);
  inRange("max_candidates", max_candidates, 1, 1e6);
  sites.validate();
}

MittalDetector::MittalDetector(const MittalParams& params) : params_(params) { params_.validate(); }

void MittalDetector::stageValid(const cv::Mat& depth_m) {
  valid_pixels_ = sanitizeDepth(depth_m, params_.range, maps_.clean_m, maps_.valid);
}

void MittalDetector::stageDepthAccuracy() {
  depthAccuracyRaw(maps_.clean_m, maps_.valid, maps_.raw);
  minMaxNormalize(maps_.raw, maps_.valid, false, maps_.J_DE);
}

void MittalDetector::stageFlatness() {
  depthEdges(maps_.clean_m, params_.canny_low_m, params_.canny_high_m, maps_.edges);
  flatnessRaw(maps_.edges, maps_.valid, params_.border_is_edge, maps_.flatness_px);
  minMaxNormalize(maps_.flatness_px, maps_.valid, false, maps_.J_FL);
}

void MittalDetector::stageSteepness(const PinholeCamera& camera, const Eigen::Matrix3d& R_W_C) {
  surfaceNormalsWorld(maps_.clean_m, maps_.valid, camera, R_W_C, params_.normal_window_px,
                      maps_.normals_W, maps_.normal_valid);
  steepnessScore(maps_.normals_W, maps_.normal_valid, params_.theta_th_rad, maps_.J_N);
}

void MittalDetector::stageEnergy(const PinholeCamera& camera) {
  energyRaw(maps_.clean_m, maps_.valid, camera, maps_.raw);
  minMaxNormalize(maps_.raw, maps_.valid, true, maps_.J_EC);
}

void MittalDetector::stageFinal() {
  const float c1 = static_cast<float>(params_.c1), c2 = static_cast<float>(params_.c2);
  const float c3 = static_cast<float>(params_.c3), c4 = static_cast<float>(params_.c4);
  maps_.J.create(maps_.valid.size(), CV_32FC1);
  for (int v = 0; v < maps_.J.rows; ++v) {
    const unsigned char* m = maps_.valid.ptr<unsigned char>(v);
    const float* de = maps_.J_DE.ptr<float>(v);
    const float* fl = maps_.J_FL.ptr<float>(v);
    const float* n = maps_.J_N.ptr<float>(v);
    const float* ec = maps_.J_EC.ptr<float>(v);
    float* j = maps_.J.ptr<float>(v);
    for (int u = 0; u < maps_.J.cols; ++u) {
      j[u] = m[u] ? c1 * de[u] + c2 * fl[u] + c3 * n[u] + c4 * ec[u] : 0.0f;
    }
  }
}

std::vector<Candidate> MittalDetector::stageDense(const PinholeCamera& camera,
                                                  const Eigen::Isometry3d& T_W_C,
                                                  MittalResult* counts) const {
  const int rows = maps_.J.rows, cols = maps_.J.cols;
  const int cell = params_.nms_cell_px;
  const int cells_x = (cols + cell - 1) / cell, cells_y = (rows + cell - 1) / cell;
  std::vector<int> best(static_cast<std::size_t>(cells_x) * cells_y, -1);
  std::vector<float> best_score(best.size(), -1.0f);
  const float threshold = static_cast<float>(params_.threshold);
  const float min_cos = static_cast<float>(std::cos(params_.max_slope_rad));
  // Size filter: flatness distance (px) >= f * R / D, compared as flatness * D >= f * R.
  const float f_times_r =
      static_cast<float>(std::max(camera.fx, camera.fy) * params_.uav_radius_m);
  int above = 0, passed = 0;
  for (int v = 0; v < rows; ++v) {
    const float* j = maps_.J.ptr<float>(v);
    const unsigned char* nv = maps_.normal_valid.ptr<unsigned char>(v);
    const cv::Vec3f* n = maps_.normals_W.ptr<cv::Vec3f>(v);
    const float* fl = maps_.flatness_px.ptr<float>(v);
    const float* d = maps_.clean_m.ptr<float>(v);
    const int row_cell = (v / cell) * cells_x;
    for (int u = 0; u < cols; ++u) {
      if (!(j[u] >= threshold) || !nv[u]) continue;
      ++above;
      if (n[u][2] < min_cos || fl[u] * d[u] < f_times_r) continue;
      ++passed;
      const int c = row_cell + u / cell;
      if (j[u] > best_score[c]) {
        best_score[c] = j[u];
        best[c] = v * cols + u;
      }
    }
  }
  if (counts) {
    counts->above_threshold = above;
    counts->passed_filters = passed;
  }

  std::vector<int> winners;
  for (int idx : best) {
    if (idx >= 0) winners.push_back(idx);
  }
  const float* J = maps_.J.ptr<float>(0);
  std::sort(winners.begin(), winners.end(), [J](int a, int b) {
    return J[a] != J[b] ? J[a] > J[b] : a < b;  // ties broken by pixel order: deterministic
  });

  std::vector<Candidate> out;
  const double nms_r2 = params_.nms_radius_m * params_.nms_radius_m;
  for (int idx : winners) {
    if (static_cast<int>(out.size()) >= params_.max_candidates) break;
    const int v = idx / cols, u = idx % cols;
    const double z = maps_.clean_m.at<float>(v, u);
    const Eigen::Vector3d p_W = T_W_C * camera.backProject(u, v, z);
    bool near_taken = false;
    for (const Candidate& c : out) {
      if ((c.p_W - p_W).squaredNorm() < nms_r2) {
        near_taken = true;
        break;
      }
    }
    if (near_taken) continue;
    Candidate c;
    c.u = u;
    c.v = v;
    c.p_W = p_W;
    c.score = std::min(1.0, std::max(0.0, static_cast<double>(J[idx])));
    out.push_back(c);
  }
  return out;
}

MittalResult MittalDetector::detect(const cv::Mat& depth_m, const PinholeCamera& camera,
                                    const Eigen::Isometry3d& T_W_C) {
  checkDepthImage(depth_m, camera, "MittalDetector::detect");
  MittalResult result;
  result.stage_ms.reserve(7);
  auto t0 = std::chrono::steady_clock::now();
  const auto lap = [&](const char* stage) {
    const auto t1 = std::chrono::steady_clock::now();
    result.stage_ms.emplace_back(stage, std::chrono::duration<double, std::milli>(t1 - t0).count());
    t0 = t1;
  };
  stageValid(depth_m);
  lap("valid");
  stageDepthAccuracy();
  lap("depth accuracy");
  stageFlatness();
  lap("flatness");
  stageSteepness(camera, T_W_C.linear());
  lap("steepness");
  stageEnergy(camera);
  lap("energy");
  stageFinal();
  lap("final");
  result.valid_pixels = valid_pixels_;
  result.candidates = stageDense(camera, T_W_C, &result);
  lap("dense");
  result.maps = &maps_;
  return result;
}

}  // namespace autoland
