// `autoland detect` as a library call: run a registered detector over the frames of a dataset, keep the
// global site list, write sites.json (and, on request, costmap pictures) for every scene.
#pragma once

#include <autoland/core/detector.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace autoland::io {

struct DetectJob {
  std::string method = "mittal";
  DetectorConfig config;
  std::filesystem::path dataset;
  std::filesystem::path out;
  std::vector<std::string> scenes;            // empty = every scene of the dataset
  bool save_costmaps = false;
  std::optional<Eigen::Vector3d> remote_station_W;  // for the lost-link choice
  int max_frames = 0;                         // 0 = all
};

struct DetectSummary {
  std::string scene_id;
  std::filesystem::path sites_json;
  std::filesystem::path pictures_dir;  // empty unless save_costmaps
  int frames = 0;
  std::size_t candidates = 0;
  std::size_t sites = 0;
  std::size_t clusters = 0;
};

// Progress callback: scene, frame index, frame count.
using DetectProgress = std::function<void(const std::string&, int, int)>;

// Throws IoError (files) or std::invalid_argument (method, parameters) with a one-line message.
std::vector<DetectSummary> runDetectJob(const DetectJob& job, const DetectProgress& progress = {});

}  // namespace autoland::io
