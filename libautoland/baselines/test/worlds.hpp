// Analytic worlds and frames the baselines' tests share (docs/baselines.md, the tests of sections 2-5).
#pragma once

#include <autoland/base/rng.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <cmath>
#include <cstdint>

namespace autoland::baselines::test {

using testing::kCam;

inline DetectorFrame frameOf(const sim::AnalyticWorld& world, const Eigen::Isometry3d& T) {
  return testing::analyticFrame(world, T);
}

inline sim::AnalyticWorld ground() {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  return w;
}

// Random 0.3 m tiles (0 to 0.3 m high) over [-xr, xr] x [-yr, yr], except a flat 3 m x 3 m square at
// `flat` (its top at 0.15 m).
inline sim::AnalyticWorld tiles(double xr, double yr, const Eigen::Vector2d& flat, double tile = 0.3, double hmax = 0.3,
                         std::uint64_t seed = 11) {
  sim::AnalyticWorld w = ground();
  SplitMix64 rng(seed);
  for (double x = -xr; x < xr; x += tile) {
    for (double y = -yr; y < yr; y += tile) {
      const double cx = x + tile / 2, cy = y + tile / 2;
      if (std::fabs(cx - flat.x()) < 1.5 && std::fabs(cy - flat.y()) < 1.5) continue;
      w.addBox({x, y, -0.5}, {x + tile, y + tile, rng.uniform(0.0, hmax)}, SemanticClass::kRocks);
    }
  }
  w.addBox({flat.x() - 1.5, flat.y() - 1.5, -0.5}, {flat.x() + 1.5, flat.y() + 1.5, 0.15}, SemanticClass::kRocks);
  return w;
}

inline const Eigen::Isometry3d kNadir20 = cameraPoseFromMount({0, 0, 20}, 0.0, 0.0);
inline constexpr double kReff = 0.26 * 1.2;

}  // namespace autoland::baselines::test
