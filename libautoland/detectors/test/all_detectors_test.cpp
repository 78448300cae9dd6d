// Every detector of the build through the registry: the interface's cross-checks on analytic worlds.
#include <autoland/core/depth.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace autoland {
namespace {

using testing::kCam;

sim::AnalyticWorld ground() {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  return w;
}

TEST(AllDetectors, InterfaceCrossChecks) {
  const DetectorRegistry& reg = detectors::registry();
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("flat-roof", 2);
  const Eigen::Isometry3d T = cameraPoseFromMount({-3, 1, 16}, degToRad(20), degToRad(30));
  for (const std::string name : {"mittal", "park", "forster", "hinzmann"}) {
    auto a = reg.create(name, {}), b = reg.create(name, {});
    DetectorFrame f = testing::analyticFrame(world, T);
    f.depth_m(cv::Rect(300, 200, 60, 60)).setTo(std::numeric_limits<float>::quiet_NaN());
    const DetectorOutput oa = a->process(f), ob = b->process(f);
    ASSERT_EQ(oa.candidates.size(), ob.candidates.size()) << name;  // deterministic
    for (std::size_t i = 0; i < oa.candidates.size(); ++i) {
      const Candidate& c = oa.candidates[i];
      EXPECT_EQ(c.score, ob.candidates[i].score) << name;
      EXPECT_GE(c.score, 0.0) << name;
      EXPECT_LE(c.score, 1.0) << name;
      ASSERT_TRUE(c.u >= 0 && c.v >= 0 && c.u < kCam.width && c.v < kCam.height) << name;
      if (name == "forster") continue;  // map cells: the pixel is the projection of the cell
      const float z = f.depth_m.at<float>(c.v, c.u);
      ASSERT_TRUE(std::isfinite(z)) << name << ": a site on a NaN pixel";
      EXPECT_LT((T * kCam.backProject(c.u, c.v, z) - c.p_W).norm(), 1e-6) << name;
    }
    EXPECT_FALSE(oa.candidates.empty()) << name;
    a->reset();
    DetectorFrame nan = f;
    nan.depth_m = cv::Mat(kCam.height, kCam.width, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    EXPECT_TRUE(a->process(nan).candidates.empty()) << name;
  }
  EXPECT_THROW(reg.create("park", DetectorConfig{"fast", {}, {}}), std::invalid_argument);
  EXPECT_THROW(reg.create("forster", DetectorConfig{"", {{"wings", 1.0}}, {}}), std::invalid_argument);
  EXPECT_THROW(reg.create("hinzmann", DetectorConfig{"", {}, {{"model", "/nonexistent/model.yml"}}}), std::runtime_error);
}

// docs/baselines.md section 5: a flat road strip beside a debris pile whose top (a 5-degree slab wider than
// 2 R_eff) is 2 m above the road. Which region each method picks is recorded, not asserted; each must pick.
TEST(AllDetectors, RoadOrRubbleTopIsRecorded) {
  sim::AnalyticWorld w = ground();
  w.addBox({-12, -15, -0.5}, {-4, 15, 0.02}, SemanticClass::kRoads);  // the road, x in [-12, -4]
  SplitMix64 rng(8);
  for (int i = 0; i < 400; ++i) {  // the pile around x = 5
    const double r = 5.0 * std::sqrt(rng.uniform(0, 1)), a = rng.uniform(0, 2 * kPi);
    const double x = 5.0 + r * std::cos(a), y = r * std::sin(a);
    const double s = rng.uniform(0.3, 1.0);
    w.addSphere({x, y, std::max(0.0, 1.8 * (1.0 - r / 5.0)) - 0.3 * s}, s, SemanticClass::kRocks);
  }
  w.addOrientedBox({5.0, 0.0, 2.0}, {1.4, 1.4, 0.3},
                   Eigen::AngleAxisd(degToRad(5.0), Eigen::Vector3d::UnitY()).toRotationMatrix(), SemanticClass::kHouses);
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 18}, 0.0, 0.0);
  const std::vector<std::string> names = detectors::registry().names();
  ASSERT_GE(names.size(), 5u);
  for (const std::string& name : names) {
    // px4slp's .cfg wants 100 points in a 0.25 m cell, which no view from 18 m has (docs/baselines-impl.md):
    // its simulation's parameters (1 point) stand in.
    DetectorConfig config;
    if (name == "px4slp") config.preset = "px4-sim";
    auto det = detectors::registry().create(name, config);
    const DetectorOutput out = det->process(testing::analyticFrame(w, T));
    ASSERT_FALSE(out.candidates.empty()) << name;
    const Eigen::Vector3d b = out.candidates[0].p_W;
    const std::string region = b.z() > 1.5                                                       ? "rubble top"
                               : (b.x() >= -12 && b.x() <= -4 && std::fabs(b.z() - 0.02) < 0.01) ? "road"
                               : (std::hypot(b.x() - 5.0, b.y()) < 5.0)                          ? "pile"
                                                                                                 : "bare ground";
    RecordProperty(name, region);
    std::cout << name << " picks the " << region << " at " << b.transpose() << "\n";
  }
}

// Built with the baselines only (the onboard build registers mittal alone).
TEST(DepthNoise, EveryDetectorsCandidatesCarryTheFramesSigma) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("flat-roof", 7);
  DetectorFrame f;
  f.camera = kCam;
  f.T_W_C = cameraPoseFromMount({0, 0, 10}, 0.0, 0.0);
  f.depth_m = world.render(kCam, f.T_W_C).depth_m;
  depthSigmaMap(f.depth_m, DepthRange{}, DepthNoise{0.0005}, f.depth_sigma_m);
  for (const char* name : {"mittal", "park", "px4slp"}) {
    const auto det = detectors::registry().create(name, DetectorConfig{});
    const DetectorOutput out = det->process(f);
    ASSERT_FALSE(out.candidates.empty()) << name;
    for (const Candidate& c : out.candidates) {
      const double z = f.depth_m.at<float>(c.v, c.u);
      EXPECT_NEAR(c.sigma_flatness_m, std::sqrt(2.0) * 0.0005 * z * z, 1e-5) << name;
      EXPECT_NEAR(c.sigma_height_m, 0.0005 * z * z, 1e-5) << name;  // nadir
    }
  }
}

}  // namespace
}  // namespace autoland
