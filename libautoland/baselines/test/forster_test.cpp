// Forster's elevation map and its known answers (docs/baselines.md, section 3) on analytic worlds.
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

TEST(Forster, OneFrameOfALevelPlaneFusesInClosedForm) {
  sim::AnalyticWorld w;
  w.addGround(1.0, SemanticClass::kTerrain);
  ForsterParams p;
  ForsterDetector det(p);
  const Eigen::Isometry3d T = cameraPoseFromMount({0.05, 0.05, 9.0}, 0.0, 0.0);
  const DetectorFrame f = frameOf(w, T);
  det.update(f);
  // Count the pixels of one cell, all at depth 8 m with sigma_h = max(sigma0, k_z z^2) (nadir: |e_z . ray| = 1).
  const double sigma_h = std::max(p.sigma0_m, p.k_z * 64.0);
  int n = 0;
  for (int v = 0; v < kCam.height; ++v) {
    for (int u = 0; u < kCam.width; ++u) {
      const Eigen::Vector3d q = T * kCam.backProject(u, v, f.depth_m.at<float>(v, u));
      n += std::floor(q.x() / 0.1) == 3 && std::floor(q.y() / 0.1) == 2;
    }
  }
  ASSERT_GT(n, 0);
  double mu = 0, var = 0;
  ASSERT_TRUE(det.cell(0.35, 0.25, &mu, &var));
  EXPECT_NEAR(mu, 1.0, 1e-5);
  EXPECT_NEAR(var, sigma_h * sigma_h / n, 1e-3 * sigma_h * sigma_h / n);
  for (int k = 2; k <= 4; ++k) {
    det.update(f);
    ASSERT_TRUE(det.cell(0.35, 0.25, &mu, &var));
    EXPECT_NEAR(var, sigma_h * sigma_h / (n * k), 1e-3 * sigma_h * sigma_h / (n * k));  // 1 / frames
  }
}

TEST(Forster, NoisyPlaneMeansStayWithinThreeSigma) {
  sim::AnalyticWorld w;
  w.addGround(1.0, SemanticClass::kTerrain);
  ForsterParams p;
  p.k_z = 1.2e-3;  // a ZED-like rig: sigma_z = 7.7 cm at 8 m
  ForsterDetector det(p);
  const Eigen::Isometry3d T = cameraPoseFromMount({0.05, 0.05, 9.0}, 0.0, 0.0);
  DetectorFrame f = frameOf(w, T);
  SplitMix64 rng(3);
  for (int v = 0; v < kCam.height; ++v) {
    for (int u = 0; u < kCam.width; ++u) {
      float& z = f.depth_m.at<float>(v, u);
      const double s = p.k_z * z * z;
      // Box-Muller from the project's own generator.
      const double g = std::sqrt(-2.0 * std::log(1.0 - rng.uniform(0, 1))) * std::cos(2 * kPi * rng.uniform(0, 1));
      z = static_cast<float>(z + s * g);
    }
  }
  det.update(f);
  const double sigma_h = p.k_z * 64.0;
  int cells = 0, inside = 0;
  for (double x = -2.0; x < 2.0; x += 0.1) {
    for (double y = -2.0; y < 2.0; y += 0.1) {
      double mu, var;
      if (!det.cell(x + 0.05, y + 0.05, &mu, &var)) continue;
      const double n = sigma_h * sigma_h / var;  // pixels fused into the cell
      ++cells;
      inside += std::fabs(mu - 1.0) < 3.0 * sigma_h / std::sqrt(n) + 1e-4;
    }
  }
  ASSERT_GT(cells, 1000);
  EXPECT_GE(inside, 0.99 * cells);
}

TEST(Forster, FlatSquareAmongTilesWinsAtItsCentre) {
  const Eigen::Vector2d flat(2.0, 1.0);
  ForsterDetector det;
  // The score saturates at D = 2 R_eff, so the square's whole inner part ties; ties go to the cell closest
  // to the UAV, which hovers over the square's centre.
  const DetectorOutput out =
      det.process(frameOf(tiles(12, 9, flat), cameraPoseFromMount({flat.x(), flat.y(), 12}, 0.0, 0.0)));
  ASSERT_FALSE(out.candidates.empty());
  const Eigen::Vector3d b = out.candidates[0].p_W;
  EXPECT_LE(std::fabs(b.x() - flat.x()), 0.1 + 1e-9) << b.transpose();
  EXPECT_LE(std::fabs(b.y() - flat.y()), 0.1 + 1e-9) << b.transpose();
}

TEST(Forster, MovingTheUavKeepsWorldHeightsAndClearsWhatScrollsOut) {
  sim::AnalyticWorld w = ground();
  w.addBox({-1, -1, -0.5}, {1, 1, 0.5}, SemanticClass::kHouses);
  ForsterParams p;
  p.grid_cells = 64;  // 6.4 m: a 1 m move scrolls 10 columns out
  ForsterDetector det(p);
  det.update(frameOf(w, cameraPoseFromMount({0.05, 0.05, 8}, 0.0, 0.0)));
  double before = 0, after = 0, var = 0;
  ASSERT_TRUE(det.cell(0.55, 0.55, &before, &var));
  ASSERT_TRUE(det.cell(-3.05, 0.55, nullptr, nullptr));  // the map's west edge
  sim::AnalyticWorld empty = ground();
  DetectorFrame moved = frameOf(w, cameraPoseFromMount({1.05, 0.05, 8}, 0.0, 0.0));
  moved.depth_m.setTo(0.0f);  // no new measurement: only the scroll acts
  det.update(moved);
  ASSERT_TRUE(det.cell(0.55, 0.55, &after, &var));
  EXPECT_EQ(before, after);
  EXPECT_FALSE(det.cell(-3.05, 0.55, nullptr, nullptr));  // scrolled out and cleared
  EXPECT_FALSE(det.cell(3.95, 0.55, nullptr, nullptr));   // scrolled in: unobserved
  det.reset();
  EXPECT_FALSE(det.cell(0.55, 0.55, nullptr, nullptr));
}

TEST(Forster, FifteenDegreePlaneHasNoLandableCell) {
  sim::AnalyticWorld w;
  w.addRamp(-30, -30, 60, 60, -8.0, degToRad(15.0), SemanticClass::kTerrain);
  ForsterDetector det;
  const DetectorOutput out = det.process(frameOf(w, cameraPoseFromMount({0, 0, 12}, 0.0, 0.0)));
  EXPECT_TRUE(out.candidates.empty());
  EXPECT_EQ(cv::countNonZero(det.landableMask()), 0);
}

// ---------------------------------------------------------------- Hinzmann
cv::Mat twoTextureImage(std::uint64_t seed) {
  cv::Mat rgb(kCam.height, kCam.width, CV_8UC3);
  SplitMix64 rng(seed);
  for (int v = 0; v < rgb.rows; ++v) {
    for (int u = 0; u < rgb.cols; ++u) {
      if (u < 320) {
        const double g = std::sqrt(-2.0 * std::log(1.0 - rng.uniform(0, 1))) * std::cos(2 * kPi * rng.uniform(0, 1));
        const int n = static_cast<int>(std::lround(2.0 * g));
        rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<uchar>(110 + n), cv::saturate_cast<uchar>(130 + n),
                                            cv::saturate_cast<uchar>(100 + n));
      } else {
        const bool on = ((u / 2 + v / 2 + static_cast<int>(rng.next() % 3)) % 2) == 0;
        const uchar c = on ? 235 : 20;
        rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(c, static_cast<uchar>(rng.next() % 256), c);
      }
    }
  }
  return rgb;
}

void patchesOf(const cv::Mat& rgb, cv::Mat& samples, std::vector<int>& labels) {
  for (int v0 = 0; v0 + 32 <= rgb.rows; v0 += 32) {
    for (int u0 = 0; u0 + 32 <= rgb.cols; u0 += 32) {
      const std::vector<float> f = textureFeatures(rgb, cv::Rect(u0, v0, 32, 32));
      samples.push_back(cv::Mat(1, kTextureFeatureCount, CV_32F, const_cast<float*>(f.data())).clone());
      labels.push_back(u0 < 320 ? 1 : 0);
    }
  }
}

TextureClassifier trainedTwoTextureForest() {
  cv::Mat samples;
  std::vector<int> labels;
  for (std::uint64_t s = 100; s < 104; ++s) patchesOf(twoTextureImage(s), samples, labels);
  TextureClassifier c;
  c.train(samples, labels);
  return c;
}

}  // namespace
}  // namespace autoland::baselines
