// Conversions between ROS 1 messages and autoland's types. Frames: the camera frame C is the ROS optical
// frame (x right, y down, z forward), as in docs/conventions.md; a transform world <- camera from TF or the
// pose of an Odometry message is T_W_C.
#pragma once

#include <autoland/core/camera.hpp>

#include <Eigen/Geometry>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <opencv2/core.hpp>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <string>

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

}  // namespace autoland::ros1
