#include <autoland/core/depth_noise.hpp>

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

}  // namespace autoland
