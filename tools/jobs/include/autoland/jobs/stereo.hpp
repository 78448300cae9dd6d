// `autoland dataset stereo-error`: a dataset's stereo depth measured against its exact depth, per range
// bin, class and texture level (docs/stereo.md), as a table and as JSON (format "autoland-stereo-error").
#pragma once

#include <autoland/core/depth_noise.hpp>
#include <autoland/sensor/stereo_error.hpp>

#include <filesystem>
#include <functional>
#include <string>

namespace autoland::jobs {

struct StereoErrorJob {
  std::filesystem::path dataset;
  int max_frames = 0;  // per scene, 0 = all
  // Applied to the stereo depth before it is measured (prefilterDepth, with the rig's noise): what a detector's
  // pre-filter makes of it, against the exact geometry.
  DepthPrefilter prefilter = DepthPrefilter::kNone;
};

struct StereoErrorResult {
  sensor::StereoErrorStats stats;
  sensor::StereoRig rig;
  PinholeCamera camera;
  std::string method;        // the dataset's stereo method
  double model_sigma_d_px = 0;
  double sigma_d_px = 0;     // the rig's sigma_d the calibration scores (the dataset's, else the measured default)
  DepthPrefilter prefilter = DepthPrefilter::kNone;
  sensor::SigmaCalibration calibration;
};

// IoError when the dataset has no stereo depth.
StereoErrorResult measureStereoError(const StereoErrorJob& job, const std::function<void(int, int)>& progress = {});
std::string stereoErrorToJson(const StereoErrorResult& result);

}  // namespace autoland::jobs
