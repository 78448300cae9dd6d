// The ground truth of a footprint on an analytic world, for the detector tests.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <Eigen/Core>

#include <cmath>

namespace autoland::testing {

// True when a UAV of radius r centred at p_W would sit on one level-ish surface: vertical rays at the
// centre and on a ring of radius r all hit within max_dz of the centre height (no edge, no hole, no obstacle).
inline bool footprintSupported(const sim::AnalyticWorld& world, const Eigen::Vector3d& p_W, double r, double max_dz) {
  double t0;
  if (!world.castRay(p_W + Eigen::Vector3d(0, 0, 50), Eigen::Vector3d(0, 0, -1), &t0, nullptr, nullptr)) return false;
  const double z0 = p_W.z() + 50 - t0;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * kPi * k / 24;
    const Eigen::Vector3d q = p_W + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0) + Eigen::Vector3d(0, 0, 50);
    double t;
    if (!world.castRay(q, Eigen::Vector3d(0, 0, -1), &t, nullptr, nullptr)) return false;
    if (std::fabs((q.z() - t) - z0) > max_dz) return false;
  }
  return true;
}

}  // namespace autoland::testing
