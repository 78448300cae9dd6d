// `autoland ros play` and `autoland dataset import-bag` (docs/onboard.md): a dataset published as a live
// camera, and a recorded flight turned into a dataset.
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

struct ImportBagOptions {
  std::filesystem::path bag;
  std::string depth_topic;
  std::string info_topic;
  std::string pose_frame;              // the depth's optical frame, looked up in the bag's TF
  std::string world_frame = "world";
  std::filesystem::path out;           // the dataset written
  std::string scene;                   // empty: the bag's file name without extension
};

struct ImportBagSummary {
  int frames = 0;
  int skipped_no_pose = 0;
  int skipped_bad_image = 0;
  double duration_s = 0.0;
};

// Reads the bag twice: every /tf and /tf_static message into one transform buffer, and the first
// camera_info; then every depth image, whose pose is world_frame <- pose_frame at its stamp. Frames without
// a pose or with an unusable image are skipped and counted; no frame at all is an error. A message whose
// lengths exceed its size is skipped before roscpp reads it (an image counts as unusable). The dataset has
// depth and poses and no truth (docs/onboard.md says what eval does with it). Throws std::runtime_error
// (one line) on a missing or corrupt bag, a topic without messages, or intrinsics that change.
ImportBagSummary importBag(const ImportBagOptions& options);

}  // namespace autoland::ros1
