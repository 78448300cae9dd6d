// The cameras and frames that tests of every part build: the conventions' default camera, the same field of view at
// a smaller size, and a detector frame of an analytic world seen from a pose.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/sim/analytic_world.hpp>

namespace autoland::testing {

// The conventions' default camera: 640 x 480, horizontal field of view 90 degrees.
inline const PinholeCamera kCam = PinholeCamera::defaultCamera();

// A camera with the default's 90-degree field of view at width x height pixels (the principal point at the centre),
// so that thousands of frames take seconds.
inline PinholeCamera smallCamera(int width, int height) {
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = width / 2.0;
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  return c;
}

// The exact depth of `world` seen by `camera` at T_W_C, as a detector frame (no colour, no sigma map).
inline DetectorFrame analyticFrame(const sim::AnalyticWorld& world, const Eigen::Isometry3d& T_W_C,
                                   const PinholeCamera& camera = kCam) {
  DetectorFrame f;
  f.camera = camera;
  f.T_W_C = T_W_C;
  f.depth_m = world.render(camera, T_W_C).depth_m;
  return f;
}

}  // namespace autoland::testing
