// The paper's detector on analytic worlds with known answers.
#include <autoland/core/detector.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/footprint.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland {
namespace {

const PinholeCamera kCam = PinholeCamera::defaultCamera();

using testing::footprintSupported;

TEST(Mittal, PresetsAreThePapers) {
  const MittalParams sim = MittalParams::sim(), real = MittalParams::real(), em = MittalParams::emergency();
  EXPECT_DOUBLE_EQ(sim.c1, 0.05);
  EXPECT_DOUBLE_EQ(sim.c2, 0.40);
  EXPECT_DOUBLE_EQ(sim.c3, 0.40);
  EXPECT_DOUBLE_EQ(sim.c4, 0.15);
  EXPECT_DOUBLE_EQ(sim.threshold, 0.72);
  EXPECT_DOUBLE_EQ(sim.sites.cluster_distance_m, 0.5);
  EXPECT_DOUBLE_EQ(sim.sites.cluster_dz_m, 0.01);
  EXPECT_DOUBLE_EQ(real.c1, 0.15);
  EXPECT_DOUBLE_EQ(real.c2, 0.35);
  EXPECT_DOUBLE_EQ(real.c3, 0.40);
  EXPECT_DOUBLE_EQ(real.c4, 0.10);
  EXPECT_DOUBLE_EQ(real.threshold, 0.70);
  EXPECT_DOUBLE_EQ(real.sites.cluster_dz_m, 0.05);
  EXPECT_DOUBLE_EQ(em.c1, 0.1);
  EXPECT_DOUBLE_EQ(em.c4, 0.7);
  EXPECT_DOUBLE_EQ(sim.uav_radius_m, 0.26);
  EXPECT_NEAR(radToDeg(sim.theta_th_rad), 15.0, 1e-12);
  EXPECT_THROW(MittalParams::preset("fast"), std::invalid_argument);
}

TEST(Mittal, BadParamsAreRefusedWithTheirName) {
  MittalParams p;
  p.c1 = 0.5;  // sum 1.45
  try {
    p.validate();
    FAIL() << "weights summing to 1.45 were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sum"), std::string::npos) << e.what();
  }
  p = MittalParams();
  p.uav_radius_m = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = MittalParams();
  EXPECT_THROW(p.set("no_such_param", 1.0), std::invalid_argument);
  EXPECT_THROW(p.set("max_candidates", 2.5), std::invalid_argument);
}

TEST(Mittal, FlatRoofAmongRubble) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("flat-roof", 7);
  MittalDetector det(MittalParams::sim());
  for (double h : {15.0, 25.0}) {
    const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, h}, 0.0, 0.0);
    const FrameImages view = world.render(kCam, T);
    const MittalResult r = det.detect(view.depth_m, kCam, T);
    ASSERT_FALSE(r.candidates.empty()) << "height " << h;
    // The best candidates are on the roof, at least the UAV radius inside its edge.
    for (std::size_t i = 0; i < std::min<std::size_t>(5, r.candidates.size()); ++i) {
      const Eigen::Vector3d& p = r.candidates[i].p_W;
      EXPECT_NEAR(p.z(), 6.0, 1e-3) << "candidate " << i << " at height " << h;
      EXPECT_LE(std::max(std::fabs(p.x()), std::fabs(p.y())), 5.0 - 0.26) << i;
    }
    // Every candidate, roof or ground, has its whole footprint on one surface.
    for (const Candidate& c : r.candidates) {
      EXPECT_TRUE(footprintSupported(world, c.p_W, 0.26, 0.05))
          << "candidate at " << c.p_W.transpose() << " score " << c.score;
      EXPECT_GE(c.score, 0.72);
      EXPECT_LE(c.score, 1.0);
      // The world point is the back-projection of its pixel.
      const Eigen::Vector3d p = T * kCam.backProject(c.u, c.v, view.depth_m.at<float>(c.v, c.u));
      EXPECT_LT((p - c.p_W).norm(), 1e-9);
    }
  }
}

TEST(Mittal, RampsBelowFifteenDegreesAcceptedAboveRejected) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("ramps", 1);
  MittalDetector det(MittalParams::sim());
  for (const sim::RampInfo& ramp : sim::rampsOfRampsWorld()) {
    // Close over the ramp so that it fills the view.
    const Eigen::Isometry3d T = cameraPoseFromMount(ramp.top_center_W + Eigen::Vector3d(0, 0, 5), 0.0, 0.0);
    const FrameImages view = world.render(kCam, T);
    const MittalResult r = det.detect(view.depth_m, kCam, T);
    int on_ramp = 0;
    for (const Candidate& c : r.candidates) {
      const bool on_top = std::fabs(c.p_W.x()) < 4.0 && std::fabs(c.p_W.y() - ramp.top_center_W.y()) < 3.0 &&
                          c.p_W.z() > 0.01;
      on_ramp += on_top;
    }
    if (ramp.angle_deg < 15.0) {
      EXPECT_GT(on_ramp, 0) << "ramp " << ramp.angle_deg << " deg was rejected";
    } else {
      EXPECT_EQ(on_ramp, 0) << "ramp " << ramp.angle_deg << " deg was accepted";
    }
  }
}

TEST(Mittal, NothingOnOrBesideAThinPole) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("pole", 1);
  MittalDetector det(MittalParams::sim());
  for (double h : {10.0, 20.0}) {
    const Eigen::Isometry3d T = cameraPoseFromMount({2.0, 0.0, h}, 0.0, 0.0);
    const FrameImages view = world.render(kCam, T);
    const MittalResult r = det.detect(view.depth_m, kCam, T);
    EXPECT_FALSE(r.candidates.empty());  // level ground all around
    for (const Candidate& c : r.candidates) {
      EXPECT_LT(c.p_W.z(), 0.01) << "a candidate on the pole";
      EXPECT_GT(std::hypot(c.p_W.x(), c.p_W.y()), 0.1 + 0.26) << "a candidate touching the pole";
    }
  }
}

TEST(Mittal, HolesOfNaNZeroAndInfAreSkippedAndKeptClearOf) {
  cv::Mat depth(kCam.height, kCam.width, CV_32FC1, cv::Scalar(12.0f));
  depth(cv::Rect(100, 100, 40, 40)).setTo(std::numeric_limits<float>::quiet_NaN());
  depth(cv::Rect(300, 200, 40, 40)).setTo(0.0f);
  depth(cv::Rect(500, 300, 40, 40)).setTo(std::numeric_limits<float>::infinity());
  depth(cv::Rect(200, 400, 40, 40)).setTo(-3.0f);
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 12}, 0.0, 0.0);
  MittalDetector det(MittalParams::sim());
  const MittalResult r = det.detect(depth, kCam, T);
  ASSERT_FALSE(r.candidates.empty());
  const double r_px = kCam.fx * 0.26 / 12.0;
  for (const Candidate& c : r.candidates) {
    for (const cv::Rect& hole : {cv::Rect(100, 100, 40, 40), cv::Rect(300, 200, 40, 40),
                                 cv::Rect(500, 300, 40, 40), cv::Rect(200, 400, 40, 40)}) {
      const double dx = std::max({hole.x - c.u, 0, c.u - (hole.x + hole.width - 1)});
      const double dy = std::max({hole.y - c.v, 0, c.v - (hole.y + hole.height - 1)});
      EXPECT_GE(std::hypot(dx, dy), r_px) << "candidate at (" << c.u << ", " << c.v << ")";
    }
  }
  // No NaN leaks into any map, and every map stays in [0, 1].
  for (const cv::Mat* m : {&r.maps->J_DE, &r.maps->J_FL, &r.maps->J_N, &r.maps->J_EC, &r.maps->J}) {
    EXPECT_TRUE(cv::checkRange(*m, true, nullptr, 0.0, 1.0 + 1e-6));
  }
  EXPECT_EQ(r.valid_pixels, kCam.width * kCam.height - 4 * 1600);
}

TEST(Mittal, AllInvalidFrameGivesNoSites) {
  MittalDetector det(MittalParams::sim());
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 12}, 0.0, 0.0);
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), 0.0f, std::numeric_limits<float>::infinity(), 500.0f}) {
    cv::Mat depth(kCam.height, kCam.width, CV_32FC1, cv::Scalar(bad));
    const MittalResult r = det.detect(depth, kCam, T);
    EXPECT_TRUE(r.candidates.empty());
    EXPECT_EQ(r.valid_pixels, 0);
    EXPECT_EQ(cv::countNonZero(r.maps->J), 0);
  }
}

TEST(Mittal, WrongImageSizeOrTypeIsAnError) {
  MittalDetector det;
  const Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  EXPECT_THROW(det.detect(cv::Mat(100, 100, CV_32FC1, cv::Scalar(5)), kCam, T), std::invalid_argument);
  EXPECT_THROW(det.detect(cv::Mat(480, 640, CV_16UC1, cv::Scalar(5)), kCam, T), std::invalid_argument);
  EXPECT_THROW(det.detect(cv::Mat(), kCam, T), std::invalid_argument);
}

TEST(Mittal, SizeFilterAtTwoDepths) {
  // A valid strip 14 px wide between invalid columns: its centre is 7 px from a hole. The UAV radius
  // projects to 320 * 0.26 / 10 = 8.3 px at 10 m (too small a strip) and 2.8 px at 30 m (large enough).
  MittalParams p = MittalParams::sim();
  p.c1 = 0.0;
  p.c2 = 0.0;
  p.c3 = 1.0;
  p.c4 = 0.0;  // steepness only, so that the threshold does not depend on the strip's flatness
  p.threshold = 0.5;
  for (double z : {10.0, 30.0}) {
    cv::Mat depth(kCam.height, kCam.width, CV_32FC1, cv::Scalar(0.0f));
    depth.colRange(313, 327).setTo(static_cast<float>(z));
    MittalDetector det(p);
    const MittalResult r = det.detect(depth, kCam, cameraPoseFromMount({0, 0, z}, 0.0, 0.0));
    if (z < 20.0) {
      EXPECT_TRUE(r.candidates.empty()) << "depth " << z;
    } else {
      ASSERT_FALSE(r.candidates.empty()) << "depth " << z;
      for (const Candidate& c : r.candidates) {
        EXPECT_GE(r.maps->flatness_px.at<float>(c.v, c.u), 320.0 * 0.26 / z);
      }
    }
  }
}

TEST(Mittal, CandidatesAreBoundedAndFootprintApart) {
  cv::Mat depth(kCam.height, kCam.width, CV_32FC1, cv::Scalar(10.0f));
  MittalParams p = MittalParams::sim();
  p.max_candidates = 40;
  MittalDetector det(p);
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 10}, 0.0, 0.0);
  const MittalResult r = det.detect(depth, kCam, T);
  ASSERT_EQ(r.candidates.size(), 40u);
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(r.candidates[i].score, r.candidates[i - 1].score);
    }
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((r.candidates[i].p_W - r.candidates[j].p_W).norm(), p.nms_radius_m);
    }
  }
}

TEST(Mittal, DeterministicOutput) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("flat-roof", 3);
  const Eigen::Isometry3d T = cameraPoseFromMount({-8, 0, 15}, degToRad(30), 0.0);
  const FrameImages view = world.render(kCam, T);
  MittalDetector a, b;
  const auto ra = a.detect(view.depth_m, kCam, T).candidates;
  const auto rb = b.detect(view.depth_m, kCam, T).candidates;
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].u, rb[i].u);
    EXPECT_EQ(ra[i].v, rb[i].v);
    EXPECT_EQ(ra[i].score, rb[i].score);
  }
}

// One detector reuses its buffers from frame to frame: a sequence run twice on the same detector, and
// once on a fresh one, gives the same candidates and the same decision map at every frame.
TEST(Mittal, BufferReuseOverASequenceIsDeterministic) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("mixed", 3);
  std::vector<cv::Mat> depths;
  std::vector<Eigen::Isometry3d> poses;
  for (const sim::ViewSpec& v : sim::namedSequence("mixed")) {
    poses.push_back(cameraPoseFromMount({v.x_m, v.y_m, v.height_m}, degToRad(v.tilt_deg), degToRad(v.pan_deg)));
    depths.push_back(world.render(kCam, poses.back()).depth_m);
  }
  depths[1](cv::Rect(100, 100, 200, 150)).setTo(std::numeric_limits<float>::quiet_NaN());  // a hole between frames
  const auto run = [&](MittalDetector& d, std::vector<std::vector<Candidate>>& cands, std::vector<cv::Mat>& maps) {
    for (std::size_t i = 0; i < depths.size(); ++i) {
      const MittalResult r = d.detect(depths[i], kCam, poses[i]);
      cands.push_back(r.candidates);
      maps.push_back(r.maps->J.clone());
    }
  };
  MittalDetector reused, fresh;
  std::vector<std::vector<Candidate>> c1, c2, c3;
  std::vector<cv::Mat> m1, m2, m3;
  run(reused, c1, m1);
  run(reused, c2, m2);
  run(fresh, c3, m3);
  ASSERT_GE(depths.size(), 3u);
  for (std::size_t i = 0; i < depths.size(); ++i) {
    for (const auto* other : {&c2, &c3}) {
      ASSERT_EQ(c1[i].size(), (*other)[i].size()) << "frame " << i;
      for (std::size_t k = 0; k < c1[i].size(); ++k) {
        EXPECT_EQ(c1[i][k].u, (*other)[i][k].u);
        EXPECT_EQ(c1[i][k].v, (*other)[i][k].v);
        EXPECT_EQ(c1[i][k].score, (*other)[i][k].score);
      }
    }
    EXPECT_EQ(cv::norm(m1[i], m2[i], cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_EQ(cv::norm(m1[i], m3[i], cv::NORM_INF), 0.0) << "frame " << i;
  }
}

}  // namespace
}  // namespace autoland
