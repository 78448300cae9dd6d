// Pose estimates as a UAV's state estimator makes them (docs/stereo.md, "Pose estimates"): visual-inertial
// odometry that drifts as a random walk in position and yaw per metre flown, fused with GPS-like fixes of
// metre-level noise (a Kalman update per axis). Deterministic from the seed.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace autoland::sensor {

struct VioDriftModel {
  // Random-walk drift: the standard deviation grows with the square root of the distance flown.
  // 0.1 m/sqrt(m) is 1 m after 100 m (the order of 1 % of the distance reported for ROVIO-class VIO).
  double position_rw_m_per_sqrt_m = 0.1;
  double yaw_rw_deg_per_sqrt_m = 0.1;  // 1 degree after 100 m
  // GPS-like fixes: one per period of flight time, with per-axis Gaussian noise.
  double gps_sigma_m = 1.0;           // horizontal
  double gps_vertical_sigma_m = 2.0;  // vertical
  double gps_period_s = 1.0;
  bool gps = true;
  // Flight time along a sweep's camera path: the UAV flies between views at speed_m_s and dwells
  // dwell_s at each view (turning the gimbal, taking the picture).
  double speed_m_s = 5.0;
  double dwell_s = 1.0;
  // Throws std::invalid_argument naming the member on a negative, non-finite or absurd value.
  void validate() const;
};

struct PoseEstimate {
  Eigen::Isometry3d T_W_C_est = Eigen::Isometry3d::Identity();
  double time_s = 0.0;              // flight time at the view
  double distance_m = 0.0;          // distance flown to the view
  Eigen::Vector3d position_error_m = Eigen::Vector3d::Zero();  // estimate - truth
  double yaw_error_deg = 0.0;
};

// The estimates along a path of true camera poses, visited in order from the first. The estimate's
// error: position p_est = p + e, attitude R_est = Rz(e_yaw) R (a heading error about the world's z).
std::vector<PoseEstimate> estimatePoses(const std::vector<Eigen::Isometry3d>& path_T_W_C, const VioDriftModel& model,
                                        std::uint64_t seed);

}  // namespace autoland::sensor
