#include <autoland/core/pose.hpp>

#include <cmath>

namespace autoland {

Eigen::Isometry3d cameraPoseFromMount(const Eigen::Vector3d& position_W, double tilt_rad,
                                      double pan_rad) {
  const double ct = std::cos(tilt_rad), st = std::sin(tilt_rad);
  const double cp = std::cos(pan_rad), sp = std::sin(pan_rad);
  const Eigen::Vector3d forward(cp, sp, 0.0);    // body x
  const Eigen::Vector3d right(sp, -cp, 0.0);     // body -y
  const Eigen::Vector3d z_C = st * forward + Eigen::Vector3d(0, 0, -ct);
  const Eigen::Vector3d x_C = right;
  const Eigen::Vector3d y_C = z_C.cross(x_C);
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  T_W_C.linear().col(0) = x_C;
  T_W_C.linear().col(1) = y_C;
  T_W_C.linear().col(2) = z_C;
  T_W_C.translation() = position_W;
  return T_W_C;
}

}  // namespace autoland
