#include <autoland/base/rng.hpp>
#include <autoland/sensor/pose_drift.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace autoland::sensor {

void VioDriftModel::validate() const {
  auto check = [](const char* name, double v, double lo, double hi) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw std::invalid_argument(std::string("pose drift ") + name + " must be " + std::to_string(lo) + " to " +
                                  std::to_string(hi) + ", got " + std::to_string(v));
    }
  };
  check("position_rw_m_per_sqrt_m", position_rw_m_per_sqrt_m, 0.0, 10.0);
  check("yaw_rw_deg_per_sqrt_m", yaw_rw_deg_per_sqrt_m, 0.0, 10.0);
  check("gps_sigma_m", gps_sigma_m, 0.01, 100.0);
  check("gps_vertical_sigma_m", gps_vertical_sigma_m, 0.01, 100.0);
  check("gps_period_s", gps_period_s, 0.01, 3600.0);
  check("speed_m_s", speed_m_s, 0.1, 100.0);
  check("dwell_s", dwell_s, 0.0, 3600.0);
}

std::vector<PoseEstimate> estimatePoses(const std::vector<Eigen::Isometry3d>& path, const VioDriftModel& m, std::uint64_t seed) {
  m.validate();
  // The seed is hashed first: SplitMix64's own increment would make neighbouring seeds' streams one draw apart.
  SplitMix64 mix(seed ^ 0x5EED5EED0B5E55EDull);
  SplitMix64 rng(mix.next());
  std::vector<PoseEstimate> out;
  out.reserve(path.size());
  // Error state and its variance per axis (x, y, z), and the heading error (rad) with its variance. The
  // estimator starts at the first view aligned with a GPS fix: its error is one fix's.
  Eigen::Vector3d e = Eigen::Vector3d::Zero(), P = Eigen::Vector3d::Zero();
  const Eigen::Vector3d R(m.gps_sigma_m * m.gps_sigma_m, m.gps_sigma_m * m.gps_sigma_m, m.gps_vertical_sigma_m * m.gps_vertical_sigma_m);
  double e_yaw = 0.0, P_yaw = 0.0;
  const double q_pos = m.position_rw_m_per_sqrt_m * m.position_rw_m_per_sqrt_m;  // variance per metre
  const double yaw_rw = m.yaw_rw_deg_per_sqrt_m * M_PI / 180.0;
  const double q_yaw = yaw_rw * yaw_rw;
  double time = 0.0, distance = 0.0;
  auto fix = [&](double horizontal_step_m) {
    for (int k = 0; k < 3; ++k) {
      const double K = P[k] / (P[k] + R[k]);
      const double z = std::sqrt(R[k]) * rng.gaussian();  // the fix's error
      e[k] += K * (z - e[k]);
      P[k] *= 1.0 - K;
    }
    // Moving horizontally, two fixes observe the heading: sigma = atan(sqrt(2) sigma_gps / step). A climb
    // says nothing about it.
    if (horizontal_step_m > 0.0) {
      const double s = std::atan(std::sqrt(2.0) * m.gps_sigma_m / horizontal_step_m);
      const double Ry = s * s;
      const double K = P_yaw / (P_yaw + Ry);
      e_yaw += K * (s * rng.gaussian() - e_yaw);
      P_yaw *= 1.0 - K;
    }
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i == 0) {
      if (m.gps) {
        // Aligned with the first fix: its error, and its variance.
        for (int k = 0; k < 3; ++k) {
          P[k] = R[k];
          e[k] = std::sqrt(R[k]) * rng.gaussian();
        }
      }
    } else {
      const Eigen::Vector3d step = path[i].translation() - path[i - 1].translation();
      const double L = step.norm(), Lh = step.head<2>().norm();
      const double T = L / m.speed_m_s + m.dwell_s;
      // Sub-steps of one GPS period: drift over the distance of each, then a fix.
      const int n = m.gps ? std::max(1, static_cast<int>(std::ceil(T / m.gps_period_s))) : 1;
      for (int s = 0; s < n; ++s) {
        const double l = L / n;
        for (int k = 0; k < 3; ++k) {
          e[k] += std::sqrt(q_pos * l) * rng.gaussian();
          P[k] += q_pos * l;
        }
        e_yaw += std::sqrt(q_yaw * l) * rng.gaussian();
        P_yaw += q_yaw * l;
        if (m.gps) fix(Lh / n);
      }
      time += T;
      distance += L;
    }
    PoseEstimate p;
    p.time_s = time;
    p.distance_m = distance;
    p.position_error_m = e;
    p.yaw_error_deg = e_yaw * 180.0 / M_PI;
    p.T_W_C_est.linear() = Eigen::AngleAxisd(e_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * path[i].linear();
    p.T_W_C_est.translation() = path[i].translation() + e;
    out.push_back(p);
  }
  return out;
}

}  // namespace autoland::sensor
