// The stereo camera's settings and error model, and the drifting pose estimates, without a renderer.
#include <autoland/core/camera.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sensor/pose_drift.hpp>
#include <autoland/sensor/stereo.hpp>
#include <autoland/sensor/stereo_error.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace autoland {
namespace {

// SigmaCalibration scores a sigma as calibrated where the error is Gaussian of that sigma, and tells a sigma
// that follows the texture from one that does not.
TEST(Stereo, SigmaCalibrationScoresACalibratedSigmaAsAGaussians) {
  const PinholeCamera camera = PinholeCamera::defaultCamera();
  sensor::StereoRig rig;
  const sensor::StereoModel model;
  // At 4 m sigma_z is 3 % of the range, so that the sigma of the measured depth (as a detector has it, z_stereo^2)
  // is nearly the sigma of the exact one (at 10 m, 8 %, it holds 93.7 % within 2 sigma, not 95.4).
  const double z = 4.0, fb = rig.fb(camera);
  const cv::Mat truth(200, 200, CV_32FC1, cv::Scalar(z));
  const cv::Mat grey(200, 200, CV_8UC3, cv::Scalar(128, 128, 128));  // no texture: sigma_d_by_texture's first, 0.32 px
  const double sigma_d_textureless = model.sigma_d_by_texture.front();
  cv::Mat stereo = truth.clone(), noise(truth.size(), CV_32FC1);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, z * z * sigma_d_textureless / fb);
  stereo += noise;
  sensor::SigmaCalibration c;
  c.add(truth, stereo, grey, rig, camera, 0.20);
  ASSERT_EQ(c.texture.judged, 40000u);
  EXPECT_NEAR(c.texture.share(1), 0.683, 0.015);
  EXPECT_NEAR(c.texture.share(2), 0.954, 0.01);
  EXPECT_NEAR(c.texture.ratio.quantile(0.5), 0.674, 0.04);
  // The rig's 0.20 px is too small here: 0.2 / 0.32 sigma holds 47 % of a Gaussian.
  EXPECT_NEAR(c.rig.share(1), 0.47, 0.02);
  sensor::SigmaCalibration no_rgb;
  no_rgb.add(truth, stereo, cv::Mat(), rig, camera, sigma_d_textureless);
  EXPECT_EQ(no_rgb.texture.judged, 0u);
  EXPECT_NEAR(no_rgb.rig.share(2), 0.954, 0.01);
}

TEST(Stereo, BadRigsAreRefused) {
  for (double b : {0.0, -0.12, 50.0, std::nan(""), HUGE_VAL}) {
    sensor::StereoRig rig;
    rig.baseline_m = b;
    EXPECT_THROW(rig.validate(), std::invalid_argument) << b;
  }
  EXPECT_THROW(sensor::SgbmSettings::forRig(sensor::StereoRig{}, PinholeCamera::defaultCamera(), 0.0), std::invalid_argument);
  const cv::Mat a(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)), b(40, 64, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_THROW(sensor::matchSgbm(a, b, sensor::SgbmSettings{}, 1), std::invalid_argument);
}

std::vector<Eigen::Isometry3d> straightPath(int n, double step_m) {
  std::vector<Eigen::Isometry3d> path;
  for (int i = 0; i < n; ++i) path.push_back(cameraPoseFromMount({i * step_m, 0.0, 20.0}, 0.0, 0.0));
  return path;
}

TEST(PoseDrift, DeterministicAndGrowsAsARandomWalkWithoutGps) {
  sensor::VioDriftModel m;
  m.gps = false;
  const auto path = straightPath(101, 10.0);  // 1 km
  const auto a = sensor::estimatePoses(path, m, 3), b = sensor::estimatePoses(path, m, 3);
  ASSERT_EQ(a.size(), path.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].T_W_C_est.isApprox(b[i].T_W_C_est, 0)) << i;
  EXPECT_DOUBLE_EQ(a.back().distance_m, 1000.0);
  // Over many seeds, the horizontal error after 1 km has sigma 0.1 m/sqrt(m) * sqrt(1000 m) = 3.2 m per axis.
  double sum2 = 0, yaw2 = 0;
  const int seeds = 400;
  for (int s = 0; s < seeds; ++s) {
    const auto e = sensor::estimatePoses(path, m, 100 + s).back();
    sum2 += e.position_error_m.x() * e.position_error_m.x();
    yaw2 += e.yaw_error_deg * e.yaw_error_deg;
  }
  EXPECT_NEAR(std::sqrt(sum2 / seeds), 0.1 * std::sqrt(1000.0), 0.35);
  EXPECT_NEAR(std::sqrt(yaw2 / seeds), 0.1 * std::sqrt(1000.0), 0.35);
  // The estimate is the truth moved by its error.
  const auto& e = a[50];
  EXPECT_TRUE((e.T_W_C_est.translation() - path[50].translation()).isApprox(e.position_error_m, 1e-12));
}

TEST(PoseDrift, GpsFixesBoundTheError) {
  sensor::VioDriftModel m;  // GPS on: 1 m horizontal
  const auto path = straightPath(101, 10.0);
  double sum2 = 0;
  const int seeds = 200;
  for (int s = 0; s < seeds; ++s) {
    const auto e = sensor::estimatePoses(path, m, 500 + s).back();
    sum2 += e.position_error_m.x() * e.position_error_m.x();
  }
  const double rms = std::sqrt(sum2 / seeds);
  EXPECT_LT(rms, 1.0) << "the fused error stays under one fix's noise";
  EXPECT_GT(rms, 0.1) << "but the fixes' noise is in it";
  sensor::VioDriftModel bad;
  bad.gps_sigma_m = -1;
  EXPECT_THROW(sensor::estimatePoses(path, bad, 1), std::invalid_argument);
}

}  // namespace
}  // namespace autoland
