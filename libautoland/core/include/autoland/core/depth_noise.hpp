// The noise of a depth measurement, and what it lets a detector resolve (docs/detector.md, "Detection that
// knows its sensor"). A rectified stereo rig measures depth with sigma_z = z^2 sigma_d / (f b): sigma_d is
// its disparity error in pixels, f b its focal length times its baseline. That is sigma_z = k z^2 with
// k = sigma_d / (f b), the model of the analytic worlds' noise as well (`dataset analytic --noise-k`).
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/core/depth.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace autoland {

class SplitMix64;

struct DepthNoise {
  double k_per_m = 0.0;  // sigma_z = k z^2 (1/m); 0 = exact depth

  // k = sigma_d / (f b); throws std::invalid_argument unless sigma_d_px >= 0 and fb_px_m > 0 (both finite).
  static DepthNoise fromRig(double sigma_d_px, double fb_px_m);
  double sigmaAt(double z_m) const { return k_per_m * z_m * z_m; }
  bool exact() const { return !(k_per_m > 0.0); }
};

// The disparity error of this project's SGBM matcher on rendered textured views (docs/stereo.md), for stereo
// depth whose dataset records no sigma_d of its own.
inline constexpr double kMeasuredSgbmSigmaDPx = 0.20;

// The flatness tolerance: the smallest depth step the UAV cannot stand on, the paper's lower Canny threshold.
inline constexpr double kFlatnessToleranceM = 0.08;
// How many sigmas of a step between two points the flatness test needs to tell a step from noise.
inline constexpr double kResolveSigmas = 2.0;

// sigma of a depth step between two points of a footprint, each measured with sigma_z: sqrt(2) sigma_z.
inline double stepSigma(double sigma_z_m) { return 1.4142135623730951 * sigma_z_m; }

// The footprint's flatness is resolved where sigmas * stepSigma(sigma_z) <= tolerance: a step of the
// tolerance stands out of the noise.
inline bool stepResolved(double sigma_z_m, double tolerance_m = kFlatnessToleranceM, double sigmas = kResolveSigmas) {
  return sigmas * stepSigma(sigma_z_m) <= tolerance_m;
}

// The largest range at which the footprint is resolved: sigma_z(z) = tolerance / (sigmas sqrt 2). Infinity for
// exact depth.
double resolvedRange(const DepthNoise& noise, double tolerance_m = kFlatnessToleranceM, double sigmas = kResolveSigmas);

// Descend and confirm (docs/mission.md): the height above a site from which a camera tilted tilt_rad from nadir,
// looking at the site along its optical axis, sees the site's footprint resolved, with a margin: the site at
// 0.8 resolvedRange along the axis (height = depth cos(tilt)), within [1.5, 8] m; 8 m for exact depth.
double confirmationHeight(const DepthNoise& noise, double tilt_rad);

// The noise model drawn onto a depth image (CV_32FC1): every finite positive pixel gains sigma_z(z) times one
// Gaussian draw of rng, in row order, in float (the analytic worlds' noise, `dataset analytic --noise-k`).
void addDepthNoise(cv::Mat& depth_m, const DepthNoise& noise, SplitMix64& rng);

// sigma_m (CV_32FC1, the depth's size): noise.sigmaAt(z) at every valid pixel of depth_m, 0 elsewhere.
void depthSigmaMap(const cv::Mat& depth_m, const DepthRange& range, const DepthNoise& noise, cv::Mat& sigma_m);

// A pre-filter of the depth before the costmaps (docs/detector.md; each measured against the exact geometry in
// docs/stereo.md, `dataset stereo-error --prefilter`):
//  - median3 / median5: OpenCV's median over 3 x 3 / 5 x 5 (a hole counts as 0 in the median; a pixel whose
//    median comes out invalid keeps its own depth);
//  - bilateral: OpenCV's bilateral filter over 5 x 5 on the inverse depth, where a rig's noise is the same
//    everywhere (sigma_z / z^2 = k), with a range sigma of 2 k: depth steps of several sigmas stay steps; holes
//    take no weight. A no-op for exact depth (k = 0).
enum class DepthPrefilter { kNone, kMedian3, kMedian5, kBilateral };
// "none", "median3", "median5" or "bilateral"; std::invalid_argument naming the choices otherwise.
DepthPrefilter depthPrefilterFromName(const std::string& name);
std::string depthPrefilterName(DepthPrefilter filter);
// clean_m (CV_32FC1, 0 where valid is 0, as sanitizeDepth writes it) filtered in place; invalid pixels stay 0.
// scratch is reused between calls.
void prefilterDepth(cv::Mat& clean_m, const cv::Mat& valid, const DepthRange& range, DepthPrefilter filter,
                    const DepthNoise& noise, cv::Mat& scratch);

// Fills the sigma fields of each candidate that has none yet (sigma_flatness_m 0) from sigma_m at its pixel: sigma_height_m is sigma_z along the
// pixel's ray projected on z_W, sigma_flatness_m is stepSigma(sigma_z), resolved is stepResolved(sigma_z,
// tolerance_m, sigmas). A candidate outside the map, or where the map is 0, keeps 0, 0 and resolved. An empty
// map leaves every candidate as it is.
void attachDepthSigma(std::vector<Candidate>& candidates, const cv::Mat& sigma_m, const PinholeCamera& camera,
                      const Eigen::Isometry3d& T_W_C, double tolerance_m = kFlatnessToleranceM,
                      double sigmas = kResolveSigmas);

}  // namespace autoland
