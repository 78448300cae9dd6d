#include "frame_recorder.hpp"

#include <autoland/datasets/sensor_description.hpp>

namespace autoland::mission {

using ojson = nlohmann::ordered_json;

ojson framesDescription(const MissionJob& job, const std::string& strategy) {
  ojson extra;
  extra["mission"] = {{"strategy", strategy}, {"seed", job.seed}, {"rate_hz", job.rate_hz}, {"mount_tilt_deg", job.mount_tilt_deg}};
  extra["seed"] = job.seed;
  return extra;
}

io::SensorDescription framesSensor(const Sensors& sensors) {
  return datasets::stereoSensorDescription(sensors.stereo ? "sgbm" : "none", sensors.rig, sensors.cam.camera, sensors.sgbm,
                                           sensor::StereoModel::forSettings(sensors.sgbm), Sensors::kNearestM);
}

FrameRecorder::FrameRecorder(const std::filesystem::path& root, const PinholeCamera& camera, const io::SensorDescription& sensor,
                             const ojson& description, const std::string& scene_id, const std::string& scene_json)
    : writer_(root, camera, "autoland mission", sensor, description.dump()) {
  writer_.beginScene(scene_id, scene_json);
}

void FrameRecorder::record(const io::FrameRecord& record, const FrameImages& images) { writer_.writeFrame(record, images); }

}  // namespace autoland::mission
