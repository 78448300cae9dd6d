// Detection that knows its sensor (docs/detector.md): the depth's sigma map, the stereo preset's noise-aware
// stages on analytic worlds whose depth carries sigma_z = k z^2, the candidates' sigmas, and the site list's
// fusion of repeated observations by their variances.
#include <autoland/base/rng.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/core/site_list.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/footprint.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace autoland {
namespace {

const PinholeCamera kCamera = PinholeCamera::defaultCamera();

// The exact depth with Gaussian noise k z^2 per pixel (own generator: the same on every platform).
cv::Mat noisy(const cv::Mat& depth, double k, std::uint64_t seed) {
  cv::Mat out = depth.clone();
  SplitMix64 rng(seed);
  for (auto it = out.begin<float>(); it != out.end<float>(); ++it) {
    if (std::isfinite(*it) && *it > 0.0f) *it += static_cast<float>(k * *it * *it * rng.gaussian());
  }
  return out;
}

TEST(DepthNoise, TheRigsSigmaAndTheRangeItResolves) {
  const DepthNoise n = DepthNoise::fromRig(0.1, 320.0 * 0.12);
  EXPECT_NEAR(n.k_per_m, 0.1 / 38.4, 1e-15);
  EXPECT_NEAR(n.sigmaAt(10.0), 100.0 * 0.1 / 38.4, 1e-12);  // 0.26 m at 10 m, as the issue says
  // Resolved while 2 sqrt(2) sigma_z <= 0.08 m: sigma_z <= 2.83 cm.
  const double z = resolvedRange(n);
  EXPECT_NEAR(2.0 * std::sqrt(2.0) * n.sigmaAt(z), kFlatnessToleranceM, 1e-12);
  EXPECT_TRUE(stepResolved(n.sigmaAt(z * 0.99)));
  EXPECT_FALSE(stepResolved(n.sigmaAt(z * 1.01)));
  EXPECT_TRUE(std::isinf(resolvedRange(DepthNoise{})));
  EXPECT_THROW(DepthNoise::fromRig(0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(DepthNoise::fromRig(std::numeric_limits<double>::quiet_NaN(), 38.4), std::invalid_argument);
}

TEST(DepthNoise, SigmaMapAndCandidatesCarryIt) {
  cv::Mat depth(kCamera.height, kCamera.width, CV_32FC1, cv::Scalar(10.0f));
  depth.at<float>(5, 7) = std::numeric_limits<float>::quiet_NaN();
  depth.at<float>(6, 7) = 0.0f;
  cv::Mat sigma;
  depthSigmaMap(depth, DepthRange{}, DepthNoise{0.001}, sigma);
  EXPECT_FLOAT_EQ(sigma.at<float>(0, 0), 0.1f);
  EXPECT_EQ(sigma.at<float>(5, 7), 0.0f);
  EXPECT_EQ(sigma.at<float>(6, 7), 0.0f);
  // Nadir: the height's sigma is sigma_z at the principal point; a pixel off axis sees its ray's z as well,
  // which for a nadir camera is still 1 (z_C is the height).
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 10}, 0.0, 0.0);
  std::vector<Candidate> c(3);
  c[0].u = static_cast<int>(kCamera.cx);
  c[0].v = static_cast<int>(kCamera.cy);
  c[1].u = 7;  // on the NaN pixel: unknown, left alone
  c[1].v = 5;
  c[2].u = 0;
  c[2].v = 0;
  c[2].sigma_flatness_m = 0.5;  // already given by its method: kept
  c[2].resolved = false;
  attachDepthSigma(c, sigma, kCamera, T);
  EXPECT_NEAR(c[0].sigma_height_m, 0.1, 1e-6);
  EXPECT_NEAR(c[0].sigma_flatness_m, std::sqrt(2.0) * 0.1, 1e-6);
  EXPECT_FALSE(c[0].resolved);  // 2 sqrt(2) 0.1 m > 0.08 m
  EXPECT_EQ(c[1].sigma_height_m, 0.0);
  EXPECT_TRUE(c[1].resolved);
  EXPECT_EQ(c[2].sigma_flatness_m, 0.5);
  EXPECT_EQ(c[2].sigma_height_m, 0.0);
  // Tilted 45 degrees: a depth error moves the point along the ray, which falls at 45 degrees at the centre.
  std::vector<Candidate> t(1);
  t[0].u = static_cast<int>(kCamera.cx);
  t[0].v = static_cast<int>(kCamera.cy);
  attachDepthSigma(t, sigma, kCamera, cameraPoseFromMount({0, 0, 10}, degToRad(45.0), 0.0));
  EXPECT_NEAR(t[0].sigma_height_m, 0.1 * std::sqrt(0.5), 2e-3);
}

// The look of descend-and-confirm: from confirmationHeight above the site, the site on the optical axis of a
// camera tilted 30 degrees lies at 0.8 of the range the rig resolves, so its footprint is resolved there.
TEST(DepthNoise, TheConfirmationHeightSeesTheSiteResolvedOnTheAxis) {
  const double tilt = degToRad(30.0);
  const DepthNoise rig = DepthNoise::fromRig(0.2, 320.0 * 0.12);  // 0.0052 per m: resolved below 2.33 m
  const double h = confirmationHeight(rig, tilt);
  EXPECT_NEAR(h, 0.8 * resolvedRange(rig) * std::cos(tilt), 1e-12);
  EXPECT_NEAR(h, 1.61, 0.01);
  EXPECT_TRUE(stepResolved(rig.sigmaAt(h / std::cos(tilt))));
  EXPECT_FALSE(stepResolved(rig.sigmaAt(1.3 * h / std::cos(tilt))));
  EXPECT_DOUBLE_EQ(confirmationHeight(DepthNoise{}, tilt), 8.0);       // exact depth
  EXPECT_DOUBLE_EQ(confirmationHeight(DepthNoise{0.05}, tilt), 1.5);   // a rig too poor: not below 1.5 m
  EXPECT_DOUBLE_EQ(confirmationHeight(DepthNoise{1e-6}, 0.0), 8.0);    // a fine one: not above 8 m
}

// The finding and its answer: on depth with k = 0.0005 or 0.0026 the stereo preset never calls an
// unsupported footprint resolved, at any range; and once the camera is below the range the rig resolves, it
// finds resolved sites on the flat roof.
// The pre-filters of prefilterDepth on a plane with the rig's noise, a step of many sigmas and holes.
TEST(DepthPrefilter, EachLowersTheNoiseKeepsHolesAndABigStep) {
  const double k = 0.0052;  // this project's rig (sigma_d 0.2 px, f b 38.4 px m)
  cv::Mat truth(120, 160, CV_32FC1);
  for (int v = 0; v < truth.rows; ++v) {
    for (int u = 0; u < truth.cols; ++u) truth.at<float>(v, u) = u < 80 ? 5.0f : 8.0f;  // 14 k in inverse depth
  }
  cv::Mat depth = noisy(truth, k, 7);
  for (int v = 40; v < 50; ++v) {
    for (int u = 20; u < 30; ++u) depth.at<float>(v, u) = 0.0f;  // a hole
  }
  depth.at<float>(100, 40) = std::numeric_limits<float>::quiet_NaN();
  const auto rms = [&](const cv::Mat& z, bool near_step) {
    double sum = 0;
    int n = 0;
    for (int v = 0; v < z.rows; ++v) {
      for (int u = 0; u < z.cols; ++u) {
        const bool at_step = std::abs(u - 80) <= 2;
        if (at_step != near_step || !(z.at<float>(v, u) > 0)) continue;
        const double e = z.at<float>(v, u) - truth.at<float>(v, u);
        sum += e * e;
        ++n;
      }
    }
    return std::sqrt(sum / n);
  };
  cv::Mat clean, valid, scratch;
  sanitizeDepth(depth, DepthRange{}, clean, valid);
  const double raw = rms(clean, false), raw_step = rms(clean, true);
  for (const DepthPrefilter f : {DepthPrefilter::kMedian3, DepthPrefilter::kMedian5, DepthPrefilter::kBilateral}) {
    cv::Mat z = clean.clone();
    prefilterDepth(z, valid, DepthRange{}, f, DepthNoise{k}, scratch);
    const std::string name = depthPrefilterName(f);
    EXPECT_LT(rms(z, false), 0.8 * raw) << name << ": the noise away from the step";
    EXPECT_LT(rms(z, true), 1.5 * raw_step) << name << ": the step is no ramp";
    for (int v = 40; v < 50; ++v) {
      for (int u = 20; u < 30; ++u) EXPECT_EQ(z.at<float>(v, u), 0.0f) << name << ": a hole stays one";
    }
    EXPECT_EQ(z.at<float>(100, 40), 0.0f) << name;
    // The pixels beside the hole are not pulled towards 0 (the median's 0s and the bilateral's -1s).
    for (int v = 40; v < 50; ++v) EXPECT_GT(z.at<float>(v, 30), 4.0f) << name;
    EXPECT_EQ(depthPrefilterFromName(name), f);
  }
  cv::Mat z = clean.clone();
  prefilterDepth(z, valid, DepthRange{}, DepthPrefilter::kBilateral, DepthNoise{}, scratch);
  EXPECT_EQ(cv::norm(z, clean, cv::NORM_INF), 0.0) << "the bilateral filter is a no-op for exact depth";
  EXPECT_THROW(depthPrefilterFromName("gaussian"), std::invalid_argument);
}

// One test per noise level (ctest runs them side by side: under qemu each is minutes).
class NoiseAwareAtK : public ::testing::TestWithParam<double> {};

TEST_P(NoiseAwareAtK, StereoPresetResolvesNoUnsafeSiteAndFindsTheRoofLowEnough) {
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("flat-roof", 7);
  const MittalParams params = MittalParams::stereo();
  const double k = GetParam();
  const double resolves = resolvedRange(DepthNoise{k}, params.canny_low_m, params.edge_noise_k);
  MittalDetector det(params);
  int resolved_on_roof_low = 0, proposals_high = 0;
  std::uint64_t seed = k < 0.001 ? 1 : 37;  // the noise of each k's 36 views as when one test ran both
  // Under an emulator (AUTOLAND_TEST_EMULATED, the arm64 toolchain file), where each view costs about 50 times more,
  // the nadir views alone: the same ranges over the roof, its edge and the rubble, each with its own noise as here.
  const bool nadir_only = std::getenv("AUTOLAND_TEST_EMULATED") != nullptr;
  if (nadir_only) std::printf("note: emulated: the 18 nadir views of the 36\n");
  for (const double range : {2.5, 0.8 * resolves, 1.5 * resolves, 10.0, 15.0, 20.0}) {
    for (const double x : {0.0, 4.0, 8.0}) {  // the roof's centre, its edge, the rubble beside it
      for (const double tilt : {0.0, 30.0}) {
        if (nadir_only && tilt != 0.0) {
          ++seed;
          continue;
        }
        const Eigen::Isometry3d T = cameraPoseFromMount({x, 0, 6.0 + range}, degToRad(tilt), 0.0);
        const cv::Mat exact = world.render(kCamera, T).depth_m;
        const cv::Mat depth = noisy(exact, k, seed++);
        cv::Mat sigma;
        depthSigmaMap(depth, params.range, DepthNoise{k}, sigma);
        const MittalResult r = det.detect(depth, kCamera, T, sigma);
        for (const Candidate& c : r.candidates) {
          EXPECT_TRUE(std::isfinite(c.sigma_height_m) && c.sigma_height_m > 0.0);
          if (!c.resolved) continue;
          EXPECT_TRUE(testing::footprintSupported(world, c.p_W, params.uav_radius_m, 0.05))
              << "k " << k << " range " << range << " x " << x << " tilt " << tilt << ": resolved candidate at "
              << c.p_W.transpose() << " score " << c.score << " sigma_z " << c.sigma_height_m;
          if (range <= resolves && std::max(std::fabs(c.p_W.x()), std::fabs(c.p_W.y())) < 5.0 &&
              std::fabs(c.p_W.z() - 6.0) < 0.2) {
            ++resolved_on_roof_low;
          }
        }
        if (range > resolves) proposals_high += static_cast<int>(r.candidates.size());
      }
    }
  }
  EXPECT_GT(resolved_on_roof_low, 0) << "k " << k << ": no resolved site on the roof below " << resolves << " m";
  std::printf("k %.4f: resolves below %.2f m; %d resolved on the roof below it, %d proposals above it\n", k, resolves,
              resolved_on_roof_low, proposals_high);
}

// The two noise levels: 20 cm at 20 m, and 1 m at 20 m (its rig's 0.1 px disparity error).
INSTANTIATE_TEST_SUITE_P(NoiseAware, NoiseAwareAtK, ::testing::Values(0.0005, 0.0026),
                         [](const ::testing::TestParamInfo<double>& i) { return i.param < 0.001 ? "k0_0005" : "k0_0026"; });

Candidate at(double x, double y, double z, double score, double sigma_z) {
  Candidate c;
  c.p_W = Eigen::Vector3d(x, y, z);
  c.score = score;
  c.sigma_height_m = sigma_z;
  c.sigma_flatness_m = stepSigma(sigma_z);
  c.resolved = stepResolved(sigma_z);
  return c;
}

TEST(SiteFusion, ASiteSeenFromCloseOutweighsTheSameSiteSeenFromFar) {
  SiteList list;
  // From 25 m (sigma_z 0.31 m at k 0.0005): a high score and a height 0.4 m off; from 7 m (0.0245 m, resolved): the truth.
  ASSERT_EQ(list.add({at(1.0, 2.0, 6.4, 0.95, 0.3125)}, 0), 1u);
  ASSERT_EQ(list.add({at(1.02, 2.0, 6.0, 0.75, 0.0245)}, 1), 0u);  // a repeat: 0.4 m apart, within 2 sigma
  ASSERT_EQ(list.size(), 1u);
  const Site& s = list.sites()[0];
  const double wa = 1.0 / (0.3125 * 0.3125), wb = 1.0 / (0.0245 * 0.0245);
  EXPECT_NEAR(s.p_W.z(), (wa * 6.4 + wb * 6.0) / (wa + wb), 1e-12);
  EXPECT_NEAR(s.p_W.z(), 6.0, 0.005);
  EXPECT_NEAR(s.score, (wa * 0.95 + wb * 0.75) / (wa + wb), 1e-12);
  EXPECT_NEAR(s.sigma_height_m, 1.0 / std::sqrt(wa + wb), 1e-12);
  EXPECT_LT(s.sigma_height_m, 0.0245);
  EXPECT_EQ(s.observations, 2);
  EXPECT_FALSE(at(0, 0, 0, 0, 0.3125).resolved);
  EXPECT_TRUE(s.resolved);  // the close look resolved it
  const std::vector<Cluster> clusters = list.clusters();
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].sigma_height_m, s.sigma_height_m, 1e-12);
  EXPECT_TRUE(clusters[0].resolved);
}

TEST(SiteFusion, WithoutSigmasTheListIsThePapers) {
  SiteList list;
  ASSERT_EQ(list.add({at(1.0, 2.0, 6.0, 0.9, 0.0)}, 0), 1u);
  EXPECT_EQ(list.add({at(1.05, 2.0, 6.0, 0.5, 0.0)}, 1), 0u);  // a repeat, dropped: the first is kept as it was
  EXPECT_EQ(list.sites()[0].p_W, Eigen::Vector3d(1.0, 2.0, 6.0));
  EXPECT_EQ(list.sites()[0].score, 0.9);
  EXPECT_EQ(list.add({at(1.0, 2.0, 6.4, 0.5, 0.0)}, 2), 1u);  // 0.4 m above: another site, as before
  // Two sites 0.3 m apart in z never link without sigmas (cluster_dz 0.01 m) ...
  EXPECT_EQ(list.clusters().size(), 2u);
  // ... and link when their heights are that uncertain (the difference is within 2 sigma).
  SiteList noisy;
  noisy.add({at(0.0, 0.0, 6.0, 0.9, 0.2), at(0.4, 0.0, 6.3, 0.9, 0.2)}, 0);
  ASSERT_EQ(noisy.size(), 2u);
  EXPECT_EQ(noisy.clusters().size(), 1u);
  // A site fused from noisy looks does not pull in a site seen without sigma.
  EXPECT_EQ(noisy.add({at(0.05, 0.0, 6.3, 0.9, 0.0)}, 1), 1u);
}

}  // namespace
}  // namespace autoland
