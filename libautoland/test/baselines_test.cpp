// The baselines' known answers (docs/baselines.md, the tests of sections 2-5) on analytic worlds.
#include <autoland/baselines/baselines.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include "../src/baselines/hinzmann_approach.hpp"
#include "support/reference_frames.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace autoland::baselines {
namespace {

const PinholeCamera kCam = PinholeCamera::defaultCamera();

DetectorFrame frameOf(const sim::AnalyticWorld& world, const Eigen::Isometry3d& T) {
  DetectorFrame f;
  f.camera = kCam;
  f.T_W_C = T;
  f.depth_m = world.render(kCam, T).depth_m;
  return f;
}

sim::AnalyticWorld ground() {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  return w;
}

// Random 0.3 m tiles (0 to 0.3 m high) over [-xr, xr] x [-yr, yr], except a flat 3 m x 3 m square at
// `flat` (its top at 0.15 m).
sim::AnalyticWorld tiles(double xr, double yr, const Eigen::Vector2d& flat, double tile = 0.3, double hmax = 0.3,
                         std::uint64_t seed = 11) {
  sim::AnalyticWorld w = ground();
  SplitMix64 rng(seed);
  for (double x = -xr; x < xr; x += tile) {
    for (double y = -yr; y < yr; y += tile) {
      const double cx = x + tile / 2, cy = y + tile / 2;
      if (std::fabs(cx - flat.x()) < 1.5 && std::fabs(cy - flat.y()) < 1.5) continue;
      w.addBox({x, y, -0.5}, {x + tile, y + tile, rng.uniform(0.0, hmax)}, SemanticClass::kRocks);
    }
  }
  w.addBox({flat.x() - 1.5, flat.y() - 1.5, -0.5}, {flat.x() + 1.5, flat.y() + 1.5, 0.15}, SemanticClass::kRocks);
  return w;
}

const Eigen::Isometry3d kNadir20 = cameraPoseFromMount({0, 0, 20}, 0.0, 0.0);
const double kReff = 0.26 * 1.2;

// ---------------------------------------------------------------- Park
TEST(Park, PurePlaneEnergyOnlyPicksTheNadir) {
  ParkParams p;
  p.w_d = 0;
  p.w_f = 0;
  p.w_e = 1;
  ParkDetector det(p);
  const DetectorOutput out = det.process(frameOf(ground(), kNadir20));
  ASSERT_FALSE(out.candidates.empty());
  EXPECT_LE(std::abs(out.candidates[0].u - 320), 8);
  EXPECT_LE(std::abs(out.candidates[0].v - 240), 8);
}

TEST(Park, BoxEdgesAvoidedAndDepthWeightPicksTheTop) {
  sim::AnalyticWorld w = ground();
  w.addBox({-2.5, -2.5, -0.5}, {2.5, 2.5, 2.0}, SemanticClass::kHouses);
  ParkDetector det;
  const DetectorOutput out = det.process(frameOf(w, kNadir20));
  ASSERT_FALSE(out.candidates.empty());
  for (const Candidate& c : out.candidates) {
    const double ex = 2.5 - std::fabs(c.p_W.x()), ey = 2.5 - std::fabs(c.p_W.y());
    const double to_edge = (ex > 0 && ey > 0) ? std::min(ex, ey) : std::hypot(std::min(ex, 0.0), std::min(ey, 0.0));
    EXPECT_GE(to_edge, kReff) << c.p_W.transpose();
  }
  ParkParams p;
  p.w_d = 1;
  p.w_f = 0;
  p.w_e = 0;
  ParkDetector depth_only(p);
  const DetectorOutput top = depth_only.process(frameOf(w, kNadir20));
  ASSERT_FALSE(top.candidates.empty());
  EXPECT_NEAR(top.candidates[0].p_W.z(), 2.0, 1e-6);
}

TEST(Park, FlatPatchAmongTilesWins) {
  const Eigen::Vector2d flat(3.0, -2.0);
  ParkDetector det;
  const DetectorOutput out = det.process(frameOf(tiles(12, 9, flat), kNadir20));
  ASSERT_FALSE(out.candidates.empty());
  const Eigen::Vector3d b = out.candidates[0].p_W;
  EXPECT_LE(std::max(std::fabs(b.x() - flat.x()), std::fabs(b.y() - flat.y())), 1.5 - kReff) << b.transpose();
}

TEST(Park, NoWindowWithTooManyInvalidPixels) {
  DetectorFrame f = frameOf(ground(), kNadir20);
  f.depth_m(cv::Rect(200, 150, 120, 100)).setTo(std::numeric_limits<float>::quiet_NaN());
  ParkDetector det;
  det.process(f);
  ASSERT_FALSE(det.scoredWindows().empty());
  for (const Candidate& c : det.scoredWindows()) {
    const int r = static_cast<int>(std::ceil(kCam.fx * kReff / 20.0));
    int total = 0, bad = 0;
    for (int dv = -r; dv <= r; ++dv) {
      for (int du = -r; du <= r; ++du) {
        if (du * du + dv * dv > r * r) continue;
        ++total;
        bad += !std::isfinite(f.depth_m.at<float>(c.v + dv, c.u + du));
      }
    }
    EXPECT_LE(bad, 0.1 * total) << c.u << "," << c.v;
  }
}

// ---------------------------------------------------------------- Forster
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

// A centre as process() sees it before the approach (steps 3 to 5 repeated, with std::hypot as before):
// its footprint plane and the hazards that gate it.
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
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& q : pts) mean += q;
      mean /= static_cast<double>(pts.size());
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const auto& q : pts) cov += (q - mean) * (q - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / static_cast<double>(pts.size()));
      Eigen::Vector3d n = eig.eigenvectors().col(0);
      if (n.z() < 0) n = -n;
      double rms = 0;
      for (const auto& q : pts) rms += std::pow((q - mean).dot(n), 2);
      rms = std::sqrt(rms / static_cast<double>(pts.size()));
      site.mean = mean;
      site.n = n;
      site.h_s = std::acos(std::min(1.0, std::fabs(n.z()))) / p.theta_max_rad;
      site.h_r = rms / p.r_max_m;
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

// ---------------------------------------------------------------- all four
TEST(AllDetectors, InterfaceCrossChecks) {
  const DetectorRegistry& reg = detectorRegistry();
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("flat-roof", 2);
  const Eigen::Isometry3d T = cameraPoseFromMount({-3, 1, 16}, degToRad(20), degToRad(30));
  for (const std::string name : {"mittal", "park", "forster", "hinzmann"}) {
    auto a = reg.create(name, {}), b = reg.create(name, {});
    DetectorFrame f = frameOf(world, T);
    f.depth_m(cv::Rect(300, 200, 60, 60)).setTo(std::numeric_limits<float>::quiet_NaN());
    const DetectorOutput oa = a->process(f), ob = b->process(f);
    ASSERT_EQ(oa.candidates.size(), ob.candidates.size()) << name;  // deterministic
    for (std::size_t i = 0; i < oa.candidates.size(); ++i) {
      const Candidate& c = oa.candidates[i];
      EXPECT_EQ(c.score, ob.candidates[i].score) << name;
      EXPECT_GE(c.score, 0.0) << name;
      EXPECT_LE(c.score, 1.0) << name;
      ASSERT_TRUE(c.u >= 0 && c.v >= 0 && c.u < kCam.width && c.v < kCam.height) << name;
      if (name == "forster") continue;  // map cells: the pixel is the projection of the cell
      const float z = f.depth_m.at<float>(c.v, c.u);
      ASSERT_TRUE(std::isfinite(z)) << name << ": a site on a NaN pixel";
      EXPECT_LT((T * kCam.backProject(c.u, c.v, z) - c.p_W).norm(), 1e-6) << name;
    }
    EXPECT_FALSE(oa.candidates.empty()) << name;
    a->reset();
    DetectorFrame nan = f;
    nan.depth_m = cv::Mat(kCam.height, kCam.width, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    EXPECT_TRUE(a->process(nan).candidates.empty()) << name;
  }
  EXPECT_THROW(reg.create("park", DetectorConfig{"fast", {}, {}}), std::invalid_argument);
  EXPECT_THROW(reg.create("forster", DetectorConfig{"", {{"wings", 1.0}}, {}}), std::invalid_argument);
  EXPECT_THROW(reg.create("hinzmann", DetectorConfig{"", {}, {{"model", "/nonexistent/model.yml"}}}), std::runtime_error);
}

// docs/baselines.md section 5: a flat road strip beside a debris pile whose top (a 5-degree slab wider than
// 2 R_eff) is 2 m above the road. Which region each method picks is recorded, not asserted; each must pick.
TEST(AllDetectors, RoadOrRubbleTopIsRecorded) {
  sim::AnalyticWorld w = ground();
  w.addBox({-12, -15, -0.5}, {-4, 15, 0.02}, SemanticClass::kRoads);  // the road, x in [-12, -4]
  SplitMix64 rng(8);
  for (int i = 0; i < 400; ++i) {  // the pile around x = 5
    const double r = 5.0 * std::sqrt(rng.uniform(0, 1)), a = rng.uniform(0, 2 * kPi);
    const double x = 5.0 + r * std::cos(a), y = r * std::sin(a);
    const double s = rng.uniform(0.3, 1.0);
    w.addSphere({x, y, std::max(0.0, 1.8 * (1.0 - r / 5.0)) - 0.3 * s}, s, SemanticClass::kRocks);
  }
  w.addOrientedBox({5.0, 0.0, 2.0}, {1.4, 1.4, 0.3},
                   Eigen::AngleAxisd(degToRad(5.0), Eigen::Vector3d::UnitY()).toRotationMatrix(), SemanticClass::kHouses);
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 18}, 0.0, 0.0);
  const std::vector<std::string> names = detectorRegistry().names();
  ASSERT_GE(names.size(), 5u);
  for (const std::string& name : names) {
    // px4slp's .cfg wants 100 points in a 0.25 m cell, which no view from 18 m has (docs/baselines-impl.md):
    // its simulation's parameters (1 point) stand in.
    DetectorConfig config;
    if (name == "px4slp") config.preset = "px4-sim";
    auto det = detectorRegistry().create(name, config);
    const DetectorOutput out = det->process(frameOf(w, T));
    ASSERT_FALSE(out.candidates.empty()) << name;
    const Eigen::Vector3d b = out.candidates[0].p_W;
    const std::string region = b.z() > 1.5                                                       ? "rubble top"
                               : (b.x() >= -12 && b.x() <= -4 && std::fabs(b.z() - 0.02) < 0.01) ? "road"
                               : (std::hypot(b.x() - 5.0, b.y()) < 5.0)                          ? "pile"
                                                                                                 : "bare ground";
    RecordProperty(name, region);
    std::cout << name << " picks the " << region << " at " << b.transpose() << "\n";
  }
}

// Built with the baselines only (the onboard build registers mittal alone).
TEST(DepthNoise, EveryDetectorsCandidatesCarryTheFramesSigma) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("flat-roof", 7);
  DetectorFrame f;
  f.camera = kCam;
  f.T_W_C = cameraPoseFromMount({0, 0, 10}, 0.0, 0.0);
  f.depth_m = world.render(kCam, f.T_W_C).depth_m;
  depthSigmaMap(f.depth_m, DepthRange{}, DepthNoise{0.0005}, f.depth_sigma_m);
  for (const char* name : {"mittal", "park", "px4slp"}) {
    const auto det = detectorRegistry().create(name, DetectorConfig{});
    const DetectorOutput out = det->process(f);
    ASSERT_FALSE(out.candidates.empty()) << name;
    for (const Candidate& c : out.candidates) {
      const double z = f.depth_m.at<float>(c.v, c.u);
      EXPECT_NEAR(c.sigma_flatness_m, std::sqrt(2.0) * 0.0005 * z * z, 1e-5) << name;
      EXPECT_NEAR(c.sigma_height_m, 0.0005 * z * z, 1e-5) << name;  // nadir
    }
  }
}

}  // namespace
}  // namespace autoland::baselines
