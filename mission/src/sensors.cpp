#include "sensors.hpp"

#include <autoland/core/pose.hpp>
#include <autoland/datasets/renderer.hpp>

#include <algorithm>

namespace autoland::mission {

std::uint64_t frameSeed(std::uint64_t seed, int index) {
  return seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) * 0xBF58476D1CE4E5B9ull + 1;
}

Sensors::Sensors(const MissionJob& job) : stereo(job.depth == "stereo") {
  cam.camera = PinholeCamera::defaultCamera();
  cam.tilt_rad = degToRad(job.mount_tilt_deg);
  if (stereo) {
    sgbm = sensor::SgbmSettings::forRig(rig, cam.camera, kNearestM);
    noise = DepthNoise::fromRig(sensor::StereoModel::forSettings(sgbm).sigma_d_px, rig.fb(cam.camera));
    map_camera = cam.camera.subsampled(job.map_view_scale);
    map_sgbm = sensor::SgbmSettings::forRig(rig, map_camera, kNearestM);
  }
}

const cv::Mat& Sensors::sense(const datasets::EmbreeRenderer& renderer, const Eigen::Isometry3d& T_W_C, FrameImages& img,
                              std::uint64_t noise_seed) const {
  renderer.render(cam.camera, T_W_C, img);
  if (!stereo) return img.depth_m;
  FrameImages right;
  renderer.render(cam.camera, rig.rightPose(T_W_C), right);
  img.rgb_right = right.rgb;
  img.depth_stereo_m = sensor::disparityToDepth(sensor::matchSgbm(img.rgb, img.rgb_right, sgbm, noise_seed), rig, cam.camera);
  return img.depth_stereo_m;
}

Sensors::MapView Sensors::senseForMap(const datasets::EmbreeRenderer& renderer, const Eigen::Isometry3d& T_W_C, int stride,
                                      std::uint64_t noise_seed) const {
  MapView v;
  if (!stereo) {
    v.camera = cam.camera.subsampled(stride);
    renderer.renderDepth(v.camera, T_W_C, v.depth);
    return v;
  }
  v.camera = map_camera;
  v.stride = std::max(1, stride * map_camera.width / cam.camera.width);
  FrameImages left, right;
  renderer.render(map_camera, T_W_C, left);
  renderer.render(map_camera, rig.rightPose(T_W_C), right);
  v.depth = sensor::disparityToDepth(sensor::matchSgbm(left.rgb, right.rgb, map_sgbm, noise_seed), rig, map_camera);
  return v;
}

DetectorFrame Sensors::detectorFrame(const std::string& id, const cv::Mat& depth, const FrameImages& img,
                                     const Eigen::Isometry3d& T_W_C) const {
  DetectorFrame f;
  f.frame_id = id;
  f.depth_m = depth;
  f.rgb = img.rgb;
  f.camera = cam.camera;
  f.T_W_C = T_W_C;
  if (!noise.exact()) depthSigmaMap(depth, DepthRange{}, noise, f.depth_sigma_m);
  f.depth_outliers = stereo;
  return f;
}

double Sensors::confirmHeight() const { return confirmationHeight(noise, cam.tilt_rad); }

}  // namespace autoland::mission
