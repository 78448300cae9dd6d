// autoland ros play, autoland dataset import-bag (ROS 1; built when ROS is: docs/onboard.md).
#include "cli.hpp"

#include <autoland/ros1/bag_import.hpp>
#include <autoland/ros1/play.hpp>

#include <iostream>
#include <memory>

namespace autoland::cli {

void addRos(CLI::App& app, Commands& out) {
  CLI::App* ros = app.add_subcommand("ros", "ROS 1: publish a dataset as a live camera");
  ros->require_subcommand(1);
  auto p = std::make_shared<ros1::PlayOptions>();
  auto dataset = std::make_shared<std::string>();
  CLI::App* play = ros->add_subcommand(
      "play", "Publish a dataset's frames (depth 32FC1, camera_info, the pose on /tf or as odometry) at a rate, to the ROS master of ROS_MASTER_URI");
  play->add_option("dataset", *dataset, "Dataset directory (with dataset.json)")->required();
  play->add_option("--rate", p->rate_hz, "Frames a second")->check(CLI::Range(1e-3, 1000.0))->capture_default_str();
  play->add_option("--scene", p->scenes, "Only these scenes (repeatable; default every scene)");
  play->add_option("--depth", p->depth, "truth or stereo (the dataset's depth_stereo)")
      ->check(CLI::IsMember({"truth", "stereo"}))
      ->capture_default_str();
  play->add_option("--world-frame", p->world_frame, "TF parent frame")->capture_default_str();
  play->add_option("--camera-frame", p->camera_frame, "TF child frame, the images' frame_id")->capture_default_str();
  play->add_option("--depth-topic", p->depth_topic, "Depth image topic")->capture_default_str();
  play->add_option("--info-topic", p->info_topic, "camera_info topic")->capture_default_str();
  play->add_option("--pose", p->pose, "tf (world frame -> camera frame on /tf) or odometry (nav_msgs/Odometry)")
      ->check(CLI::IsMember({"tf", "odometry"}))
      ->capture_default_str();
  play->add_option("--odom-topic", p->odom_topic, "Odometry topic, with --pose odometry")->capture_default_str();
  play->add_option("--wait", p->wait_s, "Seconds to wait for a subscriber to the depth topic (0: do not wait)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  play->add_option("--max-frames", p->max_frames, "Only the first N frames (0 = all)")->check(CLI::Range(0, 100000000));
  out.push_back({play, "ros play", [p, dataset] {
                   p->dataset = *dataset;
                   char name[] = "autoland";
                   char* argv[] = {name, nullptr};
                   const int n = ros1::playDataset(1, argv, *p);
                   std::cout << "published " << n << " frames of " << *dataset << " at " << p->rate_hz << " Hz\n";
                   return 0;
                 }});

  CLI::App* dataset_cmd = app.get_subcommand("dataset");
  auto b = std::make_shared<ros1::ImportBagOptions>();
  auto bag = std::make_shared<std::string>(), out_dir = std::make_shared<std::string>();
  CLI::App* import = dataset_cmd->add_subcommand(
      "import-bag", "Turn a recorded flight (a ROS 1 bag with depth, camera_info and TF) into a dataset: depth and poses, no truth");
  import->add_option("bag", *bag, "The .bag file")->required();
  import->add_option("--depth-topic", b->depth_topic, "Depth images: 32FC1 metres or 16UC1 millimetres")->required();
  import->add_option("--info-topic", b->info_topic, "Their camera_info")->required();
  import->add_option("--pose-frame", b->pose_frame, "The depth's optical frame in the bag's TF")->required();
  import->add_option("--world-frame", b->world_frame, "The world frame in the bag's TF")->capture_default_str();
  import->add_option("--scene", b->scene, "Scene id (default: the bag's file name)");
  import->add_option("--out", *out_dir, "Output dataset directory")->required();
  out.push_back({import, "dataset import-bag", [b, bag, out_dir] {
                   b->bag = *bag;
                   b->out = *out_dir;
                   const ros1::ImportBagSummary s = ros1::importBag(*b);
                   std::cout << "imported " << s.frames << " frames (" << s.duration_s << " s) from " << *bag << " into " << *out_dir;
                   if (s.skipped_no_pose + s.skipped_bad_image > 0) {
                     std::cout << "; skipped " << s.skipped_no_pose << " without a pose at their stamp, " << s.skipped_bad_image
                               << " unusable images";
                   }
                   std::cout << "\n";
                   return 0;
                 }});
}

}  // namespace autoland::cli
