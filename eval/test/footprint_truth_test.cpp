// The footprint check of descend-and-confirm (core/footprint_check.hpp) against eval's ground truth, on the
// analytic "mixed" world (a flat roof among rubble, ramps of 10 to 25 degrees, a pole) whose depth carries
// sigma_z = k z^2 per pixel: from the confirmation height of each k, the check confirms no site the truth calls
// unsafe, and it confirms sites on the flat roof.
#include <autoland/base/rng.hpp>
#include <autoland/core/footprint_check.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace autoland::eval {
namespace {

class FootprintAgainstTruth : public ::testing::TestWithParam<double> {};

TEST_P(FootprintAgainstTruth, ConfirmsNoUnsafeSiteAndTheFlatRoof) {
  const double k = GetParam();
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("mixed", 7);
  const SurfaceProbe probe = [&world](double x, double y, double* z, std::uint8_t* cls) {
    double t;
    const sim::Primitive* hit = nullptr;
    if (!world.castRay({x, y, 50.0}, {0.0, 0.0, -1.0}, &t, nullptr, &hit)) return false;
    *z = 50.0 - t;
    if (cls) *cls = hit->class_id;
    return true;
  };
  const PinholeCamera camera = PinholeCamera::defaultCamera();
  const DepthNoise noise{k};
  const double tilt = degToRad(20.0), h = confirmationHeight(noise, tilt);
  // Lines across the world: over the roof's edges (x -25 and -15) and the rubble around it, and past the pole
  // (x 30) on y = 0; along the ramps of 10, 14, 16 and 25 degrees (x 10 to 18) on y = -14, -5, 4 and 13, over
  // their low edges and their high walls.
  std::vector<Eigen::Vector2d> xy;
  for (double x = -27.0; x <= -13.0; x += 0.5) xy.emplace_back(x, 0.0);
  for (double x = 28.5; x <= 31.5; x += 0.5) xy.emplace_back(x, 0.0);
  for (const double y : {-14.0, -5.0, 4.0, 13.0}) {
    for (double x = 9.0; x <= 19.0; x += 1.0) xy.emplace_back(x, y);
  }
  int judged = 0, skipped = 0, safe = 0, confirmed = 0, confirmed_safe = 0, on_roof = 0;
  std::uint64_t seed = 1;
  for (const Eigen::Vector2d& q : xy) {
    double z;
    if (!probe(q.x(), q.y(), &z, nullptr)) continue;
    const Eigen::Vector3d site(q.x(), q.y(), z);
    const LandabilityMap lm = computeLandability(probe, cv::Rect2d(q.x() - 1.5, q.y() - 1.5, 3.0, 3.0), TruthParams());
    const bool truth = judgeSite(lm, site).safe;
    // The look point the mission would fly to, where a UAV can be: 0.4 m above the surface below it and
    // around it (the planner's radius); a view from inside the roof's box or a ramp is none.
    const Eigen::Vector3d look = site + Eigen::Vector3d(-h * std::tan(tilt), 0.0, h);
    bool clear = true;
    for (int a = -1; a < 8 && clear; ++a) {
      const double r = a < 0 ? 0.0 : 0.4, phi = kPi / 4 * a;
      double below;
      clear = !probe(look.x() + r * std::cos(phi), look.y() + r * std::sin(phi), &below, nullptr) || below + 0.4 < look.z();
    }
    if (!clear) {
      ++skipped;
      continue;
    }
    const Eigen::Isometry3d T = cameraPoseFromMount(look, tilt, 0.0);
    // Only the pixels the check reads: the box around the site's pixel, rendered with the same rays.
    PinholeCamera box = camera;
    const Eigen::Vector2d uv = camera.project(T.inverse() * site);
    const int half = static_cast<int>(std::ceil(2.0 * camera.fx * 0.7 / (T.inverse() * site).z())) + 1;
    const int u0 = std::max(0, static_cast<int>(uv.x()) - half), v0 = std::max(0, static_cast<int>(uv.y()) - half);
    box.width = std::min(camera.width, static_cast<int>(uv.x()) + half + 1) - u0;
    box.height = std::min(camera.height, static_cast<int>(uv.y()) + half + 1) - v0;
    box.cx -= u0;
    box.cy -= v0;
    cv::Mat depth = world.render(box, T).depth_m;
    SplitMix64 rng(seed++);
    addDepthNoise(depth, noise, rng);
    const FootprintCheck c = checkFootprint(depth, box, T, site, noise);
    EXPECT_TRUE(c.resolved) << "k " << k << ": the confirmation height does not resolve the footprint";
    ++judged;
    safe += truth;
    confirmed += c.confirms();
    confirmed_safe += c.confirms() && truth;
    on_roof += c.confirms() && std::fabs(q.x() + 20.0) < 4.0 && q.y() == 0.0;
    EXPECT_TRUE(!c.confirms() || truth) << "k " << k << ": confirmed an unsafe site at (" << q.x() << ", " << q.y()
                                    << "): slope " << c.slope_deg << " deg, largest residual " << c.max_residual_m
                                    << " m, ring " << c.ring_max_rise_m << " m";
  }
  EXPECT_GT(on_roof, 10) << "k " << k << ": the flat roof is not confirmed from " << h << " m";
  std::printf("k %.4f, from %.2f m: %d sites (%d more with no room for the UAV at the look point), %d safe in the truth; "
              "%d confirmed, %d of them safe\n", k, h, judged, skipped, safe, confirmed, confirmed_safe);
}

INSTANTIATE_TEST_SUITE_P(NoiseK, FootprintAgainstTruth, ::testing::Values(0.0005, 0.0026, 0.0052));

}  // namespace
}  // namespace autoland::eval
