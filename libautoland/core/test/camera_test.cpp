#include <autoland/core/camera.hpp>
#include <autoland/core/pose.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace autoland {
namespace {

TEST(Camera, DefaultIsTheConventionsCamera) {
  const PinholeCamera c = PinholeCamera::defaultCamera();
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_DOUBLE_EQ(c.fx, 320.0);
  EXPECT_DOUBLE_EQ(c.fy, 320.0);
  EXPECT_DOUBLE_EQ(c.cx, 320.0);
  EXPECT_DOUBLE_EQ(c.cy, 240.0);
}

TEST(Camera, BackProjectionFollowsThePixelModel) {
  const PinholeCamera c = PinholeCamera::defaultCamera();
  const Eigen::Vector3d p = c.backProject(480.0, 120.0, 10.0);
  EXPECT_DOUBLE_EQ(p.x(), 10.0 * (480.0 - 320.0) / 320.0);
  EXPECT_DOUBLE_EQ(p.y(), 10.0 * (120.0 - 240.0) / 320.0);
  EXPECT_DOUBLE_EQ(p.z(), 10.0);
  const Eigen::Vector2d px = c.project(p);
  EXPECT_NEAR(px.x(), 480.0, 1e-12);
  EXPECT_NEAR(px.y(), 120.0, 1e-12);
}

TEST(Camera, ValidateRejectsBadIntrinsics) {
  PinholeCamera c;
  c.fx = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = PinholeCamera();
  c.width = -3;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  for (double fx : {1e308, 1e7 + 1, -1.0, std::nan("")}) {
    c = PinholeCamera();
    c.fx = fx;
    EXPECT_THROW(c.validate(), std::invalid_argument) << fx;
  }
  c = PinholeCamera();
  c.cx = 1e9;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = PinholeCamera();
  c.cx = -100.0;  // a principal point just off the image is a camera (a cropped sensor)
  EXPECT_NO_THROW(c.validate());
  c.width = 100001;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_NO_THROW(PinholeCamera().validate());
}

TEST(Mount, NadirLooksDownWithImageTopForward) {
  const Eigen::Isometry3d T = cameraPoseFromMount({1, 2, 15}, 0.0, 0.0);
  const Eigen::Matrix3d R = T.linear();
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE((-R.col(1)).isApprox(Eigen::Vector3d(1, 0, 0)));  // image up = body forward = +x
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0, -1, 0)));    // image right = body right = -y
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1, 2, 15)));
}

TEST(Mount, TiltAndPanMoveTheOpticalAxisAsTheConventionsSay) {
  for (double tilt_deg : {0.0, 25.0, 55.0}) {
    for (double pan_deg : {0.0, 90.0, 225.0}) {
      const double t = degToRad(tilt_deg), p = degToRad(pan_deg);
      const Eigen::Matrix3d R = cameraPoseFromMount({0, 0, 10}, t, p).linear();
      const Eigen::Vector3d z_expected(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), -std::cos(t));
      EXPECT_TRUE(R.col(2).isApprox(z_expected, 1e-12)) << tilt_deg << " " << pan_deg;
      EXPECT_NEAR(R.col(0).z(), 0.0, 1e-12);  // image x stays level (body right)
      EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
      EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
      // Image up leans toward body forward.
      EXPECT_GT((-R.col(1)).dot(Eigen::Vector3d(std::cos(p), std::sin(p), 0)), 0.0);
    }
  }
}

}  // namespace
}  // namespace autoland
