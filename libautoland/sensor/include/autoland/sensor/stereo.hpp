// The UAV's stereo camera (docs/stereo.md): a rectified rig, OpenCV's semi-global block matcher on its
// image pair, and a fast analytic model of what that matcher measures. Depth error grows with the
// square of the range: dz = z^2 dd / (f b).
// Plain functions on images; thread-safe for different images.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/depth_noise.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace autoland::sensor {

// A rectified rig: the right camera at T_W_R = T_W_C * translation(b, 0, 0) (x is right in the OpenCV
// camera frame), the same intrinsics, no distortion.
struct StereoRig {
  double baseline_m = 0.12;  // the ZED's
  static constexpr double kMaxBaselineM = 2.0;

  Eigen::Isometry3d rightPose(const Eigen::Isometry3d& T_W_C) const {
    return T_W_C * Eigen::Translation3d(baseline_m, 0.0, 0.0);
  }
  double fb(const PinholeCamera& camera) const { return camera.fx * baseline_m; }  // px m
  double disparityPx(double z_m, const PinholeCamera& camera) const { return fb(camera) / z_m; }
  // Depth error of a disparity error sigma_d_px at range z_m: z^2 sigma_d / (f b).
  double depthSigmaM(double z_m, double sigma_d_px, const PinholeCamera& camera) const {
    return z_m * z_m * sigma_d_px / fb(camera);
  }
  // Throws std::invalid_argument with one line: a baseline that is not finite, zero, negative or longer
  // than kMaxBaselineM.
  void validate() const;
};

// OpenCV's StereoSGBM on the rig (calib3d): semi-global matching on 5 paths on grey images, sub-pixel
// disparity (1/16 px), a left-right consistency check and speckle filtering. forRig derives the
// disparity range from the nearest range the sweep allows.
struct SgbmSettings {
  int num_disparities = 32;     // a multiple of 16, above f b / nearest range
  int block_size = 5;           // odd, pixels
  int uniqueness_ratio = 10;    // percent margin of the best cost over the second best
  int speckle_window_px = 100;  // connected regions smaller than this are removed ...
  int speckle_range_px = 2;     // ... when their disparities vary by less than this
  int disp12_max_diff_px = 1;   // left-right consistency: largest allowed difference
  double image_noise_dn = 2.0;  // sensor noise added to each 8-bit grey image before matching (sigma)
  int p1() const { return 2 * block_size * block_size; }  // smoothness penalties: a quarter of OpenCV's
  int p2() const { return 8 * block_size * block_size; }  // suggestion (8 and 32 x area), measured
  bool wls = false;             // ximgproc's weighted-least-squares filter on the disparity (measured)
  double wls_min_confidence = 128;  // of its confidence map (0..255): pixels below are no measurement
  // Throws std::invalid_argument naming the bad member.
  void validate() const;
  // num_disparities = the multiple of 16 at or above f b / z_near + 1 (room for the sub-pixel fit), z_near
  // the planar depth of a point nearest_m away at the image's corner.
  static SgbmSettings forRig(const StereoRig& rig, const PinholeCamera& camera, double nearest_m);
};

// The disparity of the left image (CV_32FC1, pixels; 0 = no match) from an RGB pair (CV_8UC3, same size).
// The sensor noise is drawn from seed, so a frame's result is reproducible.
cv::Mat matchSgbm(const cv::Mat& left_rgb, const cv::Mat& right_rgb, const SgbmSettings& settings, std::uint64_t seed);

// Depth z = f b / d in metres (CV_32FC1, 0 = no measurement) of a disparity map, and back.
cv::Mat disparityToDepth(const cv::Mat& disparity_px, const StereoRig& rig, const PinholeCamera& camera);
cv::Mat depthToDisparity(const cv::Mat& depth_m, const StereoRig& rig, const PinholeCamera& camera);

// The analytic model of the matcher (docs/stereo.md says what each part reproduces, with numbers):
//  - Gaussian disparity noise, correlated over the matching block, of a standard deviation that falls with
//    the texture (sigma_d_by_texture) and is smallest at whole-pixel disparities and largest half-way
//    between them (SGBM's pixel locking: x (1 - l + 2 l sin^2(pi d)), l = pixel_locking, mean 1);
//  - quantisation to 1/16 px;
//  - no measurement where the right camera cannot see the point (occlusion, exact from the ray tracer,
//    or outside its image) and in SGBM's unmatched left band;
//  - texture: the share of pixels SGBM measures, and the share of those it gets wrong by half a pixel or
//    more, as functions of the left image's grey standard deviation over the block (tables measured on
//    rendered views), drawn as spatially coherent blobs as SGBM's holes and mismatches are;
//  - mixed depths at depth edges: the block straddling an edge takes the foreground's disparity over
//    edge_px pixels of the background (block-matching "fattening").
struct StereoModel {
  double sigma_d_px = kMeasuredSgbmSigmaDPx;  // 0.20, measured: SGBM's robust disparity error on rendered textured views (all levels)
  double quantum_px = 1.0 / 16;  // SGBM's sub-pixel step
  // At grey standard deviations texture_dn (ascending): the share measured, and the share of the measured
  // ones that are off by >= 0.5 px (their error: 0.5 px plus sigma_wrong_px, coherent over blob_px). The
  // shares are of the pixels SGBM could match: right of its left band, seen by the right camera.
  // Measured on the demo's 96 views (`autoland dataset stereo-error --json`, "texture"), at bin centres.
  std::vector<double> texture_dn = {0.25, 0.75, 1.25, 1.75, 2.25, 3.25, 4.25, 6.25, 8.25, 10.25, 12.25, 16.25, 20.25};
  std::vector<double> measured_share = {0.588, 0.683, 0.843, 0.949, 0.976, 0.986, 0.990, 0.995, 0.998, 0.998, 0.998, 0.998, 0.991};
  std::vector<double> wrong_share = {0.575, 0.533, 0.409, 0.170, 0.087, 0.027, 0.013, 0.005, 0.003, 0.002, 0.005, 0.006, 0.028};
  std::vector<double> sigma_d_by_texture = {0.32, 0.32, 0.32, 0.32, 0.288, 0.238, 0.217, 0.191, 0.178, 0.174, 0.173, 0.173, 0.251};
  double pixel_locking = 0.6;    // measured: SGBM's sigma_d at d ~ 1 and 2 px is 0.4 x its mean
  double sigma_wrong_px = 0.5;
  int blob_px = 15;
  int block_size = 5;
  int num_disparities = 32;
  int edge_px = 2;               // half the block
  double edge_step_px = 1.0;     // a disparity step larger than this within the block is an edge
  void validate() const;
  static StereoModel forSettings(const SgbmSettings& settings);
  // A table of texture_dn's length (measured_share, wrong_share, sigma_d_by_texture) at grey standard deviation
  // t: linear between the bin centres, the end values beyond them.
  double atTexture(const std::vector<double>& table, double t) const;
};

// visible_right: CV_8UC1, non-zero where the left pixel's surface point is seen by the right camera.
cv::Mat modelDisparity(const cv::Mat& depth_true_m, const cv::Mat& left_rgb, const cv::Mat& visible_right,
                       const StereoRig& rig, const PinholeCamera& camera, const StereoModel& model, std::uint64_t seed);

// Grey standard deviation over block x block (CV_32FC1), of the grey image the matcher sees.
cv::Mat localTexture(const cv::Mat& rgb, int block_size);

}  // namespace autoland::sensor
