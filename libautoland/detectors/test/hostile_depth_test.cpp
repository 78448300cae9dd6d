// Hostile depth through every detector and the site list (the reliability issue, item 5): 10,000 frames of NaN,
// +-inf, negative values, zeros, denormals, 1e30, values on the range's edges, all pixels invalid, one valid
// pixel, checkerboards of valid and invalid, spikes, and extreme tilts with the horizon in view, each through the
// five detectors, their site lists and LandingSiteStream. Required: no crash, no NaN or inf in any output,
// every score and map value in [0, 1], every candidate's pixel inside the image and its point finite. The worst
// time a frame is printed, never asserted.
#include <autoland/core/detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/core/stream.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace autoland {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kKinds = 16;

// The default's field of view at 96 x 72, so that 10,000 frames take seconds.
PinholeCamera smallCamera() { return testing::smallCamera(96, 72); }

// Frame k of the sweep: its kind is k mod kKinds; its base is a rendered view of the mixed world from a random
// pose (tilts up to 89 degrees: the horizon and the sky, where depth is 0, in view).
DetectorFrame hostileFrame(int k, const sim::AnalyticWorld& world, std::mt19937& rng, std::string* kind) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  DetectorFrame f;
  f.camera = smallCamera();
  const double tilt = (k % 7 == 0) ? 89.0 : 60.0 * uni(rng), pan = 360.0 * uni(rng);
  f.T_W_C = cameraPoseFromMount({-20 + 40 * uni(rng), -20 + 40 * uni(rng), 2 + 28 * uni(rng)}, degToRad(tilt), degToRad(pan));
  f.frame_id = "hostile-" + std::to_string(k);
  cv::Mat d = world.render(f.camera, f.T_W_C).depth_m;
  const int W = d.cols, H = d.rows;
  const auto fill = [&](float v) { d.setTo(cv::Scalar(v)); };
  switch (k % kKinds) {
    case 0: *kind = "NaN everywhere"; fill(kNaN); break;
    case 1: *kind = "+inf everywhere"; fill(kInf); break;
    case 2: *kind = "-inf everywhere"; fill(-kInf); break;
    case 3: *kind = "negative"; fill(-5.0f); break;
    case 4: *kind = "zeros"; fill(0.0f); break;
    case 5: *kind = "denormals"; fill(std::numeric_limits<float>::denorm_min() * 7); break;
    case 6: *kind = "1e30"; fill(1e30f); break;
    case 7: {
      *kind = "one valid pixel";
      const float z = 10.0f;
      fill(kNaN);
      d.at<float>(H / 2, W / 2) = z;
      break;
    }
    case 8:
    case 9: {
      const int cell = k % kKinds == 8 ? 1 : 4;
      *kind = cell == 1 ? "1-pixel checkerboard of valid and invalid" : "4-pixel checkerboard";
      for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u)
          if (((u / cell) + (v / cell)) % 2) d.at<float>(v, u) = kNaN;
      break;
    }
    case 10: {
      *kind = "every bad value mixed into the view";
      const float bad[] = {kNaN, kInf, -kInf, -1.0f, 0.0f, 1e-40f, 1e30f, 60.0001f, 0.04f};
      for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u)
          if (uni(rng) < 0.3) d.at<float>(v, u) = bad[static_cast<int>(uni(rng) * 9) % 9];
      break;
    }
    case 11: {
      *kind = "spikes on the view";
      for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u)
          if (uni(rng) < 0.05) d.at<float>(v, u) *= static_cast<float>(uni(rng) < 0.5 ? 0.01 : 100.0);
      break;
    }
    case 12: *kind = "on the range's edges"; for (auto it = d.begin<float>(); it != d.end<float>(); ++it) *it = uni(rng) < 0.5 ? 60.0f : 0.0500001f; break;
    case 13: *kind = "a constant plane"; fill(12.5f); break;
    case 14: *kind = "the view as rendered (horizon and sky at some tilts)"; break;
    default: *kind = "one valid row"; fill(kNaN); d.row(H / 2).setTo(cv::Scalar(8.0f)); break;
  }
  f.depth_m = d;
  return f;
}

bool finiteIn01(const cv::Mat& m) {
  if (m.empty()) return true;
  cv::Mat f;
  m.convertTo(f, CV_64F);
  return cv::checkRange(f, true, nullptr, 0.0, 1.0 + 1e-9);
}

TEST(HostileDepth, SweepThroughEveryDetectorTheSiteListsAndTheStream) {
  const DetectorRegistry& reg = detectors::registry();
  const auto world = sim::AnalyticWorld::named("mixed", 1);
  std::vector<std::string> names = reg.names();
  std::vector<std::unique_ptr<Detector>> detectors;
  std::vector<SiteList> lists;
  for (const std::string& n : names) {
    detectors.push_back(reg.create(n, {}));
    lists.emplace_back(detectors.back()->siteListParams());
  }
  StreamOptions options;
  options.site_capacity = 2000;
  LandingSiteStream stream(MittalParams::sim(), options);
  std::mt19937 rng(2026);
  std::map<std::string, double> worst_ms;
  std::map<std::string, std::string> worst_kind;
  std::map<std::string, long> candidates;
#ifdef AUTOLAND_SANITIZED
  // Under ASan and UBSan a frame costs 15 to 20 times the release build's; 1,000 frames still take every kind
  // 62 times. The release build runs all 10,000.
  constexpr int kFrames = 1000;
#else
  constexpr int kFrames = 10000;
#endif
  for (int k = 0; k < kFrames; ++k) {
    std::string kind;
    const DetectorFrame f = hostileFrame(k, world, rng, &kind);
    for (std::size_t i = 0; i < detectors.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      DetectorOutput out;
      ASSERT_NO_THROW(out = detectors[i]->process(f)) << names[i] << " on " << kind;
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (ms > worst_ms[names[i]]) {
        worst_ms[names[i]] = ms;
        worst_kind[names[i]] = kind;
      }
      for (const Candidate& c : out.candidates) {
        ASSERT_TRUE(c.score >= 0.0 && c.score <= 1.0) << names[i] << " on " << kind << ": score " << c.score;
        ASSERT_TRUE(c.p_W.allFinite()) << names[i] << " on " << kind;
        ASSERT_TRUE(c.u >= 0 && c.v >= 0 && c.u < f.camera.width && c.v < f.camera.height) << names[i] << " on " << kind;
      }
      candidates[names[i]] += static_cast<long>(out.candidates.size());
      for (const NamedMap& m : out.maps) ASSERT_TRUE(finiteIn01(m.map)) << names[i] << " map " << m.name << " on " << kind;
      lists[i].add(out.candidates, k);
    }
    ASSERT_NO_THROW(stream.process(f.depth_m, f.camera, f.T_W_C, 0.1 * k)) << kind;
    for (const Candidate& c : stream.candidates()) ASSERT_TRUE(c.score >= 0.0 && c.score <= 1.0 && c.p_W.allFinite()) << kind;
    if (k % 1000 == 999) {  // the lists' clusters now and then: finite, scores in [0, 1]
      for (std::size_t i = 0; i < lists.size(); ++i) {
        for (const Cluster& c : lists[i].clusters()) {
          ASSERT_TRUE(c.p_W.allFinite() && c.score >= 0.0 && c.score <= 1.0) << names[i];
        }
      }
      for (const Cluster& c : stream.clusters()) ASSERT_TRUE(c.p_W.allFinite() && c.score >= 0.0 && c.score <= 1.0);
    }
  }
  for (const std::string& n : names) {
    std::printf("%-9s %7ld candidates in %d frames of 96 x 72; worst frame %.2f ms (%s)\n", n.c_str(), candidates[n], kFrames,
                worst_ms[n], worst_kind[n].c_str());
  }
  std::printf("stream: %zu sites, %zu clusters, %zu compactions\n", stream.sites().size(), stream.clusters().size(),
              stream.compactions());
}

// The same kinds at the full 640 x 480 once each, through every detector and the paper's maps.
TEST(HostileDepth, FullSizeFramesThroughEveryDetector) {
  const DetectorRegistry& reg = detectors::registry();
  const auto world = sim::AnalyticWorld::named("mixed", 1);
  MittalDetector det;
  std::mt19937 rng(7);
  std::map<std::string, long> candidates;
  std::map<std::string, double> worst_ms;
  std::map<std::string, std::string> worst_kind;
  for (int k = 0; k < kKinds; ++k) {
    std::string kind;
    DetectorFrame f = hostileFrame(k, world, rng, &kind);
    cv::Mat big;
    cv::resize(f.depth_m, big, cv::Size(640, 480), 0, 0, cv::INTER_NEAREST);
    f.depth_m = big;
    f.camera = PinholeCamera::defaultCamera();
    const MittalResult r = det.detect(big, f.camera, f.T_W_C);
    for (const cv::Mat* m : {&r.maps->J, &r.maps->J_DE, &r.maps->J_FL, &r.maps->J_N, &r.maps->J_EC}) {
      EXPECT_TRUE(finiteIn01(*m)) << kind;
    }
    EXPECT_TRUE(cv::checkRange(r.maps->normals_W)) << kind;
    for (const std::string& name : reg.names()) {
      const auto detector = reg.create(name, {});
      const auto t0 = std::chrono::steady_clock::now();
      const DetectorOutput out = detector->process(f);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (ms > worst_ms[name]) {
        worst_ms[name] = ms;
        worst_kind[name] = kind;
      }
      for (const Candidate& c : out.candidates) {
        EXPECT_TRUE(c.score >= 0.0 && c.score <= 1.0 && c.p_W.allFinite()) << name << " on " << kind;
      }
      for (const NamedMap& m : out.maps) EXPECT_TRUE(finiteIn01(m.map)) << name << " map " << m.name << " on " << kind;
      candidates[name] += static_cast<long>(out.candidates.size());
    }
  }
  for (const auto& [name, n] : candidates) {
    std::printf("%-9s %5ld candidates in %d frames of 640 x 480; worst frame %.1f ms (%s)\n", name.c_str(), n, kKinds,
                worst_ms[name], worst_kind[name].c_str());
  }
}

}  // namespace
}  // namespace autoland
