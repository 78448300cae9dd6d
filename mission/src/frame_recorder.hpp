// `--save-frames`: the exploration's frames as a dataset (docs/conventions.md, "Dataset on disk") in OUT/frames, so
// that detect and eval run on what the mission saw; dataset.json says how they were made. Internal to
// autoland::mission. Not thread-safe.
#pragma once

#include "sensors.hpp"

#include <autoland/core/camera.hpp>
#include <autoland/core/frame_images.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/mission/mission.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace autoland::mission {

// The keys the mission adds to the frames' dataset.json: the mission's settings ("mission"), the seed, and the stereo
// camera as `render` records it ("rig" with stereo depth, "stereo"), so that detect and eval take --depth stereo on the
// frames.
nlohmann::ordered_json framesDescription(const MissionJob& job, const std::string& strategy, const Sensors& sensors);

class FrameRecorder {
 public:
  // Writes root/dataset.json (camera, "autoland mission" as generator, description's keys) and begins the scene's
  // manifest (scene.json the recipe).
  FrameRecorder(const std::filesystem::path& root, const PinholeCamera& camera, const nlohmann::ordered_json& description,
                const std::string& scene_id, const std::string& scene_json);
  // The frame's files and its line in frames.jsonl and poses.txt.
  void record(const io::FrameRecord& record, const FrameImages& images);

 private:
  io::DatasetWriter writer_;
};

}  // namespace autoland::mission
