// `autoland dataset stereo-error`: a dataset's stereo depth measured against its exact depth, per range
// bin, class and texture level (docs/stereo.md), as a table and as JSON (format "autoland-stereo-error").
#pragma once

#include <autoland/sensor/stereo_error.hpp>

#include <filesystem>
#include <functional>
#include <string>

namespace autoland::jobs {

struct StereoErrorJob {
  std::filesystem::path dataset;
  int max_frames = 0;  // per scene, 0 = all
};

struct StereoErrorResult {
  sensor::StereoErrorStats stats;
  sensor::StereoRig rig;
  PinholeCamera camera;
  std::string method;        // the dataset's stereo method
  double model_sigma_d_px = 0;
};

// IoError when the dataset has no stereo depth.
StereoErrorResult measureStereoError(const StereoErrorJob& job, const std::function<void(int, int)>& progress = {});
std::string stereoErrorJson(const StereoErrorResult& result);

}  // namespace autoland::jobs
