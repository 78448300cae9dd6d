// Hinzmann et al. 2018 (Free LSD): texture classification of image patches by a random forest, then 3D
// hazard factors on the promising regions (docs/baselines.md, section 4).
#include <autoland/base/check.hpp>
#include <autoland/base/files.hpp>
#include <autoland/core/nms.hpp>

#include "factory.hpp"
#include "hinzmann_approach.hpp"
#include <autoland/core/classes.hpp>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

namespace autoland::baselines {

namespace {
// A footprint's plane is fitted to at most this many pixels a side of its centre (HinzmannDetector::process).
constexpr int kFootprintSamples = 64;
}  // namespace

// ---------------------------------------------------------------- features
std::vector<float> textureFeatures(const cv::Mat& rgb, const cv::Rect& rect) {
  const cv::Mat patch = rgb(rect);
  std::vector<float> f;
  f.reserve(kTextureFeatureCount);
  cv::Mat hsv;
  cv::cvtColor(patch, hsv, cv::COLOR_RGB2HSV);
  cv::Scalar mean, stddev;
  cv::meanStdDev(hsv, mean, stddev);
  const double scale[3] = {180.0, 255.0, 255.0};
  for (int c = 0; c < 3; ++c) f.push_back(static_cast<float>(mean[c] / scale[c]));
  for (int c = 0; c < 3; ++c) f.push_back(static_cast<float>(stddev[c] / scale[c]));
  cv::Mat grey, gx, gy, mag;
  cv::cvtColor(patch, grey, cv::COLOR_RGB2GRAY);
  cv::Sobel(grey, gx, CV_32F, 1, 0);
  cv::Sobel(grey, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, mag);
  cv::meanStdDev(mag, mean, stddev);
  f.push_back(static_cast<float>(mean[0] / 1020.0));
  f.push_back(static_cast<float>(stddev[0] / 1020.0));
  // Uniform LBP(8, 1): bins 0..8 count the ones of uniform codes, bin 9 holds the others.
  float lbp[10] = {0};
  int lbp_n = 0;
  const int dx[8] = {-1, 0, 1, 1, 1, 0, -1, -1}, dy[8] = {-1, -1, -1, 0, 1, 1, 1, 0};
  for (int v = 1; v + 1 < grey.rows; ++v) {
    for (int u = 1; u + 1 < grey.cols; ++u) {
      const unsigned char c = grey.at<unsigned char>(v, u);
      int bits[8], ones = 0;
      for (int k = 0; k < 8; ++k) {
        bits[k] = grey.at<unsigned char>(v + dy[k], u + dx[k]) >= c;
        ones += bits[k];
      }
      int transitions = 0;
      for (int k = 0; k < 8; ++k) transitions += bits[k] != bits[(k + 1) % 8];
      lbp[transitions <= 2 ? ones : 9] += 1.0f;
      ++lbp_n;
    }
  }
  for (float b : lbp) f.push_back(lbp_n ? b / lbp_n : 0.0f);
  // GLCM, 8 grey levels, offsets (1, 0) and (0, 1), symmetric, averaged.
  double glcm_feat[4] = {0, 0, 0, 0};
  for (int off = 0; off < 2; ++off) {
    double P[8][8] = {{0}};
    double total = 0;
    for (int v = 0; v + (off == 1) < grey.rows; ++v) {
      for (int u = 0; u + (off == 0) < grey.cols; ++u) {
        const int a = grey.at<unsigned char>(v, u) / 32, b = grey.at<unsigned char>(v + (off == 1), u + (off == 0)) / 32;
        P[a][b] += 1;
        P[b][a] += 1;
        total += 2;
      }
    }
    double mu = 0, var = 0;
    for (int i = 0; i < 8; ++i) {
      for (int j = 0; j < 8; ++j) {
        P[i][j] /= total;
        mu += i * P[i][j];
      }
    }
    for (int i = 0; i < 8; ++i) {
      for (int j = 0; j < 8; ++j) var += (i - mu) * (i - mu) * P[i][j];
    }
    double contrast = 0, homogeneity = 0, energy = 0, corr = 0;
    for (int i = 0; i < 8; ++i) {
      for (int j = 0; j < 8; ++j) {
        contrast += (i - j) * (i - j) * P[i][j];
        homogeneity += P[i][j] / (1.0 + std::abs(i - j));
        energy += P[i][j] * P[i][j];
        corr += (i - mu) * (j - mu) * P[i][j];
      }
    }
    corr = var > 1e-12 ? corr / var : 1.0;  // a uniform patch is perfectly correlated
    glcm_feat[0] += contrast / 49.0 / 2.0;
    glcm_feat[1] += homogeneity / 2.0;
    glcm_feat[2] += energy / 2.0;
    glcm_feat[3] += corr / 2.0;
  }
  for (double g : glcm_feat) f.push_back(static_cast<float>(g));
  return f;
}

void collectTrainingPatches(const cv::Mat& rgb, const cv::Mat& semantic, int patch_px, cv::Mat& samples,
                            std::vector<int>& labels) {
  for (int v0 = 0; v0 + patch_px <= rgb.rows; v0 += patch_px) {
    for (int u0 = 0; u0 + patch_px <= rgb.cols; u0 += patch_px) {
      int pos = 0, neg = 0, sky = 0;
      for (int v = v0; v < v0 + patch_px; ++v) {
        for (int u = u0; u < u0 + patch_px; ++u) {
          const unsigned char c = semantic.at<unsigned char>(v, u);
          if (c == static_cast<unsigned char>(SemanticClass::kSky) || c == 255) ++sky;
          else if (c == static_cast<unsigned char>(SemanticClass::kTerrain) || c == static_cast<unsigned char>(SemanticClass::kFlora)) ++pos;
          else ++neg;
        }
      }
      const int n = patch_px * patch_px;
      if (sky > 0) continue;
      int label = -1;
      if (pos >= 0.8 * n) label = 1;
      if (neg >= 0.8 * n) label = 0;
      if (label < 0) continue;
      const std::vector<float> f = textureFeatures(rgb, cv::Rect(u0, v0, patch_px, patch_px));
      samples.push_back(cv::Mat(1, kTextureFeatureCount, CV_32F, const_cast<float*>(f.data())).clone());
      labels.push_back(label);
    }
  }
}

// ---------------------------------------------------------------- detector
const ParamTable<HinzmannParams>& HinzmannParams::table() {
  using P = HinzmannParams;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const ParamTable<P> t = [] {
    ParamTable<P> t;
    appendParams<P, CommonParams>(t, CommonParams::table(), [](P& p) -> CommonParams& { return p.common; });
    t.insert(t.end(), {
        {"patch_px", "px", 4, 256, "texture patches of this size", [](P& p) -> ParamRef { return &p.patch_px; }},
        {"p_min", "", 0, 1, "a patch is promising when p(landable) reaches this", [](P& p) -> ParamRef { return &p.p_min; }},
        {"stride_px", "px", 1, 256, "candidate centres inside promising regions", [](P& p) -> ParamRef { return &p.stride_px; }},
        {"theta_max_rad", "rad", 1e-9, inf, "h_s = theta / theta_max", [](P& p) -> ParamRef { return &p.theta_max_rad; }},
        {"r_max_m", "m", 1e-9, inf, "h_r = roughness / r_max", [](P& p) -> ParamRef { return &p.r_max_m; }},
        {"approach_height_m", "m", 0, inf, "h_a: the approach point above the site",
         [](P& p) -> ParamRef { return &p.approach_height_m; }},
        {"obstacle_above_m", "m", 0, inf, "points this far above the site plane are obstacles",
         [](P& p) -> ParamRef { return &p.obstacle_above_m; }},
        {"d_c_m", "m", 1e-9, inf, "clearance falloff", [](P& p) -> ParamRef { return &p.d_c_m; }},
        {"w_s", "", 0, 1, "weight of the slope hazard", [](P& p) -> ParamRef { return &p.w_s; }},
        {"w_r", "", 0, 1, "weight of the roughness hazard", [](P& p) -> ParamRef { return &p.w_r; }},
        {"w_o", "", 0, 1, "weight of the obstacle hazard", [](P& p) -> ParamRef { return &p.w_o; }},
        {"obstacle_stride_px", "px", 1, 64, "obstacle points sampled on this pixel grid",
         [](P& p) -> ParamRef { return &p.obstacle_stride_px; }},
    });
    return t;
  }();
  return t;
}

void HinzmannParams::validate() const {
  const std::string who = "HinzmannParams";
  common.validate(who);
  checkParams(*this, table(), who);
  if (std::fabs(w_s + w_r + w_o - 1.0) > 1e-6) throw std::invalid_argument(who + ": w_s + w_r + w_o must be 1");
}

HinzmannDetector::HinzmannDetector(const HinzmannParams& params, TextureClassifier classifier)
    : params_(params), classifier_(std::move(classifier)) {
  params_.validate();
}

ParamList HinzmannDetector::params() const {
  ParamList p = listParams(params_, HinzmannParams::table());
  p.emplace_back("degraded", degraded_ ? 1.0 : 0.0);
  return p;
}

// ---------------------------------------------------------------- approach obstacles
namespace detail {

FootprintPlane footprintPlane(const std::vector<Eigen::Vector3d>& pts) {
  FootprintPlane f;
  f.mean = Eigen::Vector3d::Zero();
  for (const auto& q : pts) f.mean += q;
  f.mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& q : pts) cov += (q - f.mean) * (q - f.mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / static_cast<double>(pts.size()));
  f.n = eig.eigenvectors().col(0);
  if (f.n.z() < 0) f.n = -f.n;
  f.slope_rad = std::acos(std::min(1.0, std::fabs(f.n.z())));
  double rms = 0;
  for (const auto& q : pts) rms += std::pow((q - f.mean).dot(f.n), 2);
  f.rms_m = std::sqrt(rms / static_cast<double>(pts.size()));
  return f;
}

double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double obstacleHazard(double clearance, double reff, double d_c_m) {
  return clearance < reff ? 1.0 : std::max(0.0, 1.0 - (clearance - reff) / d_c_m);
}

double obstacleCutoff(double reff, double d_c_m) {
  // reff + d_c rounds either way, and h_o may then be a few 1e-16 above 0 there: step up to where it is 0
  // exactly. h_o never rises with the clearance, so it is 0 from here on.
  double cutoff = reff + d_c_m;
  while (obstacleHazard(cutoff, reff, d_c_m) > 0.0) cutoff = std::nextafter(cutoff, std::numeric_limits<double>::infinity());
  return cutoff;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kLeafPoints = 8;

// One sample's distance to the approach when it is an obstacle, else infinity: the brute force's tests and
// distances, expression for expression, so that a point gives the index the double it gave the loop.
inline double obstacleDistance(const Eigen::Vector3d& q, const ApproachQuery& a) {
  if (std::hypot(q.x() - a.site.x(), q.y() - a.site.y()) <= a.reff) return kInf;
  if ((q - a.mean).dot(a.n) <= a.obstacle_above_m) return kInf;
  return std::min(pointSegmentDistance(q, a.uav, a.above), pointSegmentDistance(q, a.above, a.site));
}

// Whether the segment a + t d, t in [0, 1], meets the box [lo - r, hi + r] (slab clipping). Every point
// within r of the segment lies in such a box around it, so a box the segment misses holds none.
bool segmentMeetsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi, double r) {
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double from = lo[i] - r - a[i], to = hi[i] + r - a[i];
    if (d[i] == 0.0) {
      if (from > 0.0 || to < 0.0) return false;
      continue;
    }
    double ta = from / d[i], tb = to / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

double approachClearanceBruteForce(const std::vector<Eigen::Vector3d>& samples, const ApproachQuery& a) {
  double clearance = kInf;
  for (const auto& q : samples) {
    if (std::hypot(q.x() - a.site.x(), q.y() - a.site.y()) <= a.reff) continue;
    if ((q - a.mean).dot(a.n) <= a.obstacle_above_m) continue;
    clearance = std::min(clearance, std::min(pointSegmentDistance(q, a.uav, a.above), pointSegmentDistance(q, a.above, a.site)));
  }
  return clearance;
}

ApproachObstacleIndex::ApproachObstacleIndex(std::vector<Eigen::Vector3d> samples) : points_(std::move(samples)) {
  if (points_.empty()) return;
  nodes_.reserve(4 * points_.size() / kLeafPoints + 1);
  nodes_.emplace_back();
  nodes_[0].end = static_cast<int>(points_.size());
  split(0);
  scale_ = std::max(nodes_[0].lo.cwiseAbs().maxCoeff(), nodes_[0].hi.cwiseAbs().maxCoeff());
}

void ApproachObstacleIndex::split(int node) {
  const int begin = nodes_[node].begin, end = nodes_[node].end;
  Eigen::Vector3d lo = points_[begin], hi = points_[begin];
  for (int i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(points_[i]);
    hi = hi.cwiseMax(points_[i]);
  }
  nodes_[node].lo = lo;
  nodes_[node].hi = hi;
  if (end - begin <= kLeafPoints) return;
  // Median split across the widest extent: tight boxes are what the plane and the segments prune by.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(points_.begin() + begin, points_.begin() + mid, points_.begin() + end,
                   [axis](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a[axis] < b[axis]; });
  const int left = static_cast<int>(nodes_.size());
  nodes_.resize(nodes_.size() + 2);
  nodes_[node].left = left;
  nodes_[left].begin = begin;
  nodes_[left].end = mid;
  nodes_[left + 1].begin = mid;
  nodes_[left + 1].end = end;
  split(left);
  split(left + 1);
}

double ApproachObstacleIndex::clearance(const ApproachQuery& q, double cutoff) const {
  double best = kInf;
  if (nodes_.empty()) return best;
  // The pruning tests round differently from obstacleDistance; a micrometre (and 1e-9 of the coordinates'
  // size) of slack keeps every node that could hold a point computing below the cutoff or the best so far,
  // or above the plane.
  const double scale = std::max({scale_, q.uav.cwiseAbs().maxCoeff(), q.mean.cwiseAbs().maxCoeff()});
  const double slack = 1e-6 + 1e-9 * (scale + cutoff);
  const Eigen::Vector3d leg1 = q.above - q.uav, leg2 = q.site - q.above;
  int stack[64];  // a median split keeps the depth under 32: at most depth + 1 entries wait here
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[stack[--top]];
    // No point of the box rises more than obstacle_above_m above the plane: none is an obstacle.
    double rise = 0.0;
    for (int i = 0; i < 3; ++i) {
      rise += std::max(q.n[i] * (nd.lo[i] - q.mean[i]), q.n[i] * (nd.hi[i] - q.mean[i]));
    }
    if (rise + slack <= q.obstacle_above_m) continue;
    // Points farther than this from both legs can lower neither h_o nor the minimum.
    const double r = std::min(cutoff, best) + slack;
    if (!segmentMeetsBox(q.uav, leg1, nd.lo, nd.hi, r) && !segmentMeetsBox(q.above, leg2, nd.lo, nd.hi, r)) continue;
    if (nd.left < 0) {
      for (int i = nd.begin; i < nd.end; ++i) best = std::min(best, obstacleDistance(points_[i], q));
    } else {
      stack[top++] = nd.left;
      stack[top++] = nd.left + 1;
    }
  }
  return best;
}

}  // namespace detail

DetectorOutput HinzmannDetector::run(const DetectorFrame& frame) {
  const PinholeCamera& cam = frame.camera;
  checkDepthImage(frame.depth_m, cam, "HinzmannDetector::process");
  const HinzmannParams& p = params_;
  const int ps = p.patch_px;
  const int gw = cam.width / ps, gh = cam.height / ps;
  cv::Mat clean, valid;
  sanitizeDepth(frame.depth_m, p.common.range(), clean, valid);
  const bool have_rgb = !frame.rgb.empty() && frame.rgb.type() == CV_8UC3 && frame.rgb.size() == frame.depth_m.size();
  degraded_ = !have_rgb || !classifier_.trained();
  // 1-2. p(landable) per patch.
  p_land_.create(gh, gw, CV_32FC1);
  for (int r = 0; r < gh; ++r) {
    for (int c = 0; c < gw; ++c) {
      p_land_.at<float>(r, c) = degraded_ ? 1.0f : classifier_.probability(textureFeatures(frame.rgb, cv::Rect(c * ps, r * ps, ps, ps)));
    }
  }
  // 3. Promising regions: 4-connected patches with p >= p_min and enough ground area.
  cv::Mat promising = p_land_ >= p.p_min, labels;
  const int n_labels = cv::connectedComponents(promising, labels, 4, CV_32S);
  std::vector<double> area(static_cast<std::size_t>(n_labels), 0.0);
  for (int v = 0; v < gh * ps; ++v) {
    for (int u = 0; u < gw * ps; ++u) {
      const int l = labels.at<int>(v / ps, u / ps);
      if (l > 0 && valid.at<unsigned char>(v, u)) {
        const double z = clean.at<float>(v, u);
        area[l] += (z / cam.fx) * (z / cam.fy);
      }
    }
  }
  const double reff = p.common.reff();
  const double min_area = M_PI * reff * reff;
  // World points of every pixel, and the sampled obstacle candidates.
  cv::Mat pw(clean.size(), CV_64FC3);
  std::vector<Eigen::Vector3d> samples;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      if (!valid.at<unsigned char>(v, u)) continue;
      const Eigen::Vector3d q = frame.T_W_C * cam.backProject(u, v, clean.at<float>(v, u));
      pw.at<cv::Vec3d>(v, u) = cv::Vec3d(q.x(), q.y(), q.z());
      const int st = p.obstacle_stride_px;
      if (u % st == 0 && v % st == 0) samples.push_back(q);
    }
  }
  const Eigen::Vector3d uav = frame.T_W_C.translation();
  // Only obstacles within the cutoff of the approach can give h_o > 0: a k-d tree finds those instead of
  // every centre trying every sample.
  const detail::ApproachObstacleIndex obstacles(std::move(samples));
  const double cutoff = detail::obstacleCutoff(reff, p.d_c_m);
  std::vector<Candidate> scored;
  std::vector<Eigen::Vector3d> pts;
  map_ = cv::Mat::zeros(clean.size(), CV_32FC1);
  const int stride = p.stride_px;
  for (int vc = stride / 2; vc < gh * ps; vc += stride) {
    for (int uc = stride / 2; uc < gw * ps; uc += stride) {
      const int l = labels.at<int>(vc / ps, uc / ps);
      if (l <= 0 || area[l] < min_area || !valid.at<unsigned char>(vc, uc)) continue;
      const cv::Vec3d cw = pw.at<cv::Vec3d>(vc, uc);
      const Eigen::Vector3d centre(cw[0], cw[1], cw[2]);
      // 4. Footprint points: valid pixels within R_eff horizontally (searched in a window around the pixel).
      // Seen from close by, a footprint spans hundreds of pixels (the whole image at 0.3 m): every step-th pixel
      // of it, at most kFootprintSamples a side of the centre, gives its plane at a bounded cost. The step is 1
      // (every pixel) from 4.8 m up with the default camera and UAV.
      const int win = static_cast<int>(std::ceil(3.0 * cam.fx * reff / clean.at<float>(vc, uc))) + 1;
      const int step = (win + kFootprintSamples - 1) / kFootprintSamples;
      const int reach = (win / step) * step;
      pts.clear();
      for (int v = vc - reach; v <= std::min(cam.height - 1, vc + reach); v += step) {
        if (v < 0) continue;
        for (int u = uc - reach; u <= std::min(cam.width - 1, uc + reach); u += step) {
          if (u < 0) continue;
          if (!valid.at<unsigned char>(v, u)) continue;
          const cv::Vec3d q = pw.at<cv::Vec3d>(v, u);
          if (detail::hypotAtMost(q[0] - centre.x(), q[1] - centre.y(), reff)) pts.emplace_back(q[0], q[1], q[2]);
        }
      }
      if (pts.size() < 10) continue;
      // 5. PCA plane: slope and roughness.
      const detail::FootprintPlane plane = detail::footprintPlane(pts);
      const Eigen::Vector3d& mean = plane.mean;
      const Eigen::Vector3d& n = plane.n;
      const double h_s = plane.slope_rad / p.theta_max_rad, h_r = plane.rms_m / p.r_max_m;
      if (h_s >= 1.0 || h_r >= 1.0) continue;
      // 6. The approach: straight to h_a above the site, then down; obstacles are points above the plane.
      const Eigen::Vector3d site = centre, above = centre + Eigen::Vector3d(0, 0, p.approach_height_m);
      const detail::ApproachQuery approach{uav, above, site, mean, n, reff, p.obstacle_above_m};
      const double h_o = detail::obstacleHazard(obstacles.clearance(approach, cutoff), reff, p.d_c_m);
      if (h_o >= 1.0) continue;
      const double J = p.w_s * h_s + p.w_r * h_r + p.w_o * h_o;
      Candidate c;
      c.u = uc;
      c.v = vc;
      c.p_W = centre;
      c.score = std::clamp(p_land_.at<float>(vc / ps, uc / ps) * (1.0 - J), 0.0, 1.0);
      scored.push_back(c);
      map_.at<float>(vc, uc) = static_cast<float>(c.score);
    }
  }
  accepted_ = scored;
  DetectorOutput out;
  out.candidates = suppressNearbyByScore(scored, 2.0 * reff, static_cast<std::size_t>(p.common.max_sites));
  cv::Mat p_img;
  cv::resize(p_land_, p_img, cv::Size(gw * ps, gh * ps), 0, 0, cv::INTER_NEAREST);
  cv::Mat p_full = cv::Mat::zeros(clean.size(), CV_32FC1);
  p_img.copyTo(p_full(cv::Rect(0, 0, gw * ps, gh * ps)));
  out.maps = {{"p_land", p_full}, {"score", map_}};
  out.decision_map = 0;  // the texture classifier's per-patch landability (the score map is sparse)
  out.valid = valid;
  return out;
}

// ---------------------------------------------------------------- registry
DetectorInfo hinzmannDetectorInfo() {
  DetectorInfo i;
  i.name = "hinzmann";
  i.description = "Hinzmann et al. 2018: random-forest texture gate, then slope, roughness and approach";
  i.presets = defaultPresetOnly();
  i.tuning_grid = {{"p_min", {0.3, 0.5, 0.7}}, {"r_max_m", {0.03, 0.05}}};
  i.colour_rgb = {255, 230, 0};
  i.colour_hex = "#d4a800";
  i.files = {{"model", "texture forest from autoland train hinzmann; without it every patch is promising (degraded)", false}};
  i.params = paramDocs(HinzmannParams(), HinzmannParams::table());
  i.factory = [](const DetectorConfig& c) -> std::unique_ptr<Detector> {
    const HinzmannParams p = paramsFromConfig<HinzmannParams>(c, "hinzmann");
    TextureClassifier model;
    const auto it = c.files.find("model");
    if (it != c.files.end() && !it->second.empty()) model = TextureClassifier::load(it->second);
    return std::make_unique<HinzmannDetector>(p, std::move(model));
  };
  return i;
}

}  // namespace autoland::baselines
