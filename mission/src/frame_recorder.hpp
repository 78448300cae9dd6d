// `--save-frames`: the exploration's frames as a dataset (docs/conventions.md, "Dataset on disk") in OUT/frames, so
// that detect and eval run on what the mission saw; dataset.json says how they were made. Internal to
// autoland::mission. Not thread-safe.
#pragma once

#include "sensors.hpp"

#include <autoland/core/camera.hpp>
#include <autoland/core/frame_images.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/sensor_description.hpp>
#include <autoland/mission/mission.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace autoland::mission {

// The keys the mission adds to the frames' dataset.json: the mission's settings ("mission") and the seed.
nlohmann::ordered_json framesDescription(const MissionJob& job, const std::string& strategy);
// The frames' sensor: the stereo camera as `render` describes one with the same settings (rig, SGBM and its model,
// all their parameters), so that detect and eval take --depth stereo on the frames; or rendered depth, no rig.
io::SensorDescription framesSensor(const Sensors& sensors);

class FrameRecorder {
 public:
  // Writes root/dataset.json (camera, "autoland mission" as generator, the sensor, description's keys) and begins
  // the scene's manifest (scene.json the recipe).
  FrameRecorder(const std::filesystem::path& root, const PinholeCamera& camera, const io::SensorDescription& sensor,
                const nlohmann::ordered_json& description, const std::string& scene_id, const std::string& scene_json);
  // The frame's files and its line in frames.jsonl and poses.txt.
  void record(const io::FrameRecord& record, const FrameImages& images);

 private:
  io::DatasetWriter writer_;
};

}  // namespace autoland::mission
