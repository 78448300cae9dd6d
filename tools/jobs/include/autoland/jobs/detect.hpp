// `autoland detect` as a library call: run a registered detector over the frames of a dataset, keep the
// global site list, write sites.json (and, on request, costmap pictures) for every scene.
#pragma once

#include <autoland/core/detector.hpp>
#include <autoland/io/dataset.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace autoland::jobs {

struct DetectJob {
  std::string method = "mittal";
  DetectorConfig config;
  // planned (a ranked list), low-battery (the method's emergency preset when it has one and no preset is
  // given, then the best site), lost-link (needs remote_station_W).
  std::string situation = "planned";
  std::filesystem::path dataset;
  std::filesystem::path out;
  std::vector<std::string> scenes;            // empty = every scene of the dataset
  bool save_costmaps = false;
  std::optional<Eigen::Vector3d> remote_station_W;  // for the lost-link choice
  int max_frames = 0;                         // 0 = all
  io::FrameSource source;                     // --depth truth|stereo, --pose truth|estimated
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

// The preset a detect run uses: the given one, or for low battery the method's emergency preset.
std::string presetForSituation(const std::string& method, const std::string& preset, const std::string& situation);

// Throws IoError (files) or std::invalid_argument (method, parameters) with a one-line message; nothing
// is written before the detector is built.
std::vector<DetectSummary> runDetectJob(const DetectJob& job, const DetectProgress& progress = {});

}  // namespace autoland::jobs
