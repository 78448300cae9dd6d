// The UAV's camera as the mission simulates it: the conventions' camera on its tilted mount, and with stereo depth
// (MissionJob::depth) the rectified rig and OpenCV's SGBM on the rendered pair; the noise of the depth that the
// detectors and the maps see, and the detectors' frame of a view. Internal to autoland::mission. Const member
// functions are thread-safe (the renderer's are).
#pragma once

#include <autoland/core/depth_noise.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/frame_images.hpp>
#include <autoland/mission/mission.hpp>
#include <autoland/plan/exploration.hpp>
#include <autoland/sensor/stereo.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

namespace autoland::datasets {
class EmbreeRenderer;
}

namespace autoland::mission {

// A frame's own seed (its stereo noise): the job's seed and the frame's index.
std::uint64_t frameSeed(std::uint64_t seed, int index);

struct Sensors {
  // The job's mount tilt; with stereo depth the rig's matcher (nearest range kNearestM) and its noise.
  explicit Sensors(const MissionJob& job);
  static constexpr double kNearestM = 2.0;  // the nearest range the matcher's disparities reach

  plan::MountedCamera cam;
  bool stereo = false;
  sensor::StereoRig rig;
  sensor::SgbmSettings sgbm;
  PinholeCamera map_camera;          // the camera subsampled by MissionJob::map_view_scale: the views only the maps see
  sensor::SgbmSettings map_sgbm;     // the matcher for map_camera's pair
  DepthNoise noise;  // the depth's: the rig's with stereo, none for the rendered depth

  // Renders the view at T_W_C into img; with stereo depth also the right image and SGBM's depth, its sensor noise
  // drawn from noise_seed. Returns the depth the detectors and the maps see (img's rendered or stereo depth).
  const cv::Mat& sense(const datasets::EmbreeRenderer& renderer, const Eigen::Isometry3d& T_W_C, FrameImages& img,
                       std::uint64_t noise_seed) const;
  // A view for the occupancy map only (the descent's, and with MissionJob::detect_hz the frames between detections):
  // with stereo depth the pair rendered and matched at map_camera (at map_view_scale 2 a quarter of the pixels, and
  // twice the full image's depth noise); with the rendered depth only the depth of every stride-th ray. The depth, the
  // camera it is in, and the stride in it that gives the same rays as every stride-th pixel of the full image.
  struct MapView {
    cv::Mat depth;
    PinholeCamera camera;
    int stride = 1;
  };
  MapView senseForMap(const datasets::EmbreeRenderer& renderer, const Eigen::Isometry3d& T_W_C, int stride, std::uint64_t noise_seed) const;
  // The detectors' frame of a sensed view, with the depth's sigma unless the depth is exact.
  DetectorFrame detectorFrame(const std::string& id, const cv::Mat& depth, const FrameImages& img, const Eigen::Isometry3d& T_W_C) const;
  // The height above a site where the rig resolves its footprint (MissionJob::confirm).
  double confirmHeight() const;
};

}  // namespace autoland::mission
