// Park's known answers (docs/baselines.md, section 2) on analytic worlds.
#include <autoland/baselines/baselines.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include "worlds.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace autoland::baselines {
namespace {

using namespace test;

TEST(Park, PurePlaneEnergyOnlyPicksTheNadir) {
  ParkParams p;
  p.w_d = 0;
  p.w_f = 0;
  p.w_e = 1;
  ParkDetector det(p);
  const DetectorOutput out = det.process(frameOf(ground(), kNadir20));
  ASSERT_FALSE(out.candidates.empty());
  EXPECT_LE(std::abs(out.candidates[0].u - 320), 8);
  EXPECT_LE(std::abs(out.candidates[0].v - 240), 8);
}

TEST(Park, BoxEdgesAvoidedAndDepthWeightPicksTheTop) {
  sim::AnalyticWorld w = ground();
  w.addBox({-2.5, -2.5, -0.5}, {2.5, 2.5, 2.0}, SemanticClass::kHouses);
  ParkDetector det;
  const DetectorOutput out = det.process(frameOf(w, kNadir20));
  ASSERT_FALSE(out.candidates.empty());
  for (const Candidate& c : out.candidates) {
    const double ex = 2.5 - std::fabs(c.p_W.x()), ey = 2.5 - std::fabs(c.p_W.y());
    const double to_edge = (ex > 0 && ey > 0) ? std::min(ex, ey) : std::hypot(std::min(ex, 0.0), std::min(ey, 0.0));
    EXPECT_GE(to_edge, kReff) << c.p_W.transpose();
  }
  ParkParams p;
  p.w_d = 1;
  p.w_f = 0;
  p.w_e = 0;
  ParkDetector depth_only(p);
  const DetectorOutput top = depth_only.process(frameOf(w, kNadir20));
  ASSERT_FALSE(top.candidates.empty());
  EXPECT_NEAR(top.candidates[0].p_W.z(), 2.0, 1e-6);
}

TEST(Park, FlatPatchAmongTilesWins) {
  const Eigen::Vector2d flat(3.0, -2.0);
  ParkDetector det;
  const DetectorOutput out = det.process(frameOf(tiles(12, 9, flat), kNadir20));
  ASSERT_FALSE(out.candidates.empty());
  const Eigen::Vector3d b = out.candidates[0].p_W;
  EXPECT_LE(std::max(std::fabs(b.x() - flat.x()), std::fabs(b.y() - flat.y())), 1.5 - kReff) << b.transpose();
}

TEST(Park, NoWindowWithTooManyInvalidPixels) {
  DetectorFrame f = frameOf(ground(), kNadir20);
  f.depth_m(cv::Rect(200, 150, 120, 100)).setTo(std::numeric_limits<float>::quiet_NaN());
  ParkDetector det;
  det.process(f);
  ASSERT_FALSE(det.scoredWindows().empty());
  for (const Candidate& c : det.scoredWindows()) {
    const int r = static_cast<int>(std::ceil(kCam.fx * kReff / 20.0));
    int total = 0, bad = 0;
    for (int dv = -r; dv <= r; ++dv) {
      for (int du = -r; du <= r; ++du) {
        if (du * du + dv * dv > r * r) continue;
        ++total;
        bad += !std::isfinite(f.depth_m.at<float>(c.v + dv, c.u + du));
      }
    }
    EXPECT_LE(bad, 0.1 * total) << c.u << "," << c.v;
  }
}


}  // namespace
}  // namespace autoland::baselines
