// Frames shared by the benchmark and the PCL cross-check: analytic views with exact normals.
#pragma once

#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <opencv2/core.hpp>

#include <cmath>
#include <string>

namespace autoland::testing {

struct ReferenceFrame {
  std::string name;
  PinholeCamera camera = PinholeCamera::defaultCamera();
  Eigen::Isometry3d T_W_C;
  FrameImages view;
};

// "rubble": nadir at 15 m over the flat roof among rubble; "ramps": nadir at 12 m over the 16-degree
// ramp; "tilted": 30-degree tilt over the rubble field.
inline ReferenceFrame referenceFrame(const std::string& name) {
  ReferenceFrame f;
  f.name = name;
  if (name == "ramps") {
    const auto world = sim::AnalyticWorld::named("ramps", 1);
    f.T_W_C = cameraPoseFromMount({0.0, 4.0, 12.0}, 0.0, 0.0);
    f.view = world.render(f.camera, f.T_W_C);
  } else {
    const auto world = sim::AnalyticWorld::named("flat-roof", 1);
    f.T_W_C = name == "tilted" ? cameraPoseFromMount({-12.0, 0.0, 15.0}, degToRad(30.0), 0.0)
                               : cameraPoseFromMount({0.0, 0.0, 15.0}, 0.0, 0.0);
    f.view = world.render(f.camera, f.T_W_C);
  }
  return f;
}

// Pixels where a normal is well defined at the estimators' scale: the 7x7 neighbourhood lies on one
// primitive and its exact normals stay within 10 degrees of the centre's (no crease, no silhouette).
inline cv::Mat comparableMask(const ReferenceFrame& f) {
  cv::Mat mask(f.view.depth_m.size(), CV_8UC1, cv::Scalar(0));
  const double min_cos = std::cos(10.0 * kPi / 180.0);
  for (int v = 3; v + 3 < mask.rows; ++v) {
    for (int u = 3; u + 3 < mask.cols; ++u) {
      const int inst = f.view.instance.at<int>(v, u);
      if (inst == 0) continue;
      const cv::Vec3f n0 = f.view.normals_C.at<cv::Vec3f>(v, u);
      bool ok = true;
      for (int dv = -3; dv <= 3 && ok; ++dv) {
        for (int du = -3; du <= 3 && ok; ++du) {
          ok = f.view.instance.at<int>(v + dv, u + du) == inst &&
               n0.dot(f.view.normals_C.at<cv::Vec3f>(v + dv, u + du)) >= min_cos;
        }
      }
      if (ok) mask.at<unsigned char>(v, u) = 255;
    }
  }
  return mask;
}

// Mean angle (degrees) between estimated world normals and the exact normals rotated into the world,
// over the pixels of `mask` (comparableMask, intersected with every compared method's valid pixels).
inline double meanAngularErrorDeg(const ReferenceFrame& f, const cv::Mat& normals_W, const cv::Mat& mask,
                                  int* count_out = nullptr) {
  const Eigen::Matrix3d R = f.T_W_C.linear();
  double sum = 0.0;
  int count = 0;
  for (int v = 0; v < normals_W.rows; ++v) {
    for (int u = 0; u < normals_W.cols; ++u) {
      if (!mask.at<unsigned char>(v, u)) continue;
      const cv::Vec3f nc = f.view.normals_C.at<cv::Vec3f>(v, u);
      const Eigen::Vector3d truth = R * Eigen::Vector3d(nc[0], nc[1], nc[2]);
      const cv::Vec3f ne = normals_W.at<cv::Vec3f>(v, u);
      const double c = truth.dot(Eigen::Vector3d(ne[0], ne[1], ne[2]));
      sum += std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / kPi;
      ++count;
    }
  }
  if (count_out) *count_out = count;
  return count > 0 ? sum / count : 0.0;
}

}  // namespace autoland::testing
