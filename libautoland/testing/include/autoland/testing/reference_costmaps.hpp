// Reference implementations of three costmap stages on OpenCV alone (see reference_costmaps.cpp); same
// signatures and contracts as autoland/core/costmaps.hpp.
#pragma once

#include <autoland/core/camera.hpp>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace autoland::testing {

void depthEdges(const cv::Mat& clean_m, double canny_low_m, double canny_high_m, cv::Mat& edges);
void flatnessRaw(const cv::Mat& edges, const cv::Mat& valid, bool border_is_edge, cv::Mat& J_FL_px);
void surfaceNormalsWorld(const cv::Mat& clean_m, const cv::Mat& valid, const PinholeCamera& camera,
                         const Eigen::Matrix3d& R_W_C, int window_px, cv::Mat& normals_W,
                         cv::Mat& normal_valid);

}  // namespace autoland::testing
