// The ROS 1 node autoland_detector (docs/onboard.md, "The ROS node"): LandingSiteStream on a live depth
// stream. Subscribes to depth (sensor_msgs/Image, 32FC1 metres or 16UC1 millimetres) and camera_info,
// synchronised by stamp, with the camera's pose from TF (world_frame <- the image's frame at its stamp) or
// from a nav_msgs/Odometry on odom with the same stamp; publishes ~candidates (geometry_msgs/PoseArray),
// ~clusters (visualization_msgs/MarkerArray, score as colour), ~site (geometry_msgs/PoseStamped, the site
// for the situation) and ~timing (diagnostic_msgs/DiagnosticArray) for every frame. With ~terrain_map true the
// stream fuses a terrain map (core/stream.hpp) and the node also publishes ~terrain_landability
// (nav_msgs/OccupancyGrid: 0 resolved-safe, 50 unresolved, 100 resolved-unsafe, -1 unjudged) and ~terrain_heights
// (sensor_msgs/PointCloud2: x, y, z, variance of every known cell), both for RViz.
#pragma once

#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/stream.hpp>

#include <ros/ros.h>

#include <memory>
#include <string>

namespace autoland::ros1 {

struct NodeConfig {
  MittalParams params;
  StreamOptions stream;
  std::string pose_source = "tf";  // tf or odometry
  std::string world_frame = "world";
  int queue_size = 10;
  double tf_timeout_s = 0.5;
};

// The private parameters (the command line's names, with its checks): preset, weights [c1, c2, c3, c4],
// threshold, uav_radius, params {NAME: VALUE} (any of the method's parameters), situation, remote_station
// [x, y, z], and the node's own: pose_source, world_frame, queue_size, tf_timeout, site_capacity,
// eviction_cell, terrain_map (bool; the preset's weights go to the map's sites). Throws std::invalid_argument with one line naming the bad parameter.
NodeConfig readNodeConfig(const ros::NodeHandle& private_nh);

// Marker colour of a cluster's score: red at the threshold, green at 1 (r = 1 - f, g = f, f = (score -
// threshold) / (1 - threshold) clamped to [0, 1]); scoreFromColour inverts it.
void scoreColour(double score, double threshold, float* r, float* g, float* b);
double scoreFromColour(float g, double threshold);

class DetectorNode {
 public:
  DetectorNode(ros::NodeHandle nh, ros::NodeHandle private_nh, const NodeConfig& config);
  ~DetectorNode();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autoland::ros1
