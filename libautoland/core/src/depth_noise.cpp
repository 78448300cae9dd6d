#include <autoland/core/depth_noise.hpp>

#include <autoland/base/rng.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace autoland {

DepthNoise DepthNoise::fromRig(double sigma_d_px, double fb_px_m) {
  if (!(sigma_d_px >= 0.0) || !std::isfinite(sigma_d_px) || !(fb_px_m > 0.0) || !std::isfinite(fb_px_m)) {
    throw std::invalid_argument("DepthNoise::fromRig: sigma_d " + std::to_string(sigma_d_px) + " px and f b " +
                                std::to_string(fb_px_m) + " px m (need sigma_d >= 0 and f b > 0)");
  }
  return DepthNoise{sigma_d_px / fb_px_m};
}

double resolvedRange(const DepthNoise& noise, double tolerance_m, double sigmas) {
  if (noise.exact()) return std::numeric_limits<double>::infinity();
  return std::sqrt(tolerance_m / (sigmas * stepSigma(1.0) * noise.k_per_m));
}

double confirmationHeight(const DepthNoise& noise, double tilt_rad) {
  const double range = 0.8 * resolvedRange(noise);
  const double h = std::isfinite(range) ? range * std::cos(tilt_rad) : 8.0;
  return std::clamp(h, 1.5, 8.0);
}

void addDepthNoise(cv::Mat& depth_m, const DepthNoise& noise, SplitMix64& rng) {
  if (depth_m.type() != CV_32FC1) throw std::invalid_argument("addDepthNoise: the depth must be CV_32FC1");
  const float k = static_cast<float>(noise.k_per_m);
  for (auto it = depth_m.begin<float>(); it != depth_m.end<float>(); ++it) {
    if (std::isfinite(*it) && *it > 0.0f) *it += k * *it * *it * static_cast<float>(rng.gaussian());
  }
}

void depthSigmaMap(const cv::Mat& depth_m, const DepthRange& range, const DepthNoise& noise, cv::Mat& sigma_m) {
  sigma_m.create(depth_m.size(), CV_32FC1);
  const float k = static_cast<float>(noise.k_per_m);
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    float* s = sigma_m.ptr<float>(v);
    for (int u = 0; u < depth_m.cols; ++u) s[u] = isValidDepth(z[u], range) ? k * z[u] * z[u] : 0.0f;
  }
}

void attachDepthSigma(std::vector<Candidate>& candidates, const cv::Mat& sigma_m, const PinholeCamera& camera,
                      const Eigen::Isometry3d& T_W_C, double tolerance_m, double sigmas) {
  if (sigma_m.empty()) return;
  for (Candidate& c : candidates) {
    if (c.sigma_flatness_m != 0.0 || c.u < 0 || c.v < 0 || c.u >= sigma_m.cols || c.v >= sigma_m.rows) continue;
    const double sigma_z = sigma_m.at<float>(c.v, c.u);
    if (!(sigma_z > 0.0) || !std::isfinite(sigma_z)) continue;
    // A depth error dz moves the point along its ray by (x/z, y/z, 1) dz in C.
    const Eigen::Vector3d ray_C = camera.backProject(c.u, c.v, 1.0);
    c.sigma_height_m = std::fabs((T_W_C.linear() * ray_C).z()) * sigma_z;
    c.sigma_flatness_m = stepSigma(sigma_z);
    c.resolved = stepResolved(sigma_z, tolerance_m, sigmas);
  }
}

DepthPrefilter depthPrefilterFromName(const std::string& name) {
  if (name == "none") return DepthPrefilter::kNone;
  if (name == "median3") return DepthPrefilter::kMedian3;
  if (name == "median5") return DepthPrefilter::kMedian5;
  if (name == "bilateral") return DepthPrefilter::kBilateral;
  throw std::invalid_argument("unknown depth pre-filter '" + name.substr(0, 40) + "' (expected none, median3, median5 or bilateral)");
}

std::string depthPrefilterName(DepthPrefilter filter) {
  switch (filter) {
    case DepthPrefilter::kMedian3: return "median3";
    case DepthPrefilter::kMedian5: return "median5";
    case DepthPrefilter::kBilateral: return "bilateral";
    case DepthPrefilter::kNone: break;
  }
  return "none";
}

void prefilterDepth(cv::Mat& clean_m, const cv::Mat& valid, const DepthRange& range, DepthPrefilter filter,
                    const DepthNoise& noise, cv::Mat& scratch) {
  CV_Assert(clean_m.type() == CV_32FC1 && valid.type() == CV_8UC1 && valid.size() == clean_m.size());
  if (filter == DepthPrefilter::kNone) return;
  if (filter == DepthPrefilter::kMedian3 || filter == DepthPrefilter::kMedian5) {
    cv::medianBlur(clean_m, scratch, filter == DepthPrefilter::kMedian3 ? 3 : 5);
    for (int v = 0; v < scratch.rows; ++v) {
      const unsigned char* m = valid.ptr<unsigned char>(v);
      const float* f = scratch.ptr<float>(v);
      float* z = clean_m.ptr<float>(v);
      for (int u = 0; u < scratch.cols; ++u) {
        if (m[u] && isValidDepth(f[u], range)) z[u] = f[u];
      }
    }
    return;
  }
  if (noise.exact()) return;
  // Inverse depth, holes at -1: a range sigma of 2 k (k at most about 0.01 / m) gives them no weight.
  cv::Mat inv(clean_m.size(), CV_32FC1);
  for (int v = 0; v < inv.rows; ++v) {
    const unsigned char* m = valid.ptr<unsigned char>(v);
    const float* z = clean_m.ptr<float>(v);
    float* w = inv.ptr<float>(v);
    for (int u = 0; u < inv.cols; ++u) w[u] = m[u] ? 1.0f / z[u] : -1.0f;
  }
  cv::bilateralFilter(inv, scratch, 5, 2.0 * noise.k_per_m, 1.5, cv::BORDER_REPLICATE);
  for (int v = 0; v < scratch.rows; ++v) {
    const unsigned char* m = valid.ptr<unsigned char>(v);
    const float* w = scratch.ptr<float>(v);
    float* z = clean_m.ptr<float>(v);
    for (int u = 0; u < scratch.cols; ++u) {
      if (!m[u] || !(w[u] > 0.0f)) continue;
      const float f = 1.0f / w[u];
      if (isValidDepth(f, range)) z[u] = f;
    }
  }
}

}  // namespace autoland
