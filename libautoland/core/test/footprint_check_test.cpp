// The footprint check of descend-and-confirm (core/footprint_check.hpp) on analytic worlds built for each case:
// a plane passes, a step, a steep ramp, a pole beside the footprint and a hole in the depth do not.
#include <autoland/base/rng.hpp>
#include <autoland/core/footprint_check.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace autoland {
namespace {

const PinholeCamera kCamera = PinholeCamera::defaultCamera();

// The look of a confirmation: h above the site, stood back along x so that a camera tilted by tilt sees the site
// on its optical axis.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& site, double h, double tilt) {
  return cameraPoseFromMount(site + Eigen::Vector3d(-h * std::tan(tilt), 0.0, h), tilt, 0.0);
}

FootprintCheck checkOn(const sim::AnalyticWorld& w, const Eigen::Vector3d& site, const DepthNoise& noise = {},
                       double h = 1.6, double tilt = degToRad(20.0)) {
  const Eigen::Isometry3d T = lookAt(site, h, tilt);
  return checkFootprint(w.render(kCamera, T).depth_m, kCamera, T, site, noise);
}

std::string why(const FootprintCheck& c) { return c.failed ? c.failed : "flat"; }

TEST(FootprintCheck, APlaneIsFlatAndMeasuredWhole) {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  const FootprintCheck c = checkOn(w, {1.0, 2.0, 0.0});
  EXPECT_TRUE(c.flat()) << why(c);
  EXPECT_EQ(c.cells_measured, c.cells);
  EXPECT_GT(c.cells, 150);  // a 0.4 m disk of 5 cm cells: about 200
  EXPECT_GT(c.ring_cells_measured, 0);
  EXPECT_LT(c.slope_deg, 0.05);
  EXPECT_LT(std::fabs(c.offset_m), 1e-3);
  EXPECT_LT(c.max_residual_m, 1e-3);
  EXPECT_EQ(c.sigma_z_m, 0.0);  // exact depth
  EXPECT_DOUBLE_EQ(c.max_residual_allowed_m, 0.04);
  EXPECT_DOUBLE_EQ(c.rms_allowed_m, 0.02);
}

// A step across the middle tilts the plane, which absorbs part of it: on exact depth a step of the tolerance
// (8 cm) leaves an RMS of about 2.1 cm, just over the 2 cm allowed; the largest step also tilts the plane past
// 15 degrees.
TEST(FootprintCheck, AStepThroughTheFootprintIsNotFlatASmallOneIs) {
  for (const double step : {0.02, 0.08, 0.12, 0.30}) {
    sim::AnalyticWorld w;
    w.addGround(0.0, SemanticClass::kTerrain);
    w.addBox({0.0, -5.0, -1.0}, {5.0, 5.0, step}, SemanticClass::kRocks);
    const FootprintCheck c = checkOn(w, {0.0, 0.0, 0.0});
    EXPECT_EQ(c.flat(), step < 0.05) << step << " m: " << why(c) << ", RMS " << c.rms_residual_m << " m, slope "
                                     << c.slope_deg << " deg";
    if (step == 0.08) {
      EXPECT_NEAR(c.rms_residual_m, 0.26 * step, 0.003);
      EXPECT_EQ(why(c), "the footprint is not flat within the noise");
    }
  }
}

TEST(FootprintCheck, RampsBelowTheSlopeLimitOnly) {
  for (const double deg : {10.0, 14.0, 16.0, 25.0}) {
    sim::AnalyticWorld w;
    w.addGround(0.0, SemanticClass::kTerrain);
    w.addRamp(-4.0, -3.0, 8.0, 6.0, 0.0, degToRad(deg), SemanticClass::kHouses);
    const Eigen::Vector3d site(0.0, 0.0, 4.0 * std::tan(degToRad(deg)));
    const FootprintCheck c = checkOn(w, site);
    EXPECT_NEAR(c.slope_deg, deg, 0.2);
    EXPECT_EQ(c.flat(), deg < 15.0) << deg << " deg: " << why(c);
  }
}

TEST(FootprintCheck, APoleInTheRingIsAnObstacleOneFartherIsNot) {
  for (const double d : {0.6, 1.0}) {
    sim::AnalyticWorld w;
    w.addGround(0.0, SemanticClass::kTerrain);
    w.addCylinder({0.0, d, 0.0}, 0.1, 3.0, SemanticClass::kOther);  // 1.4 m below the camera: seen, not hit
    const FootprintCheck c = checkOn(w, {0.0, 0.0, 0.0}, {}, 4.4);
    if (d < 0.8) {
      EXPECT_EQ(why(c), "an obstacle rises in the ring around the footprint");
      EXPECT_GT(c.ring_max_rise_m, 1.0);
    } else {
      EXPECT_TRUE(c.flat()) << why(c);
    }
  }
}

TEST(FootprintCheck, HolesInTheDepthAndBadInput) {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  const Eigen::Vector3d site(0.0, 0.0, 0.0);
  const Eigen::Isometry3d T = lookAt(site, 1.6, 0.0);
  cv::Mat depth = w.render(kCamera, T).depth_m;
  // A third of the footprint's pixels without a depth (0 and NaN): not enough of it is measured.
  const int u0 = static_cast<int>(kCamera.cx);
  depth(cv::Rect(u0, 0, 60, depth.rows)).setTo(0.0f);
  depth(cv::Rect(u0 + 60, 0, 10, depth.rows)).setTo(std::numeric_limits<float>::quiet_NaN());
  FootprintCheck c = checkFootprint(depth, kCamera, T, site, {});
  EXPECT_EQ(why(c), "too little of the footprint has a depth");
  EXPECT_LT(c.cells_measured, 0.7 * c.cells);
  // The ring unseen (its cells without a depth, the footprint whole): an obstacle there would be unseen too.
  cv::Mat ringless = w.render(kCamera, T).depth_m;
  const cv::Point centre(static_cast<int>(kCamera.cx), static_cast<int>(kCamera.cy));
  cv::circle(ringless, centre, 200, cv::Scalar(0.0), -1);
  cv::circle(ringless, centre, 84, cv::Scalar(1.6), -1);  // 0.42 m at 1.6 m: the footprint again, flat
  c = checkFootprint(ringless, kCamera, T, site, {});
  EXPECT_EQ(why(c), "too little of the ring around the footprint has a depth");
  EXPECT_EQ(c.cells_measured, c.cells);
  EXPECT_LT(c.ring_cells_measured, 0.25 * c.ring_cells);
  // A site behind the camera, an empty depth, an image far away from the site: not flat, no exception.
  c = checkFootprint(cv::Mat(), kCamera, T, site, {});
  EXPECT_EQ(why(c), "no depth image");
  c = checkFootprint(depth, kCamera, T, {0.0, 0.0, 5.0}, {});
  EXPECT_EQ(why(c), "the site is not in front of the camera");
  c = checkFootprint(depth, kCamera, T, {500.0, 0.0, 0.0}, {});
  EXPECT_EQ(why(c), "too little of the footprint has a depth");
  EXPECT_EQ(c.cells_measured, 0);
  // Parameters and images that cannot be checked throw, naming what is wrong.
  FootprintCheckParams p;
  p.min_coverage = 0.0;
  EXPECT_THROW(checkFootprint(depth, kCamera, T, site, {}, p), std::invalid_argument);
  p = {};
  p.cell_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(checkFootprint(depth, kCamera, T, site, {}, p), std::invalid_argument);
  p = {};
  p.ring_m = 1e9;
  EXPECT_THROW(checkFootprint(depth, kCamera, T, site, {}, p), std::invalid_argument);
  cv::Mat d64;
  depth.convertTo(d64, CV_64FC1);
  EXPECT_THROW(checkFootprint(d64, kCamera, T, site, {}), std::invalid_argument);
}

// With this project's rig (sigma_d 0.2 px, f b 38.4 px m) from its confirmation height, as Gaussian noise per
// pixel: a flat footprint stays flat and resolved in every draw, the allowances grow with sigma_z, and a 0.2 m
// step near the footprint's edge (which tilts the plane by about 7 degrees only) is still found by its
// residuals. From 1.3 times as far the rig does not resolve the footprint: flat, but it would not confirm.
TEST(FootprintCheck, TheRigsNoiseAtTheConfirmationHeight) {
  const DepthNoise rig = DepthNoise::fromRig(0.2, 38.4);
  const double tilt = degToRad(20.0), h = confirmationHeight(rig, tilt);
  for (const double step : {0.0, 0.2}) {
    sim::AnalyticWorld w;
    w.addGround(0.0, SemanticClass::kTerrain);
    if (step > 0) w.addBox({0.3, -5.0, -1.0}, {5.0, 5.0, step}, SemanticClass::kRocks);
    const Eigen::Vector3d site(0.0, 0.0, 0.0);
    const Eigen::Isometry3d T = lookAt(site, h, tilt);
    const cv::Mat exact = w.render(kCamera, T).depth_m;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      cv::Mat depth = exact.clone();
      SplitMix64 rng(seed);
      addDepthNoise(depth, rig, rng);
      const FootprintCheck c = checkFootprint(depth, kCamera, T, site, rig);
      EXPECT_NEAR(c.sigma_z_m, rig.sigmaAt(h / std::cos(tilt)), 1e-9);
      EXPECT_NEAR(c.max_residual_allowed_m, 0.04 + 3.0 * c.sigma_z_m, 1e-12);
      EXPECT_NEAR(c.rms_allowed_m, std::hypot(0.02, c.sigma_z_m), 1e-12);
      EXPECT_TRUE(c.resolved);
      EXPECT_EQ(c.confirms(), step == 0.0) << "step " << step << " seed " << seed << ": " << why(c);
      if (step > 0.0) {
        EXPECT_EQ(why(c), "the footprint is not flat within the noise") << "slope " << c.slope_deg << " deg";
        EXPECT_LT(c.slope_deg, 15.0);
      }
    }
  }
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  const Eigen::Isometry3d T = lookAt({0.0, 0.0, 0.0}, 1.3 * h, tilt);
  const FootprintCheck far = checkFootprint(w.render(kCamera, T).depth_m, kCamera, T, {0.0, 0.0, 0.0}, rig);
  EXPECT_TRUE(far.flat()) << why(far);
  EXPECT_FALSE(far.resolved);
  EXPECT_FALSE(far.confirms());
}

}  // namespace
}  // namespace autoland
