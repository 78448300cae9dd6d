// Poses and the camera mount of the conventions. T_W_C maps a point in the camera frame C to the world
// frame W (p_W = T_W_C * p_C). World: z up, x east, y north. Camera: OpenCV optical frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace autoland {

// Camera pose of the paper's sweep mount. pan_rad is the UAV's yaw about world z (0 = body x along world
// +x, counter-clockwise positive); tilt_rad = 0 looks straight down with the image top toward body
// forward, and tilt rotates the optical axis from nadir toward body forward:
// z_C = (sin t cos p, sin t sin p, -cos t) in W. The image's x axis is body right at every tilt.
Eigen::Isometry3d cameraPoseFromMount(const Eigen::Vector3d& position_W, double tilt_rad,
                                      double pan_rad);

constexpr double kPi = 3.14159265358979323846;
inline constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace autoland
