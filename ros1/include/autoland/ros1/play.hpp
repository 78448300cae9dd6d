// `autoland ros play` (docs/onboard.md): a dataset published as a live camera.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace autoland::ros1 {

struct PlayOptions {
  std::filesystem::path dataset;
  std::vector<std::string> scenes;  // empty: every scene, in dataset.json's order
  double rate_hz = 2.0;             // frames a second
  std::string depth = "truth";      // truth or stereo
  std::string world_frame = "world";
  std::string camera_frame = "camera";
  std::string depth_topic = "depth";
  std::string info_topic = "camera_info";
  std::string pose = "tf";          // tf: on /tf; odometry: nav_msgs/Odometry on odom_topic instead
  std::string odom_topic = "odom";
  double wait_s = 10.0;             // for a subscriber to the depth topic before the first frame
  int max_frames = 0;               // 0 = all
};

// Publishes every frame: the pose on /tf (world_frame -> camera_frame) or as a nav_msgs/Odometry, camera_info,
// then the depth (32FC1, metres), all with one stamp, the start time plus the frame's index over the rate. Needs a ROS master
// (ROS_MASTER_URI); throws std::runtime_error with one line when there is none or the dataset is unusable.
// Returns the number of frames published.
int playDataset(int argc, char** argv, const PlayOptions& options);

}  // namespace autoland::ros1
