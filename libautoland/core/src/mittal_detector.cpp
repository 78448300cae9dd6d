#include <autoland/base/check.hpp>
#include <autoland/core/costmaps.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/nms.hpp>
#include <autoland/core/pose.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace autoland {

const ParamTable<MittalParams>& MittalParams::table() {
  using P = MittalParams;
  static const ParamTable<P> t = [] {
    ParamTable<P> t = {
        {"c1", "", 0, 1, "weight of depth accuracy J_DE (eq. 6)", [](P& p) -> ParamRef { return &p.c1; }},
        {"c2", "", 0, 1, "weight of flatness J_FL", [](P& p) -> ParamRef { return &p.c2; }},
        {"c3", "", 0, 1, "weight of steepness J_N", [](P& p) -> ParamRef { return &p.c3; }},
        {"c4", "", 0, 1, "weight of energy J_EC", [](P& p) -> ParamRef { return &p.c4; }},
        {"threshold", "", 0, 1, "a pixel with J below this is no candidate", [](P& p) -> ParamRef { return &p.threshold; }},
        {"uav_radius_m", "m", 1e-3, 50, "UAV footprint radius of the size filter (also sets nms_radius_m)",
         [](P& p) -> ParamRef { return &p.uav_radius_m; }},
        {"theta_th_rad", "rad", 1e-3, kPi / 2, "J_N's width, the steepest slope to perch on",
         [](P& p) -> ParamRef { return &p.theta_th_rad; }},
        {"max_slope_rad", "rad", 0, kPi, "hard slope limit of candidates", [](P& p) -> ParamRef { return &p.max_slope_rad; }},
        {"min_range_m", "m", 0, 1e4, "nearer depth is no measurement", [](P& p) -> ParamRef { return &p.range.min_range_m; }},
        {"max_range_m", "m", 0, 1e5, "farther depth is no measurement", [](P& p) -> ParamRef { return &p.range.max_range_m; }},
        {"canny_low_m", "m", 1e-4, 30, "Canny hysteresis, lower threshold (a depth step)",
         [](P& p) -> ParamRef { return &p.canny_low_m; }},
        {"canny_high_m", "m", 1e-4, 30, "Canny hysteresis, upper threshold (a depth step)",
         [](P& p) -> ParamRef { return &p.canny_high_m; }},
        {"border_is_edge", "", 0, 1, "count the image border as an edge in J_FL", [](P& p) -> ParamRef { return &p.border_is_edge; }},
        {"normal_window_px", "px", 1, 31, "averaging window of the normals (odd)", [](P& p) -> ParamRef { return &p.normal_window_px; }},
        {"edge_noise_k", "", 0, 20, "Canny's thresholds at least this many sigmas of a depth step (0: fixed)",
         [](P& p) -> ParamRef { return &p.edge_noise_k; }},
        {"normal_slope_sigma_rad", "rad", 0, 1, "the normal window grows until the slope noise is at most this (0: fixed)",
         [](P& p) -> ParamRef { return &p.normal_slope_sigma_rad; }},
        {"normal_window_max_px", "px", 1, 31, "the largest normal window (odd)", [](P& p) -> ParamRef { return &p.normal_window_max_px; }},
        {"prefilter_median_px", "px", 0, 5, "median of the depth before the costmaps (0, 3 or 5)",
         [](P& p) -> ParamRef { return &p.prefilter_median_px; }},
        {"steep_is_hazard", "", 0, 1, "J_FL's distance also to surfaces steeper than max_slope_rad",
         [](P& p) -> ParamRef { return &p.steep_is_hazard; }},
        {"nms_cell_px", "px", 1, 512, "dense-candidate rule, step 1: one winner per cell", [](P& p) -> ParamRef { return &p.nms_cell_px; }},
        {"nms_radius_m", "m", 0, 1e3, "dense-candidate rule, step 2: no candidate within this of a better one",
         [](P& p) -> ParamRef { return &p.nms_radius_m; }},
        {"max_candidates", "", 1, 1e6, "dense-candidate rule, step 3: at most this many a frame",
         [](P& p) -> ParamRef { return &p.max_candidates; }},
    };
    appendParams<P, SiteListParams>(t, SiteListParams::table(), [](P& p) -> SiteListParams& { return p.sites; });
    return t;
  }();
  return t;
}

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

MittalParams MittalParams::stereo() {
  MittalParams p;
  p.edge_noise_k = kResolveSigmas;
  p.normal_slope_sigma_rad = 0.05;
  p.normal_window_max_px = 31;
  p.prefilter_median_px = 5;
  p.steep_is_hazard = true;
  p.sites.cluster_dz_m = 0.05;
  return p;
}

MittalParams MittalParams::preset(const std::string& name) {
  if (name == "sim" || name.empty()) return sim();
  if (name == "real") return real();
  if (name == "emergency") return emergency();
  if (name == "stereo") return stereo();
  throw std::invalid_argument("MittalParams::preset: unknown preset '" + name +
                              "' (expected sim, real, emergency or stereo)");
}

void MittalParams::setUavRadius(double radius_m) {
  uav_radius_m = radius_m;
  nms_radius_m = radius_m;
}

ParamList MittalParams::list() const { return listParams(*this, table()); }

void MittalParams::set(const std::string& name, double value) {
  setParam(*this, table(), name, value, "MittalParams");
  if (name == "uav_radius_m") setUavRadius(uav_radius_m);  // the footprint moves the NMS radius with it
}

void MittalParams::validate() const {
  const std::string who = "MittalParams::validate";
  checkParams(*this, table(), who);
  const double sum = c1 + c2 + c3 + c4;
  if (std::fabs(sum - 1.0) > 1e-6) {
    throw std::invalid_argument(who + ": c1 + c2 + c3 + c4 = " + std::to_string(sum) + " (the weights must sum to 1)");
  }
  checkRange(who, "max_range_m", range.max_range_m, range.min_range_m + 1e-6, 1e5);
  checkRange(who, "canny_high_m", canny_high_m, canny_low_m, 30.0);
  if (normal_window_px % 2 == 0) {
    throw std::invalid_argument(who + ": normal_window_px = " + std::to_string(normal_window_px) + " (must be odd, 1 to 31)");
  }
  if (normal_window_max_px % 2 == 0 || normal_window_max_px < normal_window_px) {
    throw std::invalid_argument(who + ": normal_window_max_px = " + std::to_string(normal_window_max_px) +
                                " (must be odd, from normal_window_px to 31)");
  }
  if (prefilter_median_px != 0 && prefilter_median_px != 3 && prefilter_median_px != 5) {
    throw std::invalid_argument(who + ": prefilter_median_px = " + std::to_string(prefilter_median_px) + " (must be 0, 3 or 5)");
  }
}

MittalDetector::MittalDetector(const MittalParams& params) : params_(params) { params_.validate(); }

void MittalDetector::stageValid(const cv::Mat& depth_m) {
  valid_pixels_ = sanitizeDepth(depth_m, params_.range, maps_.clean_m, maps_.valid);
  if (params_.prefilter_median_px > 0) {
    prefilterDepth(maps_.clean_m, maps_.valid, params_.range,
                   params_.prefilter_median_px == 3 ? DepthPrefilter::kMedian3 : DepthPrefilter::kMedian5, DepthNoise{}, filtered_);
  }
}

void MittalDetector::stageDepthAccuracy() {
  depthAccuracyRaw(maps_.clean_m, maps_.valid, maps_.raw);
  minMaxNormalize(maps_.raw, maps_.valid, false, maps_.J_DE);
}

void MittalDetector::stageFlatness() {
  if (params_.edge_noise_k > 0.0 && !sigma_.empty()) {
    // Canny's thresholds times max(1, k sigma_step / canny_low_m) at each pixel, as the gradient divided by it.
    depthGradient(maps_.clean_m, dx_, dy_);
    divideGradientByNoise(dx_, dy_, sigma_, params_.edge_noise_k * stepSigma(1.0) / params_.canny_low_m);
    cannyFromGradient(dx_, dy_, params_.canny_low_m * 1000.0, params_.canny_high_m * 1000.0, maps_.edges);
  } else {
    depthEdges(maps_.clean_m, params_.canny_low_m, params_.canny_high_m, maps_.edges);
  }
  flatnessRaw(maps_.edges, maps_.valid, params_.border_is_edge, maps_.flatness_px);
  minMaxNormalize(maps_.flatness_px, maps_.valid, false, maps_.J_FL);
}

int MittalDetector::normalWindowPx(const PinholeCamera& camera) {
  if (!(params_.normal_slope_sigma_rad > 0.0) || sigma_.empty()) return params_.normal_window_px;
  ratios_.clear();  // sigma_z / z on a sparse grid of valid pixels
  for (int v = 0; v < maps_.clean_m.rows; v += 4) {
    const float* z = maps_.clean_m.ptr<float>(v);
    const float* s = sigma_.ptr<float>(v);
    for (int u = 0; u < maps_.clean_m.cols; u += 4) {
      if (z[u] > 0.0f && s[u] > 0.0f) ratios_.push_back(s[u] / z[u]);
    }
  }
  if (ratios_.empty()) return params_.normal_window_px;
  std::nth_element(ratios_.begin(), ratios_.begin() + static_cast<std::ptrdiff_t>(ratios_.size() / 2), ratios_.end());
  const double ratio = ratios_[ratios_.size() / 2];
  const double f = std::max(camera.fx, camera.fy);
  int w = params_.normal_window_px;
  while (w < params_.normal_window_max_px && ratio * f / std::pow(w, 1.5) > params_.normal_slope_sigma_rad) w += 2;
  return w;
}

void MittalDetector::stageSteepness(const PinholeCamera& camera, const Eigen::Matrix3d& R_W_C) {
  window_px_ = normalWindowPx(camera);
  surfaceNormalsWorld(maps_.clean_m, maps_.valid, camera, R_W_C, window_px_,
                      maps_.normals_W, maps_.normal_valid);
  steepnessScore(maps_.normals_W, maps_.normal_valid, params_.theta_th_rad, maps_.J_N);
}

void MittalDetector::stageSteepHazards() {
  if (!params_.steep_is_hazard) return;
  const float min_cos = static_cast<float>(std::cos(params_.max_slope_rad));
  for (int v = 0; v < maps_.edges.rows; ++v) {
    const unsigned char* nv = maps_.normal_valid.ptr<unsigned char>(v);
    const cv::Vec3f* n = maps_.normals_W.ptr<cv::Vec3f>(v);
    unsigned char* e = maps_.edges.ptr<unsigned char>(v);
    for (int u = 0; u < maps_.edges.cols; ++u) {
      if (nv[u] && n[u][2] < min_cos) e[u] = 255;
    }
  }
  flatnessRaw(maps_.edges, maps_.valid, params_.border_is_edge, maps_.flatness_px);
  minMaxNormalize(maps_.flatness_px, maps_.valid, false, maps_.J_FL);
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
  std::vector<Candidate> out;
  stageDense(camera, T_W_C, out, counts);
  return out;
}

void MittalDetector::stageDense(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                                std::vector<Candidate>& out, MittalResult* counts) const {
  const int rows = maps_.J.rows, cols = maps_.J.cols;
  const int cell = params_.nms_cell_px;
  const int cells_x = (cols + cell - 1) / cell, cells_y = (rows + cell - 1) / cell;
  std::vector<int>& best = best_;
  std::vector<float>& best_score = best_score_;
  best.assign(static_cast<std::size_t>(cells_x) * cells_y, -1);
  best_score.assign(best.size(), -1.0f);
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

  std::vector<int>& winners = winners_;
  winners.clear();
  for (int idx : best) {
    if (idx >= 0) winners.push_back(idx);
  }
  const float* J = maps_.J.ptr<float>(0);
  std::sort(winners.begin(), winners.end(), [J](int a, int b) {
    return J[a] != J[b] ? J[a] > J[b] : a < b;  // ties broken by pixel order: deterministic
  });

  std::vector<Candidate>& ordered = ordered_;
  ordered.clear();
  for (int idx : winners) {
    Candidate c;
    c.v = idx / cols;
    c.u = idx % cols;
    c.p_W = T_W_C * camera.backProject(c.u, c.v, maps_.clean_m.at<float>(c.v, c.u));
    c.score = std::min(1.0, std::max(0.0, static_cast<double>(J[idx])));
    ordered.push_back(c);
  }
  suppressNearbyInto(ordered, params_.nms_radius_m, static_cast<std::size_t>(params_.max_candidates), out);
}

MittalResult MittalDetector::detect(const cv::Mat& depth_m, const PinholeCamera& camera,
                                    const Eigen::Isometry3d& T_W_C, const cv::Mat& depth_sigma_m) {
  MittalResult result;
  detect(depth_m, camera, T_W_C, result, depth_sigma_m);
  return result;
}

void MittalDetector::detect(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                            MittalResult& result, const cv::Mat& depth_sigma_m) {
  static const std::string who = "MittalDetector::detect";
  checkDepthImage(depth_m, camera, who);
  if (!depth_sigma_m.empty() && (depth_sigma_m.type() != CV_32FC1 || depth_sigma_m.size() != depth_m.size())) {
    throw std::invalid_argument(who + ": the depth sigma map is " + std::to_string(depth_sigma_m.cols) + " x " +
                                std::to_string(depth_sigma_m.rows) + " of type " + std::to_string(depth_sigma_m.type()) +
                                " (expected CV_32FC1 of the depth's size)");
  }
  setDepthSigma(depth_sigma_m);
  static const char* const kStages[] = {"valid", "depth accuracy", "flatness", "steepness", "energy", "final", "dense"};
  constexpr std::size_t kStageCount = sizeof(kStages) / sizeof(kStages[0]);
  if (result.stage_ms.size() != kStageCount) {
    result.stage_ms.clear();
    for (const char* stage : kStages) result.stage_ms.emplace_back(stage, 0.0);
  }
  std::size_t stage = 0;
  auto t0 = std::chrono::steady_clock::now();
  const auto lap = [&] {
    const auto t1 = std::chrono::steady_clock::now();
    result.stage_ms[stage++].second = std::chrono::duration<double, std::milli>(t1 - t0).count();
    t0 = t1;
  };
  stageValid(depth_m);
  lap();
  stageDepthAccuracy();
  lap();
  stageFlatness();
  lap();
  stageSteepness(camera, T_W_C.linear());
  stageSteepHazards();
  lap();
  stageEnergy(camera);
  lap();
  stageFinal();
  lap();
  result.valid_pixels = valid_pixels_;
  stageDense(camera, T_W_C, result.candidates, &result);
  attachDepthSigma(result.candidates, sigma_, camera, T_W_C, params_.canny_low_m,
                   params_.edge_noise_k > 0.0 ? params_.edge_noise_k : kResolveSigmas);
  lap();
  result.maps = &maps_;
  sigma_ = cv::Mat();  // a view of the caller's map: not kept past the call
}

}  // namespace autoland
