// The terrain map (core/terrain_map.hpp) on analytic worlds: the fused height and its variance, the window that moves
// with the UAV, a higher surface that appears, and bad input that leaves the map as it was.
#include <autoland/base/rng.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/core/terrain_map.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland {
namespace {

const PinholeCamera& kTerrainCam = testing::kCam;

sim::AnalyticWorld terrainGroundWith(double box_top_m) {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  if (box_top_m > 0) w.addBox({-1.0, -1.0, 0.0}, {1.0, 1.0, box_top_m}, SemanticClass::kRocks);
  return w;
}

const Eigen::Isometry3d kTerrainNadir10 = cameraPoseFromMount({0.3, 0.2, 10.0}, 0.0, 0.0);

// A window of 30 m holds the whole view of the default camera from 10 m (20 m x 15 m).
TerrainMapParams wideWindow() {
  TerrainMapParams p;
  p.cells = 600;
  return p;
}

TEST(TerrainMap, ExactDepthGivesTheSurfacesHeightsToTheFloor) {
  TerrainMap map(wideWindow());
  const sim::AnalyticWorld world = terrainGroundWith(2.0);
  const std::size_t fused = map.fuse(world.render(kTerrainCam, kTerrainNadir10).depth_m, kTerrainCam, kTerrainNadir10, DepthNoise{});
  EXPECT_EQ(fused, static_cast<std::size_t>(kTerrainCam.width * kTerrainCam.height));  // every pixel hits, all within the window
  ASSERT_NE(map.cell(0.0, 0.0), nullptr);
  EXPECT_NEAR(map.cell(0.0, 0.0)->height_m, 2.0, 1e-4);  // the box's top
  EXPECT_NEAR(map.cell(4.0, 4.0)->height_m, 0.0, 1e-4);  // the ground
  EXPECT_GE(map.cell(4.0, 4.0)->variance_m2, 0.0f);
  EXPECT_LE(map.cell(4.0, 4.0)->variance_m2, 0.002f * 0.002f);
}

TEST(TerrainMap, NoisyDepthConvergesAndTheVarianceShrinksWithEveryLook) {
  TerrainMap map;
  const sim::AnalyticWorld world = terrainGroundWith(0.0);
  const DepthNoise noise{0.0026};  // the 12 cm rig: sigma_z 26 cm at 10 m
  SplitMix64 rng(5);
  double var_after_one = 0.0;
  for (int k = 0; k < 20; ++k) {
    cv::Mat d = world.render(kTerrainCam, kTerrainNadir10).depth_m;
    addDepthNoise(d, noise, rng);
    map.fuse(d, kTerrainCam, kTerrainNadir10, noise);
    if (k == 0) var_after_one = map.cell(1.0, 1.0)->variance_m2;
  }
  // Every pixel of a nadir view at 10 m is about 3 cm: a 5 cm cell gets a few per frame.
  int outside = 0, cells = 0;
  for (double x = -2.0; x < 2.0; x += 0.05) {
    for (double y = -2.0; y < 2.0; y += 0.05) {
      const TerrainCell* c = map.cell(x + 0.025, y + 0.025);
      ASSERT_TRUE(c && c->known());
      ++cells;
      if (std::fabs(c->height_m) > 3.0 * std::sqrt(c->variance_m2)) ++outside;
    }
  }
  EXPECT_LT(outside, cells / 50);  // within 3 sigma but for a few (0.3 % expected)
  const TerrainCell* c = map.cell(1.0, 1.0);
  EXPECT_GE(c->hits, 18u);  // one look a frame (an unlucky look may fall outside the gate)
  EXPECT_LE(c->hits, 20u);
  EXPECT_NEAR(c->variance_m2 * c->hits / var_after_one, 1.0, 0.15);  // looks of about the same variance
}

TEST(TerrainMap, ThePixelsOfOneFrameInACellAreOneLookOfTheirIndependentGroups) {
  // From 1 m a 5 cm cell holds 16 x 16 pixels of the default camera: 256 pixels, 256 / 25 independent groups.
  TerrainMap map(wideWindow());
  const sim::AnalyticWorld world = terrainGroundWith(0.0);
  const Eigen::Isometry3d low = cameraPoseFromMount({0.3, 0.2, 1.0}, 0.0, 0.0);
  const DepthNoise noise{0.02};  // sigma_z 2 cm at 1 m
  SplitMix64 rng(7);
  cv::Mat d = world.render(kTerrainCam, low).depth_m;
  addDepthNoise(d, noise, rng);
  map.fuse(d, kTerrainCam, low, noise);
  const TerrainCell* c = map.cell(0.325, 0.225);
  ASSERT_TRUE(c && c->known());
  EXPECT_EQ(c->hits, 1u);
  const double per_pixel = 0.02 * 0.02, groups = 256.0 / 25.0;
  EXPECT_NEAR(c->variance_m2, per_pixel / groups, 0.25 * per_pixel / groups);
  EXPECT_LT(std::fabs(c->height_m), 4.0 * std::sqrt(per_pixel / 256.0) + 1e-3);  // the mean of its pixels
}

TEST(TerrainMap, ASigmaMapFusesAsItsNoiseModelDoes) {
  TerrainMap by_model, by_map;
  const sim::AnalyticWorld world = terrainGroundWith(2.0);
  const DepthNoise noise{0.0026};
  SplitMix64 rng(9);
  for (int k = 0; k < 3; ++k) {
    cv::Mat d = world.render(kTerrainCam, kTerrainNadir10).depth_m, sigma;
    addDepthNoise(d, noise, rng);
    depthSigmaMap(d, DepthRange{}, noise, sigma);
    by_model.fuse(d, kTerrainCam, kTerrainNadir10, noise);
    by_map.fuse(d, kTerrainCam, kTerrainNadir10, sigma);
  }
  for (double x : {-0.5, 0.5, 3.0}) {
    const TerrainCell *a = by_model.cell(x, 0.1), *b = by_map.cell(x, 0.1);
    ASSERT_TRUE(a && b && a->known() && b->known());
    EXPECT_NEAR(a->height_m, b->height_m, 1e-4);
    EXPECT_NEAR(a->variance_m2, b->variance_m2, 1e-3 * a->variance_m2);
  }
  cv::Mat wrong(10, 10, CV_32FC1, cv::Scalar(0.1f));
  EXPECT_THROW(by_map.fuse(world.render(kTerrainCam, kTerrainNadir10).depth_m, kTerrainCam, kTerrainNadir10, wrong),
               std::invalid_argument);
}

TEST(TerrainMap, TheWindowMovesAndKeepsTheWorldFixed) {
  TerrainMapParams p;
  p.cells = 200;  // 10 m
  TerrainMap map(p);
  const sim::AnalyticWorld world = terrainGroundWith(2.0);
  map.fuse(world.render(kTerrainCam, kTerrainNadir10).depth_m, kTerrainCam, kTerrainNadir10, DepthNoise{});
  const float top = map.cell(0.0, 0.0)->height_m;
  map.recentre(3.0, 0.0);  // the box (x in [-1, 1]) stays in [-2, 8)
  ASSERT_NE(map.cell(0.0, 0.0), nullptr);
  EXPECT_EQ(map.cell(0.0, 0.0)->height_m, top);
  EXPECT_EQ(map.cell(-3.0, 0.0), nullptr);       // left the window
  EXPECT_FALSE(map.cell(7.5, 0.0)->known());     // entered it: never seen
  map.recentre(0.0, 0.0);
  EXPECT_FALSE(map.cell(-3.0, 0.0)->known());    // seen before it left: forgotten
  EXPECT_EQ(map.cell(0.0, 0.0)->height_m, top);
  map.recentre(500.0, 500.0);                    // a jump: everything is forgotten
  EXPECT_EQ(map.knownCells(), 0u);
}

TEST(TerrainMap, AHigherSurfaceReplacesTheGroundAfterRepeatedLooksNotAfterOne) {
  TerrainMap map;
  const sim::AnalyticWorld before = terrainGroundWith(0.0), after = terrainGroundWith(1.8);  // a person stands up
  for (int k = 0; k < 5; ++k) map.fuse(before.render(kTerrainCam, kTerrainNadir10).depth_m, kTerrainCam, kTerrainNadir10, DepthNoise{});
  const cv::Mat person = after.render(kTerrainCam, kTerrainNadir10).depth_m;
  map.fuse(person, kTerrainCam, kTerrainNadir10, DepthNoise{});
  EXPECT_NEAR(map.cell(0.0, 0.0)->height_m, 0.0, 1e-3);  // one look: an outlier
  map.fuse(person, kTerrainCam, kTerrainNadir10, DepthNoise{});
  map.fuse(person, kTerrainCam, kTerrainNadir10, DepthNoise{});
  EXPECT_NEAR(map.cell(0.0, 0.0)->height_m, 1.8, 1e-3);  // three in a row: the new surface
  EXPECT_NEAR(map.cell(4.0, 4.0)->height_m, 0.0, 1e-3);  // the ground around it kept
  // A lower surface is never taken on the same evidence (the person leaves: a hole in the fused height, not a smear).
  for (int k = 0; k < 5; ++k) map.fuse(before.render(kTerrainCam, kTerrainNadir10).depth_m, kTerrainCam, kTerrainNadir10, DepthNoise{});
  EXPECT_NEAR(map.cell(0.0, 0.0)->height_m, 1.8, 1e-3);
}

TEST(TerrainMap, InvalidPixelsAreSkipped) {
  TerrainMap map(wideWindow());
  cv::Mat d(kTerrainCam.height, kTerrainCam.width, CV_32FC1, cv::Scalar(10.0f));
  d(cv::Rect(0, 0, 10, 10)).setTo(std::numeric_limits<float>::quiet_NaN());
  d(cv::Rect(10, 0, 10, 10)).setTo(0.0f);
  d(cv::Rect(20, 0, 10, 10)).setTo(-3.0f);
  d(cv::Rect(30, 0, 10, 10)).setTo(std::numeric_limits<float>::infinity());
  d(cv::Rect(40, 0, 10, 10)).setTo(100.0f);  // beyond max_range_m
  EXPECT_EQ(map.fuse(d, kTerrainCam, kTerrainNadir10, DepthNoise{}), static_cast<std::size_t>(kTerrainCam.width * kTerrainCam.height - 500));
}

TEST(TerrainMap, BadInputThrowsAndLeavesTheMapAsItWas) {
  TerrainMap map;
  const sim::AnalyticWorld world = terrainGroundWith(2.0);
  const cv::Mat d = world.render(kTerrainCam, kTerrainNadir10).depth_m;
  map.fuse(d, kTerrainCam, kTerrainNadir10, DepthNoise{});
  const std::size_t known = map.knownCells();
  const TerrainCell top = *map.cell(0.0, 0.0);
  cv::Mat d64;
  d.convertTo(d64, CV_64FC1);
  EXPECT_THROW(map.fuse(d64, kTerrainCam, kTerrainNadir10, DepthNoise{}), std::invalid_argument);
  EXPECT_THROW(map.fuse(d(cv::Rect(0, 0, 320, 240)).clone(), kTerrainCam, kTerrainNadir10, DepthNoise{}), std::invalid_argument);
  Eigen::Isometry3d bad = kTerrainNadir10;
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(map.fuse(d, kTerrainCam, bad, DepthNoise{}), std::invalid_argument);
  Eigen::Isometry3d scaled = kTerrainNadir10;
  scaled.linear() *= 2.0;
  EXPECT_THROW(map.fuse(d, kTerrainCam, scaled, DepthNoise{}), std::invalid_argument);
  EXPECT_THROW(map.fuse(d, kTerrainCam, kTerrainNadir10, DepthNoise{-1.0}), std::invalid_argument);
  EXPECT_THROW(map.recentre(std::numeric_limits<double>::infinity(), 0.0), std::invalid_argument);
  EXPECT_EQ(map.knownCells(), known);
  EXPECT_EQ(map.cell(0.0, 0.0)->height_m, top.height_m);
  EXPECT_EQ(map.cell(0.0, 0.0)->hits, top.hits);
}

TEST(TerrainMap, AbsurdParametersAreRefusedWithTheirName) {
  const auto refused = [](auto set, const char* name) {
    TerrainMapParams p;
    set(p);
    try {
      TerrainMap map(p);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  refused([](TerrainMapParams& p) { p.cell_m = 0.0; }, "cell_m");
  refused([](TerrainMapParams& p) { p.cell_m = std::numeric_limits<double>::quiet_NaN(); }, "cell_m");
  refused([](TerrainMapParams& p) { p.cells = 100000; }, "cells");
  refused([](TerrainMapParams& p) { p.gate_sigma = 0.0; }, "gate_sigma");
  refused([](TerrainMapParams& p) { p.replace_after = 0; }, "replace_after");
  refused([](TerrainMapParams& p) { p.min_sigma_m = -1.0; }, "min_sigma_m");
  refused([](TerrainMapParams& p) { p.max_range_m = 0.0; }, "max_range_m");
  refused([](TerrainMapParams& p) { p.pixels_per_look = 0.5; }, "pixels_per_look");
  refused([](TerrainMapParams& p) { p.pose_sigma_m = -0.1; }, "pose_sigma_m");
}

}  // namespace
}  // namespace autoland
