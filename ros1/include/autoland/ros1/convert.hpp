// Conversions between ROS 1 messages and autoland's types. Frames: the camera frame C is the ROS optical
// frame (x right, y down, z forward), as in docs/conventions.md; a transform world <- camera from TF or the
// pose of an Odometry message is T_W_C.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/terrain_map.hpp>
#include <autoland/core/terrain_sites.hpp>

#include <Eigen/Geometry>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <opencv2/core.hpp>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>
#include <vector>

namespace autoland::ros1 {

// Planar depth in metres (CV_32FC1) of a 32FC1 (metres) or 16UC1 (millimetres, 0 = no measurement) image.
// Throws std::invalid_argument naming the encoding, the size or the step that is wrong.
cv::Mat depthFromImage(const sensor_msgs::Image& image);
// A 32FC1 image (metres) of a depth map, little-endian, dense rows.
sensor_msgs::Image imageFromDepth(const cv::Mat& depth_m, const std::string& frame_id, const ros::Time& stamp);

// The pinhole intrinsics of a camera_info (K and the size; a rectified image is expected, so D is not used).
// Throws std::invalid_argument when K or the size is unusable.
PinholeCamera cameraFromInfo(const sensor_msgs::CameraInfo& info);
sensor_msgs::CameraInfo infoFromCamera(const PinholeCamera& camera, const std::string& frame_id, const ros::Time& stamp);

Eigen::Isometry3d isometryFromTransform(const geometry_msgs::Transform& t);
Eigen::Isometry3d isometryFromPose(const geometry_msgs::Pose& p);
geometry_msgs::Transform transformFromIsometry(const Eigen::Isometry3d& T);
geometry_msgs::Pose poseFromIsometry(const Eigen::Isometry3d& T);

// Tilt and pan of the conventions' mount (autoland/core/pose.hpp) that a camera pose has, in degrees:
// tilt from nadir, pan in [0, 360).
void mountAngles(const Eigen::Isometry3d& T_W_C, double* tilt_deg, double* pan_deg);

// The terrain map's landability as an occupancy grid over its window, one cell per site lattice point (stride_cells
// map cells; the grid's origin the window's corner, z 0, no rotation; row-major from the corner, x along a row):
// 0 where the site there is resolved-safe, 50 unresolved, 100 resolved-unsafe, -1 where no footprint was judged.
// `judged` is TerrainSiteFinder::judged() of the same map (all states).
nav_msgs::OccupancyGrid landabilityGrid(const TerrainMap& map, const std::vector<TerrainSite>& judged, int stride_cells,
                                        const std::string& frame_id, const ros::Time& stamp);
// The terrain map's heights as a point cloud, one point per known cell at its centre: fields x, y, z and variance
// (float32, metres and square metres), unorganised (height 1), dense.
sensor_msgs::PointCloud2 heightCloud(const TerrainMap& map, const std::string& frame_id, const ros::Time& stamp);

}  // namespace autoland::ros1
