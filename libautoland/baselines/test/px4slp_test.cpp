// PX4's safe landing planner (docs/baselines.md, section 5) on analytic worlds.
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

TEST(Px4Slp, FlatPlaneIsLandableAndTheCentreIsChosen) {
  Px4SlpParams off;
  off.smoothing_size = 0;  // the cells' own test alone: every cell
  Px4SlpDetector plain(off);
  plain.process(frameOf(ground(), kHover));
  EXPECT_EQ(landableCount(plain.lastGrid()), 40 * 40);
  Px4SlpDetector det;  // the .cfg defaults
  const DetectorOutput out = det.process(frameOf(ground(), kHover));
  // With the neighbourhood test the grid's rim fails (its windows hold too few landable cells: the
  // padding beyond the edge counts as not landable); every cell 3 or more from the edge passes.
  const Px4SlpGrid& g = det.lastGrid();
  for (int r = 3; r < 37; ++r) {
    for (int c = 3; c < 37; ++c) ASSERT_TRUE(g.land.at<unsigned char>(r, c)) << r << " " << c;
  }
  EXPECT_FALSE(g.land.at<unsigned char>(0, 0));
  ASSERT_FALSE(out.candidates.empty());
  EXPECT_NEAR(out.candidates[0].p_W.x(), 0.1, 1e-9);  // the centre patch: the spot under the vehicle
  EXPECT_NEAR(out.candidates[0].p_W.y(), -0.1, 1e-9);
  EXPECT_NEAR(out.candidates[0].p_W.z(), 0.0, 1e-6);
  EXPECT_GT(out.candidates[0].score, 0.4);
}

TEST(Px4Slp, AStepSplitsTheGridWithATightNeighbourhood) {
  sim::AnalyticWorld w = ground();
  w.addBox({0.1, -20, -1}, {20, 20, 0.3}, SemanticClass::kRocks);  // a 0.3 m step at the cell edge x = 0.1
  Px4SlpParams p;
  p.smoothing_size = 1;           // PX4's own test "mean": a 3 x 3 neighbourhood
  p.min_n_land_cells = 1;
  p.max_n_mean_diff_cells = 2;
  Px4SlpDetector det(p);
  det.process(frameOf(w, kHover));
  const Px4SlpGrid& g = det.lastGrid();
  // Columns 19 and 20 touch the step (the grid starts at x = -4.9): their windows hold 3 cells across it.
  for (int r = 2; r < 38; ++r) {
    EXPECT_FALSE(g.land.at<unsigned char>(r, 19)) << r;
    EXPECT_FALSE(g.land.at<unsigned char>(r, 20)) << r;
    EXPECT_TRUE(g.land.at<unsigned char>(r, 10)) << r;
    EXPECT_TRUE(g.land.at<unsigned char>(r, 30)) << r;
  }
  // With its defaults (11 x 11, up to 70 cells not level) the same step goes unseen: at most 55 cells of a
  // window lie across it, and every cell is level within itself.
  Px4SlpDetector defaults;
  const DetectorOutput out = defaults.process(frameOf(w, kHover));
  for (int r = 5; r < 35; ++r) EXPECT_TRUE(defaults.lastGrid().land.at<unsigned char>(r, 20)) << r;
  ASSERT_FALSE(out.candidates.empty());
  EXPECT_NEAR(out.candidates[0].p_W.x(), 0.1, 1e-9);  // the chosen patch straddles the step
}

TEST(Px4Slp, NoisyPlaneIsNotLandable) {
  DetectorFrame f = frameOf(ground(), kHover);
  cv::Mat noise(f.depth_m.size(), CV_32FC1);
  cv::theRNG().state = 5;
  cv::randn(noise, 0.0, 0.25);  // height std 0.25 m at nadir
  f.depth_m = f.depth_m + noise;
  Px4SlpDetector det;
  const DetectorOutput out = det.process(f);
  EXPECT_EQ(landableCount(det.lastGrid()), 0);
  EXPECT_TRUE(out.candidates.empty());
  // 0.15 m passes the 0.2 m limit.
  cv::randn(noise, 0.0, 0.15);
  f.depth_m = frameOf(ground(), kHover).depth_m + noise;
  EXPECT_FALSE(det.process(f).candidates.empty());
}

TEST(Px4Slp, TooFewPointsPerCellIsNotLandable) {
  // From 30 m a 0.25 m cell holds about 7 points of this camera: the .cfg's 100 refuses them all, the
  // simulation's 1 does not.
  const Eigen::Isometry3d high = cameraPoseFromMount({0.1, -0.1, 30}, 0.0, 0.0);
  Px4SlpDetector cfg(Px4SlpParams::preset("px4-default"));
  EXPECT_TRUE(cfg.process(frameOf(ground(), high)).candidates.empty());
  EXPECT_EQ(landableCount(cfg.lastGrid()), 0);
  const double mean_count = cv::mean(cfg.lastGrid().count)[0];
  EXPECT_GT(mean_count, 4.0);
  EXPECT_LT(mean_count, 10.0);
  Px4SlpDetector sim(Px4SlpParams::preset("px4-sim"));
  EXPECT_FALSE(sim.process(frameOf(ground(), high)).candidates.empty());
}

TEST(Px4Slp, PatchSearchFindsTheNearestFullyLandablePatchInCompassOrder) {
  cv::Mat can = cv::Mat::ones(40, 40, CV_8UC1);
  // A 5 x 5 hole at the centre. The search goes out ring by ring (a ring: i cells along each of the 8
  // compass rays); along +x a disk of radius 6 clears the hole 9 cells out, along the diagonal (1, 1)
  // already 7 out: the first patch found is (27, 27).
  can(cv::Rect(18, 18, 5, 5)).setTo(0);
  std::vector<cv::Point> first = landingPatches(can, 6);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0], cv::Point(27, 27));
  // Only rows 0 to 14 landable: a patch needs its centre on rows 6 to 8, first reached on ring 12, where
  // the compass order tries (-1, -1) before (0, -1).
  can.setTo(0);
  can(cv::Rect(0, 0, 40, 15)).setTo(1);
  first = landingPatches(can, 6);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0], cv::Point(8, 8));
  // Only rows 0 to 12: the centre row 6 would need ring 14, past the generator's last (13): no spot.
  can.setTo(0);
  can(cv::Rect(0, 0, 40, 13)).setTo(1);
  EXPECT_TRUE(landingPatches(can, 6).empty());
  // All landable: the centre itself.
  can.setTo(1);
  EXPECT_EQ(landingPatches(can, 6).front(), cv::Point(20, 20));
  // Nothing landable: no spot.
  can.setTo(0);
  EXPECT_TRUE(landingPatches(can, 6).empty());
}

TEST(Px4Slp, BinningAndTheTemporalFilter) {
  // Points in and out of a 10 m grid of 1 m cells centred on (5, 5): mean and population variance per cell.
  const std::vector<Eigen::Vector3d> pts = {{0.5, 0.5, 1.0}, {0.6, 0.4, 3.0}, {9.5, 9.5, 2.0}, {10.5, 5, 7.0}, {-0.1, 5, 7.0}};
  Px4SlpGrid g = binPointCloud(pts, {5, 5}, 10, 1);
  EXPECT_EQ(g.cells, 10);
  EXPECT_EQ(g.count.at<int>(0, 0), 2);
  EXPECT_DOUBLE_EQ(g.mean.at<double>(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(g.variance.at<double>(0, 0), 1.0);
  EXPECT_EQ(g.count.at<int>(9, 9), 1);
  EXPECT_EQ(cv::sum(g.count)[0], 3.0);  // the two outside are left out
  Px4SlpGrid previous = g;
  previous.mean = cv::Mat(g.mean.size(), CV_64FC1, cv::Scalar(10.0));
  previous.variance = cv::Mat(g.variance.size(), CV_64FC1, cv::Scalar(0.0));  // a new buffer, not g's
  combineGrids(g, previous, 0.9);
  EXPECT_DOUBLE_EQ(g.mean.at<double>(0, 0), 0.9 * 10.0 + 0.1 * 2.0);
  EXPECT_DOUBLE_EQ(g.variance.at<double>(0, 0), 0.1 * 1.0);
}


}  // namespace
}  // namespace autoland::baselines
