// Pinhole camera of the conventions (docs/conventions.md, "Camera model"): no distortion, pixel (u, v)
// with integer u, v is the pixel's centre, back-projection p_C = z * ((u - cx) / fx, (v - cy) / fy, 1).
// Plain value type; thread-safe to share read-only.
#pragma once

#include <Eigen/Core>

namespace autoland {

struct PinholeCamera {
  int width = 640;    // image width in pixels
  int height = 480;   // image height in pixels
  double fx = 320.0;  // focal length in pixels, x
  double fy = 320.0;  // focal length in pixels, y
  double cx = 320.0;  // principal point, x (pixels)
  double cy = 240.0;  // principal point, y (pixels)

  // The conventions' default: 640 x 480, horizontal field of view 90 degrees.
  static PinholeCamera defaultCamera() { return PinholeCamera{}; }

  // Point in the camera frame C of pixel (u, v) at planar depth z_m.
  Eigen::Vector3d backProject(double u, double v, double z_m) const {
    return {z_m * (u - cx) / fx, z_m * (v - cy) / fy, z_m};
  }

  // Pixel of a point in C (z must be positive).
  Eigen::Vector2d project(const Eigen::Vector3d& p_C) const {
    return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy};
  }

  // The camera whose pixel (i, j) is this one's pixel (stride i, stride j): the same rays, every stride-th
  // pixel per axis (exactly the same for a power-of-two stride). stride >= 1.
  PinholeCamera subsampled(int stride) const {
    PinholeCamera c = *this;
    c.width = (width + stride - 1) / stride;
    c.height = (height + stride - 1) / stride;
    c.fx = fx / stride;
    c.fy = fy / stride;
    c.cx = cx / stride;
    c.cy = cy / stride;
    return c;
  }

  // Throws std::invalid_argument naming the bad value when the intrinsics are unusable: a size outside
  // 1 to 100,000 px, a focal length not in (0, 10^7] px, a principal point not finite or more than ten image
  // sizes off the image.
  void validate() const;

  bool operator==(const PinholeCamera& o) const {
    return width == o.width && height == o.height && fx == o.fx && fy == o.fy && cx == o.cx &&
           cy == o.cy;
  }
};

}  // namespace autoland
