#include "frame_recorder.hpp"

namespace autoland::mission {

using ojson = nlohmann::ordered_json;

ojson framesDescription(const MissionJob& job, const std::string& strategy, const Sensors& sensors) {
  ojson extra;
  extra["mission"] = {{"strategy", strategy}, {"seed", job.seed}, {"rate_hz", job.rate_hz}, {"mount_tilt_deg", job.mount_tilt_deg}};
  extra["seed"] = job.seed;
  ojson st = {{"method", sensors.stereo ? "sgbm" : "none"}};
  if (sensors.stereo) {
    const sensor::StereoRig& rig = sensors.rig;
    const sensor::SgbmSettings& sgbm = sensors.sgbm;
    extra["rig"] = {{"type", "rectified stereo"}, {"baseline_m", rig.baseline_m},
                    {"right_camera", "T_W_R = T_W_C * translation(baseline_m, 0, 0), the same intrinsics"},
                    {"fb_px_m", rig.fb(sensors.cam.camera)}};
    st["nearest_m"] = 2.0;
    st["sgbm"] = {{"mode", "SGBM (5 paths)"}, {"num_disparities", sgbm.num_disparities}, {"block_size", sgbm.block_size},
                  {"P1", sgbm.p1()}, {"P2", sgbm.p2()}, {"image_noise_dn", sgbm.image_noise_dn}};
    st["model"] = {{"sigma_d_px", sensor::StereoModel::forSettings(sgbm).sigma_d_px}};
  }
  extra["stereo"] = st;
  return extra;
}

FrameRecorder::FrameRecorder(const std::filesystem::path& root, const PinholeCamera& camera, const ojson& description,
                             const std::string& scene_id, const std::string& scene_json)
    : writer_(root, camera, "autoland mission", description.dump()) {
  writer_.beginScene(scene_id, scene_json);
}

void FrameRecorder::record(const io::FrameRecord& record, const FrameImages& images) { writer_.writeFrame(record, images); }

}  // namespace autoland::mission
