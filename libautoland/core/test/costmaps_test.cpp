// Each costmap against its formula on small inputs made in code.
#include <autoland/core/costmaps.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace autoland {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(Sanitize, InvalidValuesBecomeZeroAndMaskedOut) {
  cv::Mat d = (cv::Mat_<float>(1, 7) << 5.0f, kNaN, 0.0f, kInf, -2.0f, 70.0f, 0.01f);
  cv::Mat clean, valid;
  DepthRange range;  // 0.05 .. 60 m
  EXPECT_EQ(sanitizeDepth(d, range, clean, valid), 1);
  EXPECT_EQ(valid.at<unsigned char>(0, 0), 255);
  for (int u = 1; u < 7; ++u) {
    EXPECT_EQ(valid.at<unsigned char>(0, u), 0) << u;
    EXPECT_EQ(clean.at<float>(0, u), 0.0f) << u;
  }
}

TEST(DepthAccuracy, IsMinusDepthSquared) {
  cv::Mat clean = (cv::Mat_<float>(1, 3) << 2.0f, 0.0f, 3.0f);
  cv::Mat valid = (cv::Mat_<unsigned char>(1, 3) << 255, 0, 255);
  cv::Mat raw, norm;
  depthAccuracyRaw(clean, valid, raw);
  EXPECT_FLOAT_EQ(raw.at<float>(0, 0), -4.0f);
  EXPECT_FLOAT_EQ(raw.at<float>(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(raw.at<float>(0, 2), -9.0f);
  ASSERT_TRUE(minMaxNormalize(raw, valid, false, norm));
  EXPECT_FLOAT_EQ(norm.at<float>(0, 0), 1.0f);  // nearest is most accurate
  EXPECT_FLOAT_EQ(norm.at<float>(0, 2), 0.0f);
}

TEST(Normalize, UsesValidPixelsOnly) {
  // The invalid pixels hold values (even NaN) far outside the valid range: they must not count.
  cv::Mat raw = (cv::Mat_<float>(1, 5) << 1.0f, 3.0f, 100.0f, kNaN, 2.0f);
  cv::Mat valid = (cv::Mat_<unsigned char>(1, 5) << 255, 255, 0, 0, 255);
  cv::Mat out;
  ASSERT_TRUE(minMaxNormalize(raw, valid, false, out));
  EXPECT_FLOAT_EQ(out.at<float>(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(out.at<float>(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(out.at<float>(0, 4), 0.5f);
  EXPECT_FLOAT_EQ(out.at<float>(0, 2), 0.0f);
  EXPECT_FLOAT_EQ(out.at<float>(0, 3), 0.0f);
  ASSERT_TRUE(minMaxNormalize(raw, valid, true, out));
  EXPECT_FLOAT_EQ(out.at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(out.at<float>(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(out.at<float>(0, 4), 0.5f);
}

TEST(Normalize, ConstantMapIsAllOnesAndEmptyMapIsReported) {
  cv::Mat raw(2, 2, CV_32FC1, cv::Scalar(7.0f));
  cv::Mat valid(2, 2, CV_8UC1, cv::Scalar(255));
  cv::Mat out;
  ASSERT_TRUE(minMaxNormalize(raw, valid, false, out));
  EXPECT_EQ(cv::countNonZero(out == 1.0f), 4);
  valid.setTo(cv::Scalar(0));
  EXPECT_FALSE(minMaxNormalize(raw, valid, false, out));
  EXPECT_EQ(cv::countNonZero(out), 0);
}

TEST(DepthEdges, MetricStepsAboveTheThresholdAreEdgesRampsAreNot) {
  // 64 x 48: left half at 10 m, right half at 10 + step.
  auto edgesFor = [](float step_m, float ramp_per_px) {
    cv::Mat d(48, 64, CV_32FC1);
    for (int v = 0; v < 48; ++v) {
      for (int u = 0; u < 64; ++u) d.at<float>(v, u) = 10.0f + (u >= 32 ? step_m : 0.0f) + ramp_per_px * u;
    }
    cv::Mat edges;
    depthEdges(d, 0.08, 0.16, edges);
    return edges;
  };
  const cv::Mat step = edgesFor(0.5f, 0.0f);
  int on_step = 0;
  for (int v = 2; v < 46; ++v) on_step += step.at<unsigned char>(v, 31) || step.at<unsigned char>(v, 32);
  EXPECT_EQ(on_step, 44);
  EXPECT_EQ(cv::countNonZero(step.colRange(0, 29)), 0);
  EXPECT_EQ(cv::countNonZero(step.colRange(35, 64)), 0);
  // A 5 cm step is below the 8 cm lower threshold; a 2 cm/px ramp is no discontinuity.
  EXPECT_EQ(cv::countNonZero(edgesFor(0.05f, 0.0f)), 0);
  EXPECT_EQ(cv::countNonZero(edgesFor(0.0f, 0.02f)), 0);
}

TEST(Flatness, IsTheEuclideanDistanceToTheNearestEdgeOrHole) {
  cv::Mat edges(20, 30, CV_8UC1, cv::Scalar(0));
  edges.col(5).setTo(cv::Scalar(255));
  cv::Mat valid(20, 30, CV_8UC1, cv::Scalar(255));
  valid.at<unsigned char>(10, 25) = 0;  // a hole
  cv::Mat fl;
  flatnessRaw(edges, valid, false, fl);
  EXPECT_NEAR(fl.at<float>(3, 9), 4.0f, 1e-3);
  EXPECT_NEAR(fl.at<float>(3, 0), 5.0f, 1e-3);
  EXPECT_NEAR(fl.at<float>(10, 22), 3.0f, 1e-3);  // 3 px from the hole, 17 px from the edge
  EXPECT_NEAR(fl.at<float>(13, 21), 5.0f, 1e-3);  // (3, 4, 5) triangle to the hole: Euclidean
  EXPECT_EQ(fl.at<float>(10, 25), 0.0f);
  // With the border as an edge, the column next to it is one pixel away.
  flatnessRaw(edges, valid, true, fl);
  EXPECT_NEAR(fl.at<float>(3, 0), 1.0f, 1e-3);
}

TEST(Flatness, NoEdgeAtAllGivesTheDiagonal) {
  cv::Mat edges(10, 10, CV_8UC1, cv::Scalar(0)), valid(10, 10, CV_8UC1, cv::Scalar(255)), fl;
  flatnessRaw(edges, valid, false, fl);
  EXPECT_NEAR(fl.at<float>(4, 4), std::hypot(10.0f, 10.0f), 1e-4);
}

TEST(Steepness, IsTheGaussianOfTheSlopeAngle) {
  cv::Mat n(1, 4, CV_32FC3), nv(1, 4, CV_8UC1, cv::Scalar(255));
  const double th = degToRad(15.0);
  const double angles_deg[4] = {0.0, 10.0, 15.0, 40.0};
  for (int i = 0; i < 4; ++i) {
    const double a = degToRad(angles_deg[i]);
    n.at<cv::Vec3f>(0, i) = cv::Vec3f(static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(std::cos(a)));
  }
  nv.at<unsigned char>(0, 3) = 0;
  cv::Mat J_N;
  steepnessScore(n, nv, th, J_N);
  for (int i = 0; i < 3; ++i) {
    const double a = degToRad(angles_deg[i]);
    EXPECT_NEAR(J_N.at<float>(0, i), std::exp(-a * a / (2 * th * th)), 2e-5) << angles_deg[i];
  }
  EXPECT_NEAR(J_N.at<float>(0, 2), std::exp(-0.5), 2e-5);
  EXPECT_EQ(J_N.at<float>(0, 3), 0.0f);
}

TEST(Energy, IsTheDistanceFromTheCamera) {
  PinholeCamera cam;
  cam.width = 4;
  cam.height = 3;
  cam.cx = 1.5;
  cam.cy = 1.0;
  cam.fx = cam.fy = 2.0;
  cv::Mat d(3, 4, CV_32FC1, cv::Scalar(5.0f)), valid(3, 4, CV_8UC1, cv::Scalar(255)), e;
  energyRaw(d, valid, cam, e);
  for (int v = 0; v < 3; ++v) {
    for (int u = 0; u < 4; ++u) {
      EXPECT_NEAR(e.at<float>(v, u), cam.backProject(u, v, 5.0).norm(), 1e-5);
    }
  }
}

// Normals on exact depth of analytic worlds, against the analytic normals.
TEST(Normals, TiltedCameraOverLevelGroundStillSeesSlopeZero) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("ground", 1);
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 10}, degToRad(30.0), degToRad(40.0));
  const FrameImages view = world.render(cam, T);
  cv::Mat clean, valid, normals, nvalid, J_N;
  ASSERT_GT(sanitizeDepth(view.depth_m, DepthRange(), clean, valid), 200000);
  surfaceNormalsWorld(clean, valid, cam, T.linear(), 5, normals, nvalid);
  steepnessScore(normals, nvalid, degToRad(15.0), J_N);
  double worst_deg = 0.0;
  int count = 0;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      if (!nvalid.at<unsigned char>(v, u)) continue;
      ++count;
      const double nz = normals.at<cv::Vec3f>(v, u)[2];
      worst_deg = std::max(worst_deg, radToDeg(std::acos(std::min(1.0, nz))));
    }
  }
  EXPECT_GT(count, 200000);
  EXPECT_LT(worst_deg, 0.5);
}

TEST(Normals, RampAnglesAreRecoveredWithinATenthOfADegree) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("ramps", 1);
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  for (const sim::RampInfo& ramp : sim::rampsOfRampsWorld()) {
    const Eigen::Vector3d above = ramp.top_center_W + Eigen::Vector3d(0, 0, 8.0);
    const Eigen::Isometry3d T = cameraPoseFromMount(above, 0.0, 0.0);
    const FrameImages view = world.render(cam, T);
    cv::Mat clean, valid, normals, nvalid, J_N;
    sanitizeDepth(view.depth_m, DepthRange(), clean, valid);
    surfaceNormalsWorld(clean, valid, cam, T.linear(), 5, normals, nvalid);
    steepnessScore(normals, nvalid, degToRad(15.0), J_N);
    // The ramp's top around the image centre.
    for (int dv = -20; dv <= 20; dv += 10) {
      for (int du = -20; du <= 20; du += 10) {
        const int u = 320 + du, v = 240 + dv;
        ASSERT_TRUE(nvalid.at<unsigned char>(v, u));
        const double theta = radToDeg(std::acos(normals.at<cv::Vec3f>(v, u)[2]));
        EXPECT_NEAR(theta, ramp.angle_deg, 0.1) << "ramp " << ramp.angle_deg;
        const bool accept = J_N.at<float>(v, u) > std::exp(-0.5);
        EXPECT_EQ(accept, ramp.angle_deg < 15.0) << "ramp " << ramp.angle_deg;
      }
    }
  }
}

}  // namespace
}  // namespace autoland
