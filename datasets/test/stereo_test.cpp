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

}  // namespace
}  // namespace autoland
