// Hinzmann's texture forest, footprint plane and approach (docs/baselines.md, section 4) on analytic worlds.
#include <autoland/baselines/baselines.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/reference_frames.hpp>

#include "../src/hinzmann_approach.hpp"

#include <Eigen/Eigenvalues>
#include <filesystem>
#include <limits>
#include <map>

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

TEST(Hinzmann, TextureForestSeparatesSmoothFromRoughAndPicksTheSmoothHalf) {
  const TextureClassifier forest = trainedTwoTextureForest();
  cv::Mat held, truth_unused;
  std::vector<int> labels;
  patchesOf(twoTextureImage(999), held, labels);
  int right = 0;
  for (int i = 0; i < held.rows; ++i) {
    std::vector<float> f(held.ptr<float>(i), held.ptr<float>(i) + kTextureFeatureCount);
    right += (forest.probability(f) >= 0.5f) == (labels[static_cast<std::size_t>(i)] == 1);
  }
  EXPECT_GT(right, 0.95 * held.rows);
  HinzmannDetector det(HinzmannParams(), forest);
  DetectorFrame f = frameOf(ground(), kNadir20);
  f.rgb = twoTextureImage(999);
  const DetectorOutput out = det.process(f);
  EXPECT_FALSE(det.degraded());
  ASSERT_FALSE(out.candidates.empty());
  EXPECT_LT(out.candidates[0].u, 320);
  for (const Candidate& c : out.candidates) EXPECT_LT(c.u, 320 + 32);
}

TEST(Hinzmann, PoleOnTheApproachRejectsTheSite) {
  // A stride-grid pixel about 4 m from the nadir, and a 6 m pole 0.5 m from it toward the nadir.
  const int uc = 4 + 8 * 28, vc = 4 + 8 * 30;  // (228, 244)
  const Eigen::Vector3d site = kNadir20 * kCam.backProject(uc, vc, 20.0);
  ASSERT_GT(site.head<2>().norm(), 3.0);
  const Eigen::Vector2d toward_nadir = -site.head<2>().normalized();
  auto acceptedNear = [&](const sim::AnalyticWorld& w) {
    HinzmannDetector det{HinzmannParams(), TextureClassifier()};
    det.process(frameOf(w, kNadir20));
    EXPECT_TRUE(det.degraded());
    for (const Candidate& c : det.acceptedCentres()) {
      if (c.u == uc && c.v == vc) return true;
    }
    return false;
  };
  EXPECT_TRUE(acceptedNear(ground()));
  sim::AnalyticWorld with_pole = ground();
  const Eigen::Vector2d pole = site.head<2>() + 0.5 * toward_nadir;
  with_pole.addCylinder({pole.x(), pole.y(), 0.0}, 0.15, 6.0, SemanticClass::kOther);
  EXPECT_FALSE(acceptedNear(with_pole));
}

// ---------------------------------------------------------------- Hinzmann's approach obstacles
// process() asks a k-d tree for the obstacles near each approach; these hold it to the brute force it
// replaced (every sample against every centre), bit for bit.
std::uint64_t bitsOf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// A centre as process() sees it before the approach (steps 3 and 4 repeated, with std::hypot as before, every pixel
// of the window): its footprint plane (the detector's own) and the hazards that gate it.
struct FootprintSite {
  int u = 0, v = 0;
  Eigen::Vector3d centre, mean, n;
  double h_s = 0.0, h_r = 0.0;
};

struct HazardScene {
  std::vector<Eigen::Vector3d> samples;  // the obstacle samples
  std::vector<FootprintSite> sites;      // every stride-grid centre with a footprint, as if all promising
  cv::Mat clean, valid;
};

HazardScene hazardScene(const DetectorFrame& f, const HinzmannParams& p, int every = 1) {
  const PinholeCamera& cam = f.camera;
  HazardScene s;
  sanitizeDepth(f.depth_m, p.common.range(), s.clean, s.valid);
  const double reff = p.common.reff();
  cv::Mat pw(s.clean.size(), CV_64FC3);
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      if (!s.valid.at<unsigned char>(v, u)) continue;
      const Eigen::Vector3d q = f.T_W_C * cam.backProject(u, v, s.clean.at<float>(v, u));
      pw.at<cv::Vec3d>(v, u) = cv::Vec3d(q.x(), q.y(), q.z());
      if (u % p.obstacle_stride_px == 0 && v % p.obstacle_stride_px == 0) s.samples.push_back(q);
    }
  }
  const int ps = p.patch_px, gw = cam.width / ps, gh = cam.height / ps;
  for (int vc = p.stride_px / 2; vc < gh * ps; vc += p.stride_px) {
    for (int uc = p.stride_px / 2 + (vc / p.stride_px % every) * p.stride_px; uc < gw * ps; uc += every * p.stride_px) {
      if (!s.valid.at<unsigned char>(vc, uc)) continue;
      const cv::Vec3d cw = pw.at<cv::Vec3d>(vc, uc);
      FootprintSite site;
      site.u = uc;
      site.v = vc;
      site.centre = Eigen::Vector3d(cw[0], cw[1], cw[2]);
      const int win = static_cast<int>(std::ceil(3.0 * cam.fx * reff / s.clean.at<float>(vc, uc))) + 1;
      std::vector<Eigen::Vector3d> pts;
      for (int v = std::max(0, vc - win); v <= std::min(cam.height - 1, vc + win); ++v) {
        for (int u = std::max(0, uc - win); u <= std::min(cam.width - 1, uc + win); ++u) {
          if (!s.valid.at<unsigned char>(v, u)) continue;
          const cv::Vec3d q = pw.at<cv::Vec3d>(v, u);
          if (std::hypot(q[0] - site.centre.x(), q[1] - site.centre.y()) <= reff) pts.emplace_back(q[0], q[1], q[2]);
        }
      }
      if (pts.size() < 10) continue;
      const detail::FootprintPlane plane = detail::footprintPlane(pts);
      site.mean = plane.mean;
      site.n = plane.n;
      site.h_s = plane.slope_rad / p.theta_max_rad;
      site.h_r = plane.rms_m / p.r_max_m;
      s.sites.push_back(site);
    }
  }
  return s;
}

detail::ApproachQuery approachOf(const FootprintSite& s, const Eigen::Vector3d& uav, const HinzmannParams& p) {
  return {uav, s.centre + Eigen::Vector3d(0, 0, p.approach_height_m), s.centre, s.mean, s.n, p.common.reff(),
          p.obstacle_above_m};
}

// The brute force's h_o at every site, after checking that the index gives the same
// double; the shares of h_o = 1, 0 < h_o < 1 and of h_o = 0 with an obstacle in sight.
struct HazardCounts {
  int sites = 0, full = 0, partial = 0, beyond = 0;
};

HazardCounts compareHazards(const HazardScene& s, const Eigen::Vector3d& uav, const HinzmannParams& p,
                            std::vector<double>* h_o = nullptr) {
  const double reff = p.common.reff(), cutoff = detail::obstacleCutoff(reff, p.d_c_m);
  EXPECT_EQ(detail::obstacleHazard(cutoff, reff, p.d_c_m), 0.0);
  const detail::ApproachObstacleIndex index(s.samples);
  HazardCounts counts;
  int mismatches = 0;
  for (std::size_t i = 0; i < s.sites.size(); ++i) {
    const FootprintSite& site = s.sites[i];
    const detail::ApproachQuery q = approachOf(site, uav, p);
    const double brute = detail::approachClearanceBruteForce(s.samples, q), fast = index.clearance(q, cutoff);
    const double h_brute = detail::obstacleHazard(brute, reff, p.d_c_m), h_fast = detail::obstacleHazard(fast, reff, p.d_c_m);
    const bool same = bitsOf(h_fast) == bitsOf(h_brute) && (brute < cutoff ? bitsOf(fast) == bitsOf(brute) : fast >= cutoff);
    if (!same && mismatches++ < 5) {
      ADD_FAILURE() << "site (" << site.u << ", " << site.v << "): clearance " << fast << " for " << brute << ", h_o "
                    << h_fast << " for " << h_brute;
    }
    ++counts.sites;
    counts.full += h_brute == 1.0;
    counts.partial += h_brute > 0.0 && h_brute < 1.0;
    counts.beyond += h_brute == 0.0 && std::isfinite(brute);
    if (h_o) h_o->push_back(h_brute);
  }
  EXPECT_EQ(mismatches, 0);
  return counts;
}

struct HazardFrame {
  std::string name;
  DetectorFrame frame;
  cv::Mat semantic;
};

DetectorFrame detectorFrameOf(const PinholeCamera& cam, const Eigen::Isometry3d& T, const FrameImages& view) {
  DetectorFrame f;
  f.camera = cam;
  f.T_W_C = T;
  f.depth_m = view.depth_m;
  f.rgb = sim::shadeView(view, T.linear());
  return f;
}

// The reference frames (rubble beside the roof, nadir and tilted; the ramps), a field of poles as tall as
// most approaches are high where they reach them, and the roof seen obliquely. Rendered once.
const std::vector<HazardFrame>& hazardFrames() {
  static const std::vector<HazardFrame> frames = [] {
    std::vector<HazardFrame> frames;
    for (const std::string name : {"rubble", "tilted", "ramps"}) {
      const testing::ReferenceFrame r = testing::referenceFrame(name);
      frames.push_back({name, detectorFrameOf(r.camera, r.T_W_C, r.view), r.view.semantic});
    }
    sim::AnalyticWorld poles = ground();
    for (double x = -9; x <= 9; x += 3) {
      for (double y = -9; y <= 9; y += 3) poles.addCylinder({x, y, 0.0}, 0.15, 7.0, SemanticClass::kOther);
    }
    const Eigen::Isometry3d low = cameraPoseFromMount({0.4, 0.3, 10}, 0.0, 0.0);
    const FrameImages pole_view = poles.render(kCam, low);
    frames.push_back({"poles", detectorFrameOf(kCam, low, pole_view), pole_view.semantic});
    const Eigen::Isometry3d oblique = cameraPoseFromMount({-3, 1, 16}, degToRad(20), degToRad(30));
    const FrameImages roof = sim::AnalyticWorld::named("flat-roof", 2).render(kCam, oblique);
    frames.push_back({"roof-oblique", detectorFrameOf(kCam, oblique, roof), roof.semantic});
    return frames;
  }();
  return frames;
}

// Every frame's sites with default parameters and the brute force's h_o at each (checked against the
// index on the way), computed once for the two tests below.
struct HazardResult {
  HazardScene scene;
  std::vector<double> h_o;
  HazardCounts counts;
};

const std::vector<HazardResult>& defaultHazards() {
  static const std::vector<HazardResult> results = [] {
    std::vector<HazardResult> r;
    for (const HazardFrame& hf : hazardFrames()) {
      SCOPED_TRACE(hf.name);
      HazardResult h;
      h.scene = hazardScene(hf.frame, HinzmannParams());
      h.counts = compareHazards(h.scene, hf.frame.T_W_C.translation(), HinzmannParams(), &h.h_o);
      r.push_back(std::move(h));
    }
    return r;
  }();
  return results;
}

TEST(Hinzmann, ApproachIndexGivesTheBruteForceHazardOnReferenceFrames) {
  HazardCounts total;
  for (std::size_t f = 0; f < hazardFrames().size(); ++f) {
    const HazardFrame& hf = hazardFrames()[f];
    const HazardCounts& c = defaultHazards()[f].counts;
    EXPECT_GT(c.sites, 1000) << hf.name;
    total.sites += c.sites;
    total.full += c.full;
    total.partial += c.partial;
    total.beyond += c.beyond;
    RecordProperty(hf.name + "_full_partial_beyond",
                   std::to_string(c.full) + " " + std::to_string(c.partial) + " " + std::to_string(c.beyond));
  }
  // Enough sites on each side of the falloff for the comparison to mean something.
  EXPECT_GT(total.full, 200);
  EXPECT_GT(total.partial, 200);
  EXPECT_GT(total.beyond, 200);
}

TEST(Hinzmann, ApproachIndexGivesTheBruteForceHazardForOtherParameters) {
  const std::vector<HazardFrame>& frames = hazardFrames();
  HinzmannParams base;
  std::vector<HinzmannParams> variants(5, base);
  variants[0].obstacle_above_m = 0.0;
  variants[1].obstacle_above_m = 0.02;
  variants[1].d_c_m = 0.3;
  variants[2].d_c_m = 3.0;
  variants[3].approach_height_m = 0.0;  // the descent leg is a point
  variants[4].approach_height_m = 6.0;
  variants[4].common.uav_radius_m = 0.6;
  for (const HinzmannParams& p : variants) {
    for (const HazardFrame& hf : frames) {
      SCOPED_TRACE(hf.name + ", obstacle_above_m " + std::to_string(p.obstacle_above_m) + ", d_c_m " +
                   std::to_string(p.d_c_m) + ", approach_height_m " + std::to_string(p.approach_height_m));
      const HazardCounts c = compareHazards(hazardScene(hf.frame, p, 9), hf.frame.T_W_C.translation(), p);
      EXPECT_GT(c.sites, 100);
    }
  }
}

TEST(Hinzmann, ApproachIndexGivesTheBruteForceHazardAtEveryBoundary) {
  // A level site at the origin, the UAV off to the side: one obstacle at a time, just inside and outside
  // reff, reff + d_c and the cutoff from the descent leg, and at the plane's threshold height.
  const HinzmannParams p;
  const double reff = p.common.reff(), cutoff = detail::obstacleCutoff(reff, p.d_c_m);
  const detail::ApproachQuery q{{0, 8, 15}, {0, 0, 2}, {0, 0, 0}, {0, 0, 0}, {0, 0, 1}, reff, p.obstacle_above_m};
  std::vector<Eigen::Vector3d> obstacles;
  for (const double r : {reff, reff + p.d_c_m, cutoff}) {
    double x = r;
    for (int k = 0; k < 4; ++k) x = std::nextafter(x, 0.0);
    for (int k = 0; k < 9; ++k, x = std::nextafter(x, 10.0)) obstacles.emplace_back(x, 0.0, 1.0);
  }
  // Across reff from the slanted leg, beside its middle (0, 4, 8.5).
  double x = reff;
  for (int k = 0; k < 4; ++k) x = std::nextafter(x, 0.0);
  for (int k = 0; k < 9; ++k, x = std::nextafter(x, 10.0)) obstacles.emplace_back(x, 4.0, 8.5);
  double z = p.obstacle_above_m;
  for (int k = 0; k < 4; ++k) z = std::nextafter(z, 0.0);
  for (int k = 0; k < 9; ++k, z = std::nextafter(z, 10.0)) obstacles.emplace_back(-0.8, 0.3, z);
  // Ground all round, so that the tree has depth and the obstacle sits among points it prunes.
  std::vector<Eigen::Vector3d> ground_points;
  for (double x = -6; x <= 6; x += 0.2) {
    for (double y = -6; y <= 6; y += 0.2) ground_points.emplace_back(x, y, 0.0);
  }
  int zero = 0, one = 0, between = 0;
  for (const Eigen::Vector3d& o : obstacles) {
    std::vector<Eigen::Vector3d> samples = ground_points;
    samples.push_back(o);
    const double brute = detail::approachClearanceBruteForce(samples, q);
    const double fast = detail::ApproachObstacleIndex(samples).clearance(q, cutoff);
    const double h = detail::obstacleHazard(brute, reff, p.d_c_m);
    EXPECT_EQ(bitsOf(detail::obstacleHazard(fast, reff, p.d_c_m)), bitsOf(h)) << o.transpose();
    if (brute < cutoff) {
      EXPECT_EQ(bitsOf(fast), bitsOf(brute)) << o.transpose();
    }
    zero += h == 0.0;
    one += h == 1.0;
    between += h > 0.0 && h < 1.0;
  }
  // Each boundary is crossed: some obstacles on either side of each.
  EXPECT_GE(zero, 10);
  EXPECT_GE(one, 3);
  EXPECT_GE(between, 10);
}

TEST(Hinzmann, ApproachIndexGivesTheBruteForceHazardOnRandomClouds) {
  SplitMix64 rng(2018);
  int mismatches = 0, partial = 0;
  for (int cloud = 0; cloud < 4; ++cloud) {
    std::vector<Eigen::Vector3d> samples;
    for (int i = 0; i < 4000; ++i) samples.emplace_back(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-1, 4));
    const detail::ApproachObstacleIndex index(samples);
    for (int k = 0; k < 500; ++k) {
      detail::ApproachQuery q;
      q.site = Eigen::Vector3d(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-1, 3));
      q.above = q.site + Eigen::Vector3d(0, 0, rng.uniform(0, 4));
      q.uav = Eigen::Vector3d(rng.uniform(-15, 15), rng.uniform(-15, 15), rng.uniform(3, 30));
      q.mean = q.site + Eigen::Vector3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      q.n = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 1.0).normalized();
      q.reff = rng.uniform(0.1, 1.0);
      q.obstacle_above_m = rng.uniform(0.0, 1.0);
      const double d_c = rng.uniform(0.05, 3.0), cutoff = detail::obstacleCutoff(q.reff, d_c);
      const double brute = detail::approachClearanceBruteForce(samples, q), fast = index.clearance(q, cutoff);
      const double h = detail::obstacleHazard(brute, q.reff, d_c);
      mismatches += bitsOf(detail::obstacleHazard(fast, q.reff, d_c)) != bitsOf(h) ||
                    (brute < cutoff && bitsOf(fast) != bitsOf(brute));
      partial += h > 0.0 && h < 1.0;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(partial, 100);
  EXPECT_EQ(detail::ApproachObstacleIndex({}).clearance(detail::ApproachQuery{}, 1.0),
            std::numeric_limits<double>::infinity());
}

TEST(Hinzmann, FootprintTestIsHypotsAnswer) {
  SplitMix64 rng(15);
  int mismatches = 0;
  for (int i = 0; i < 200000; ++i) {
    const double r = rng.uniform(0.01, 2.0), a = rng.uniform(0, 2 * kPi);
    // Near the rim (a few ulps either way) and anywhere in the window.
    double dx = r * std::cos(a), dy = r * std::sin(a);
    if (i % 2) {
      dx *= rng.uniform(0, 3);
      dy *= rng.uniform(0, 3);
    } else {
      for (int k = static_cast<int>(rng.next() % 7); k > 0; --k) dx = std::nextafter(dx, i % 4 ? 10.0 : -10.0);
    }
    mismatches += detail::hypotAtMost(dx, dy, r) != (std::hypot(dx, dy) <= r);
  }
  EXPECT_EQ(mismatches, 0);
}

// The detector itself: with every patch promising and with a forest, the centres it accepts and their
// scores are those of the brute force's h_o.
TEST(Hinzmann, DetectorKeepsTheBruteForceDecisions) {
  const HinzmannParams p;
  const std::vector<HazardFrame>& frames = hazardFrames();
  TextureClassifier forest;
  {
    cv::Mat samples;
    std::vector<int> labels;
    collectTrainingPatches(frames[0].frame.rgb, frames[0].semantic, p.patch_px, samples, labels);
    forest.train(samples, labels);
  }
  int rejected_by_approach = 0, compared = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const HazardFrame& hf = frames[f];
    for (const bool with_forest : {false, true}) {
      if (with_forest && hf.name != "rubble" && hf.name != "tilted") continue;
      SCOPED_TRACE(hf.name + (with_forest ? ", forest" : ", all promising"));
      HinzmannDetector det(p, with_forest ? forest : TextureClassifier());
      const DetectorOutput out = det.process(hf.frame);
      EXPECT_EQ(det.degraded(), !with_forest);
      const HazardScene& s = defaultHazards()[f].scene;
      const std::vector<double>& h_o = defaultHazards()[f].h_o;
      // process()'s promising regions and their areas, from its p_land map.
      const int ps = p.patch_px, gw = kCam.width / ps, gh = kCam.height / ps;
      ASSERT_EQ(out.maps.at(0).name, "p_land");
      const cv::Mat& p_full = out.maps.at(0).map;
      cv::Mat p_land(gh, gw, CV_32FC1), labels;
      for (int r = 0; r < gh; ++r) {
        for (int c = 0; c < gw; ++c) p_land.at<float>(r, c) = p_full.at<float>(r * ps, c * ps);
      }
      const int n_labels = cv::connectedComponents(p_land >= p.p_min, labels, 4, CV_32S);
      std::vector<double> area(static_cast<std::size_t>(n_labels), 0.0);
      for (int v = 0; v < gh * ps; ++v) {
        for (int u = 0; u < gw * ps; ++u) {
          const int l = labels.at<int>(v / ps, u / ps);
          if (l > 0 && s.valid.at<unsigned char>(v, u)) {
            const double z = s.clean.at<float>(v, u);
            area[l] += (z / kCam.fx) * (z / kCam.fy);
          }
        }
      }
      const double reff = p.common.reff();
      std::map<std::pair<int, int>, double> expected;
      for (std::size_t i = 0; i < s.sites.size(); ++i) {
        const FootprintSite& site = s.sites[i];
        const int l = labels.at<int>(site.v / ps, site.u / ps);
        if (l <= 0 || area[l] < kPi * reff * reff || site.h_s >= 1.0 || site.h_r >= 1.0) continue;
        if (h_o[i] >= 1.0) {
          ++rejected_by_approach;
          continue;
        }
        const double J = p.w_s * site.h_s + p.w_r * site.h_r + p.w_o * h_o[i];
        expected[{site.u, site.v}] = std::clamp(p_land.at<float>(site.v / ps, site.u / ps) * (1.0 - J), 0.0, 1.0);
      }
      ASSERT_FALSE(expected.empty());
      EXPECT_EQ(det.acceptedCentres().size(), expected.size());
      for (const Candidate& c : det.acceptedCentres()) {
        const auto it = expected.find({c.u, c.v});
        if (it == expected.end()) {
          ADD_FAILURE() << "accepted (" << c.u << ", " << c.v << "), which the brute force rejects";
          continue;
        }
        EXPECT_DOUBLE_EQ(c.score, it->second) << c.u << ", " << c.v;
        ++compared;
      }
    }
  }
  RecordProperty("compared", compared);
  RecordProperty("rejected_by_approach", rejected_by_approach);
  EXPECT_GT(compared, 5000);
  EXPECT_GT(rejected_by_approach, 50);
}

TEST(Hinzmann, TiltedHalfIsRejected) {
  sim::AnalyticWorld w = ground();
  // Image left is world +y for a nadir view with pan 0: a 20-degree plane over y > 0.
  w.addRamp(-25, 0, 50, 40, -3.0, degToRad(20.0), SemanticClass::kTerrain);
  HinzmannDetector det{HinzmannParams(), TextureClassifier()};
  det.process(frameOf(w, kNadir20));
  ASSERT_FALSE(det.acceptedCentres().empty());
  for (const Candidate& c : det.acceptedCentres()) EXPECT_LT(c.p_W.y(), 0.0) << c.p_W.transpose();
}

TEST(Hinzmann, RoughTilesAreRejected) {
  sim::AnalyticWorld w = ground();
  SplitMix64 rng(5);
  // The left half of the nadir view at 20 m (world y > 0) is 0.1 m tiles.
  for (int i = 0; i < 300; ++i) {
    for (int j = 0; j < 200; ++j) {
      const double x = -15.0 + 0.1 * i, y = 0.1 * j;
      w.addBox({x, y, -0.5}, {x + 0.1, y + 0.1, rng.uniform(0.0, 0.3)}, SemanticClass::kRocks);
    }
  }
  HinzmannParams p;
  HinzmannDetector det(p, TextureClassifier());
  det.process(frameOf(w, kNadir20));
  ASSERT_FALSE(det.acceptedCentres().empty());
  // Within 30 degrees of the optical axis. Farther out, tall tiles hide the low ones from this single
  // view and the visible surface fits a plane better than the tiles do (docs/baselines-impl.md).
  int oblique_accepted = 0;
  for (const Candidate& c : det.acceptedCentres()) {
    const bool inside_tiles = c.p_W.y() > kReff && c.p_W.y() < 20 - kReff && std::fabs(c.p_W.x()) < 15 - kReff;
    if (!inside_tiles) continue;
    if (c.p_W.head<2>().norm() < 20.0 * std::tan(degToRad(30.0))) {
      ADD_FAILURE() << "rough tiles accepted at " << c.p_W.transpose();
    } else {
      ++oblique_accepted;
    }
  }
  RecordProperty("oblique_accepted", oblique_accepted);
}

TEST(Hinzmann, TrainingLeavesTheCallersRandomNumbersAlone) {
  cv::theRNG().state = 12345;
  const cv::RNG before = cv::theRNG();
  trainedTwoTextureForest();
  EXPECT_EQ(cv::theRNG().state, before.state);
  // And the same data give the same forest whatever the caller's RNG held.
  cv::theRNG().state = 777;
  const TextureClassifier a = trainedTwoTextureForest();
  const TextureClassifier b = trainedTwoTextureForest();
  const std::vector<float> f = textureFeatures(twoTextureImage(6), cv::Rect(32, 0, 32, 32));
  EXPECT_EQ(a.probability(f), b.probability(f));
}

TEST(Hinzmann, ModelFileIsWrittenWhole) {
  const TextureClassifier forest = trainedTwoTextureForest();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "hinzmann_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  forest.save((dir / "model.yml").string());
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "model.yml");  // no temporary left behind
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(forest.save((dir / "no_such_dir" / "model.yml").string()), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "no_such_dir"));
}

TEST(Hinzmann, ModelFileIsVersioned) {
  const TextureClassifier forest = trainedTwoTextureForest();
  const std::string path = ::testing::TempDir() + "/hinzmann_model.yml";
  forest.save(path);
  const TextureClassifier back = TextureClassifier::load(path);
  const std::vector<float> f = textureFeatures(twoTextureImage(5), cv::Rect(0, 0, 32, 32));
  EXPECT_EQ(back.probability(f), forest.probability(f));
  EXPECT_THROW(TextureClassifier::load(::testing::TempDir() + "/none.yml"), std::runtime_error);
  {
    cv::FileStorage fs(::testing::TempDir() + "/foreign.yml", cv::FileStorage::WRITE);
    fs << "autoland_model" << "hinzmann-texture-forest" << "version" << 99 << "feature_count" << 22;
  }
  EXPECT_THROW(TextureClassifier::load(::testing::TempDir() + "/foreign.yml"), std::runtime_error);
}

// ---------------------------------------------------------------- PX4's safe landing planner
// Nadir from 7 m (its design hovers at about 8 m): the image (90 by 74 degrees) covers the whole 10 m grid,
// about 130 points in each 0.25 m cell.
const Eigen::Isometry3d kHover = cameraPoseFromMount({0.1, -0.1, 7}, 0.0, 0.0);

int landableCount(const Px4SlpGrid& g) { return cv::countNonZero(g.land); }

}  // namespace
}  // namespace autoland::baselines
