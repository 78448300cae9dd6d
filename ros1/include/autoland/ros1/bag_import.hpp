// `autoland dataset import-bag` (docs/onboard.md): a recorded flight turned into a dataset.
#pragma once

#include <filesystem>
#include <string>

namespace autoland::ros1 {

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
