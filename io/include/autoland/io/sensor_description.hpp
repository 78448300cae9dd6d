// What dataset.json says of the sensor that made its depth (docs/conventions.md, "dataset.json"): the stereo rig, the
// matcher or model that turned its pairs into depth_stereo with all their parameters, and the noise added to a
// rendered depth. Written and read here, by io's DatasetWriter and DatasetReader; render, the mission's saved frames
// and `dataset analytic` pass it typed (datasets/sensor_description.hpp fills it from the stereo camera's settings).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace autoland::io {

// A rectified stereo pair: the right camera at T_W_R = T_W_C * translation(baseline_m, 0, 0), the same intrinsics.
struct RigDescription {
  double baseline_m = 0.0;
  double fb_px_m = 0.0;  // f b: a disparity in pixels times its depth in metres
  bool operator==(const RigDescription& o) const { return baseline_m == o.baseline_m && fb_px_m == o.fb_px_m; }
};

// OpenCV's semi-global block matcher as it ran (sensor::SgbmSettings).
struct SgbmDescription {
  int num_disparities = 0, block_size = 0, p1 = 0, p2 = 0;
  int uniqueness_ratio = 0, speckle_window_px = 0, speckle_range_px = 0, disp12_max_diff_px = 0;
  double image_noise_dn = 0.0;
  bool wls = false;
  double wls_min_confidence = 0.0;
  bool operator==(const SgbmDescription& o) const;
};

// The analytic model of the matcher's error (sensor::StereoModel): the disparity noise, its texture tables, the wrong
// matches and the holes.
struct StereoModelDescription {
  double sigma_d_px = 0.0, quantum_px = 0.0;
  std::vector<double> texture_dn, measured_share, wrong_share, sigma_d_by_texture;
  double pixel_locking = 0.0, sigma_wrong_px = 0.0;
  int blob_px = 0, block_size = 0, edge_px = 0;
  double edge_step_px = 0.0;
  bool operator==(const StereoModelDescription& o) const;
};

struct SensorDescription {
  std::optional<RigDescription> rig;  // none: no right camera
  std::string stereo = "none";        // how depth_stereo was made: sgbm, model or none
  // With a stereo method: the nearest range the matcher's disparities reach, the matcher and its model, and (a render
  // of a sweep) the disparity at the sweep's largest height.
  double nearest_m = 0.0;
  SgbmDescription sgbm;
  StereoModelDescription model;
  std::optional<double> disparity_at_max_height_px;
  // Noise added to a rendered depth: sigma_z = k z^2, independent per pixel (`dataset analytic --noise`); none: exact.
  std::optional<double> depth_noise_k_per_m;

  bool hasStereo() const { return stereo != "none"; }
  double baseline_m() const { return rig ? rig->baseline_m : 0.0; }
  bool operator==(const SensorDescription& o) const;
  bool operator!=(const SensorDescription& o) const { return !(*this == o); }
};

}  // namespace autoland::io
