// The stereo camera against exact geometry: the right image is the scene seen from the right camera, SGBM
// measures a textured plane within its error model, the analytic model's errors agree with SGBM's per range
// bin, and the pose estimates drift as the model says and stay deterministic.
#include <autoland/core/pose.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/sensor/pose_drift.hpp>
#include <autoland/sensor/stereo.hpp>
#include <autoland/sensor/stereo_error.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <iostream>
#include <cmath>
#include <vector>

namespace autoland {
namespace {

using datasets::EmbreeRenderer;

// Flat ground (soil, textured) with a 10 m roof box, 6 m high, at the origin (weakly textured).
struct FlatWorld {
  scenes::Scene scene = scenes::generateScene(scenes::SceneParams::forPreset("test-flat"));
  EmbreeRenderer renderer{scene, {}, datasets::LightSettings{}};
  PinholeCamera camera = PinholeCamera::defaultCamera();
  sensor::StereoRig rig;
};

struct Pair {
  FrameImages left, right;
  Eigen::Isometry3d T_W_C;
};

Pair renderPair(const FlatWorld& w, const Eigen::Vector3d& p, double tilt_deg, double pan_deg) {
  Pair out;
  out.T_W_C = cameraPoseFromMount(p, degToRad(tilt_deg), degToRad(pan_deg));
  w.renderer.render(w.camera, out.T_W_C, out.left);
  w.renderer.render(w.camera, w.rig.rightPose(out.T_W_C), out.right);
  return out;
}

cv::Mat grey(const cv::Mat& rgb) {
  cv::Mat g, f;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  g.convertTo(f, CV_32FC1);
  return f;
}

// Median |left - right warped to the left with disparity d_true + offset| over the judged pixels.
double warpResidual(const Pair& pr, const FlatWorld& w, const cv::Mat& judged, double offset_px) {
  const cv::Mat d = sensor::depthToDisparity(pr.left.depth_m, w.rig, w.camera);
  cv::Mat mx(d.size(), CV_32FC1), my(d.size(), CV_32FC1);
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) {
      mx.at<float>(v, u) = static_cast<float>(u - d.at<float>(v, u) + offset_px);
      my.at<float>(v, u) = static_cast<float>(v);
    }
  }
  cv::Mat warped;
  cv::remap(grey(pr.right.rgb), warped, mx, my, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(-1000));
  const cv::Mat L = grey(pr.left.rgb);
  std::vector<float> diffs;
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) {
      if (!judged.at<unsigned char>(v, u) || warped.at<float>(v, u) < -1.0f) continue;
      diffs.push_back(std::fabs(warped.at<float>(v, u) - L.at<float>(v, u)));
    }
  }
  if (diffs.empty()) return NAN;
  std::nth_element(diffs.begin(), diffs.begin() + diffs.size() / 2, diffs.end());
  return diffs[diffs.size() / 2];
}

TEST(Stereo, RightImageIsTheSceneFromTheRightCamera) {
  const FlatWorld w;
  // Oblique over the roof's corner: ground, roof and the roof's side, with occlusions between them.
  const Pair pr = renderPair(w, {-9.0, -3.0, 14.0}, 30.0, 20.0);
  const cv::Mat visible = w.renderer.visibleFrom(w.camera, pr.T_W_C, pr.left.depth_m, w.rig.rightPose(pr.T_W_C).translation());
  const cv::Mat texture = sensor::localTexture(pr.left.rgb, 5);
  // Textured, seen by both cameras, and away from depth edges (where a pixel mixes two surfaces).
  const cv::Mat d = sensor::depthToDisparity(pr.left.depth_m, w.rig, w.camera);
  cv::Mat dmax, dmin;
  cv::dilate(d, dmax, cv::Mat());
  cv::erode(d, dmin, cv::Mat());
  cv::Mat judged(d.size(), CV_8UC1, cv::Scalar(0));
  int occluded = 0;
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) {
      if (pr.left.depth_m.at<float>(v, u) > 0 && !visible.at<unsigned char>(v, u)) ++occluded;
      judged.at<unsigned char>(v, u) = visible.at<unsigned char>(v, u) && texture.at<float>(v, u) > 3.0f &&
                                       dmax.at<float>(v, u) - dmin.at<float>(v, u) < 0.5f && u > 40;
    }
  }
  ASSERT_GT(occluded, 100) << "the view should hide some ground behind the roof from the right camera";
  ASSERT_GT(cv::countNonZero(judged), 50000);
  const double at_truth = warpResidual(pr, w, judged, 0.0);
  const double half_off = warpResidual(pr, w, judged, 0.5);
  const double wrong_way = warpResidual(pr, w, judged, -0.5);
  EXPECT_LT(at_truth, 2.5) << "grey levels: the warped right image should match the left one";
  EXPECT_GT(half_off, 1.3 * at_truth) << "half a pixel off the true disparity must match worse";
  EXPECT_GT(wrong_way, 1.3 * at_truth);
}

TEST(Stereo, SgbmOnATexturedPlaneAt10mIsWithinThreeSigma) {
  const FlatWorld w;
  const Pair pr = renderPair(w, {22.0, 18.0, 10.0}, 0.0, 0.0);  // nadir over soil, away from the roof
  sensor::SgbmSettings s = sensor::SgbmSettings::forRig(w.rig, w.camera, 2.0);
  EXPECT_EQ(s.num_disparities, 32) << "f b / 2 m = 19.2 px, +1, to the next multiple of 16";
  const cv::Mat z = sensor::disparityToDepth(sensor::matchSgbm(pr.left.rgb, pr.right.rgb, s, 7), w.rig, w.camera);
  const double sigma_d = sensor::StereoModel().sigma_d_px;
  int valid = 0, within = 0, truth = 0;
  for (int v = 0; v < z.rows; ++v) {
    for (int u = 0; u < z.cols; ++u) {
      const float zt = pr.left.depth_m.at<float>(v, u);
      if (!(zt > 0)) continue;
      ++truth;
      const float zs = z.at<float>(v, u);
      if (!(zs > 0)) continue;
      ++valid;
      within += std::fabs(zs - zt) <= 3.0 * w.rig.depthSigmaM(zt, sigma_d, w.camera);
    }
  }
  ASSERT_GT(truth, 0);
  EXPECT_GT(static_cast<double>(valid) / truth, 0.85) << "SGBM should measure most of a textured plane";
  EXPECT_GE(static_cast<double>(within) / valid, 0.90) << "of the valid pixels within 3 z^2 sigma_d / (f b)";
}

TEST(Stereo, ModelErrorsAgreeWithSgbmPerRangeBin) {
  const FlatWorld w;
  const sensor::SgbmSettings s = sensor::SgbmSettings::forRig(w.rig, w.camera, 2.0);
  const sensor::StereoModel m = sensor::StereoModel::forSettings(s);
  sensor::StereoErrorStats sgbm, model;
  std::uint64_t seed = 1;
  for (const auto& [p, tilt] : std::vector<std::pair<Eigen::Vector3d, double>>{
           {{16, 12, 10}, 0}, {{-14, 8, 15}, 30}, {{12, -10, 25}, 0}, {{-12, -12, 20}, 45}, {{0, -18, 12}, 20},
           {{18, -4, 17}, 10}, {{-6, 16, 22}, 35}, {{9, 19, 13}, 50}, {{-17, -2, 27}, 15}}) {
    const Pair pr = renderPair(w, p, tilt, 40.0 * static_cast<double>(seed));
    const cv::Mat visible = w.renderer.visibleFrom(w.camera, pr.T_W_C, pr.left.depth_m, w.rig.rightPose(pr.T_W_C).translation());
    sgbm.add(pr.left.depth_m, sensor::disparityToDepth(sensor::matchSgbm(pr.left.rgb, pr.right.rgb, s, seed), w.rig, w.camera),
             pr.left.semantic, pr.left.rgb, w.rig, w.camera);
    model.add(pr.left.depth_m,
              sensor::disparityToDepth(sensor::modelDisparity(pr.left.depth_m, pr.left.rgb, visible, w.rig, w.camera, m, seed), w.rig,
                                       w.camera),
              pr.left.semantic, pr.left.rgb, w.rig, w.camera);
    ++seed;
  }
  std::cout << "SGBM:\n" << sgbm.table() << "model:\n" << model.table();
  // The stated agreement (docs/stereo.md): per range bin with enough pixels, the model's median |dz|
  // within a factor of 2 of SGBM's, its p90 within a factor of 2.5, and its measured share within 0.15.
  int bins = 0;
  for (std::size_t i = 0; i < sgbm.bins.size(); ++i) {
    const sensor::RangeBin &a = sgbm.bins[i], &b = model.bins[i];
    if (a.measured < 20000 || b.measured < 20000) continue;
    ++bins;
    for (const auto& [q, factor] : {std::pair<double, double>{0.5, 2.0}, {0.9, 2.5}}) {
      const double ratio = b.abs_dz.quantile(q) / a.abs_dz.quantile(q);
      EXPECT_GT(ratio, 1.0 / factor) << "range " << a.lo_m << "-" << a.hi_m << " m, quantile " << q;
      EXPECT_LT(ratio, factor) << "range " << a.lo_m << "-" << a.hi_m << " m, quantile " << q;
    }
    EXPECT_NEAR(static_cast<double>(b.measured) / b.truth, static_cast<double>(a.measured) / a.truth, 0.15)
        << "range " << a.lo_m << "-" << a.hi_m << " m";
  }
  EXPECT_GE(bins, 3);
}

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
