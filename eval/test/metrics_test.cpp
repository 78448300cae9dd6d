// The metrics on hand-made inputs against hand-computed values, and the regression check on a golden list
// and perturbed copies of it.
#include <autoland/core/classes.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/eval/regress.hpp>
#include <autoland/base/files.hpp>
#include <autoland/base/rng.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <unistd.h>

namespace autoland::eval {
namespace {

// A 4 x 3 map of 1 m cells with cell (0, 0) centred at the origin; heights 2 m; landable where marked.
LandabilityMap handMap() {
  LandabilityMap m;
  m.x0 = 0;
  m.y0 = 0;
  m.cell = 1.0;
  m.height = cv::Mat(3, 4, CV_32FC1, cv::Scalar(2.0f));
  m.height.at<float>(2, 3) = std::numeric_limits<float>::quiet_NaN();
  m.semantic = cv::Mat(3, 4, CV_8UC1, cv::Scalar(static_cast<int>(SemanticClass::kRoads)));
  m.semantic.at<unsigned char>(0, 1) = static_cast<unsigned char>(SemanticClass::kRocks);
  m.semantic.at<unsigned char>(1, 1) = static_cast<unsigned char>(SemanticClass::kHouses);
  m.landable = cv::Mat::zeros(3, 4, CV_8UC1);
  m.landable.at<unsigned char>(0, 0) = 255;
  m.landable.at<unsigned char>(0, 1) = 255;
  m.mission = cv::Mat::zeros(3, 4, CV_8UC1);
  m.mission.at<unsigned char>(0, 1) = 255;
  return m;
}

TEST(JudgeSite, HandMadeMap) {
  const LandabilityMap m = handMap();
  const SiteTruth a = judgeSite(m, {0.2, -0.3, 2.05});
  EXPECT_TRUE(a.safe);
  EXPECT_FALSE(a.debris);
  EXPECT_NEAR(a.z_error_m, 0.05, 1e-9);
  const SiteTruth b = judgeSite(m, {1.0, 0.0, 2.0});  // landable Rocks
  EXPECT_TRUE(b.safe);
  EXPECT_TRUE(b.debris);
  const SiteTruth c = judgeSite(m, {1.0, 1.0, 2.0});  // Houses, not landable
  EXPECT_FALSE(c.safe);
  EXPECT_TRUE(c.debris);
  EXPECT_TRUE(c.on_surface);
  const SiteTruth d = judgeSite(m, {0.0, 0.0, 2.5});  // landable cell, but 0.5 m off its surface
  EXPECT_FALSE(d.safe);
  EXPECT_FALSE(d.on_surface);
  EXPECT_NEAR(d.z_error_m, 0.5, 1e-9);
  EXPECT_TRUE(judgeSite(m, {0.0, 0.0, 2.5}, 0.6).safe);  // the tolerance decides
  EXPECT_FALSE(judgeSite(m, {3.0, 2.0, 2.0}).on_surface);  // no surface in that cell
  EXPECT_TRUE(std::isnan(judgeSite(m, {3.0, 2.0, 2.0}).z_error_m));
  EXPECT_FALSE(judgeSite(m, {9.0, 0.0, 2.0}).safe);  // off the map
  EXPECT_FALSE(judgeSite(m, {NAN, 0.0, 2.0}).safe);
  // The border the truth did not judge counts as off the map.
  LandabilityMap bordered = handMap();
  bordered.border = 1;
  EXPECT_FALSE(judgeSite(bordered, {0.0, 0.0, 2.0}).on_surface);
  EXPECT_TRUE(std::isnan(judgeSite(bordered, {0.0, 0.0, 2.0}).z_error_m));
  EXPECT_TRUE(judgeSite(bordered, {1.0, 1.0, 2.0}).on_surface);
}

TEST(Wilson, IntervalsOfKnownShares) {
  // 95 %: z = 1.95996. 10 of 10: [0.7225, 1]; 0 of 10: [0, 0.2775]; 50 of 100: [0.4038, 0.5962].
  const Interval all = wilsonInterval(10, 10);
  EXPECT_DOUBLE_EQ(all.value, 1.0);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_NEAR(wilsonInterval(0, 10).hi, 0.2775, 1e-4);
  const Interval half = wilsonInterval(50, 100);
  EXPECT_NEAR(half.lo, 0.4038, 1e-4);
  EXPECT_NEAR(half.hi, 0.5962, 1e-4);
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).value));
  EXPECT_THROW(wilsonInterval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(1, 2, 1.0), std::invalid_argument);
}

TEST(TopK, SharesOfTheFirstK) {
  const std::vector<bool> s = {true, false, true, true, false, false};
  EXPECT_DOUBLE_EQ(topKRate(s, 1), 1.0);
  EXPECT_DOUBLE_EQ(topKRate(s, 5), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(topKRate(s, 10), 3.0 / 6.0);  // fewer than k: share of all
  EXPECT_DOUBLE_EQ(topKRate({false, true}, 1), 0.0);
  EXPECT_TRUE(std::isnan(topKRate({}, 1)));
  EXPECT_THROW(topKRate(s, 0), std::invalid_argument);
}

TEST(PrecisionRecall, FourPixels) {
  // Scores 0.95 (landable), 0.85 (not), 0.75 (landable), 0.15 (not); one invalid pixel ignored.
  cv::Mat score = (cv::Mat_<float>(1, 5) << 0.95f, 0.85f, 0.75f, 0.15f, 0.99f);
  cv::Mat truth = (cv::Mat_<unsigned char>(1, 5) << 255, 0, 255, 0, 0);
  cv::Mat valid = (cv::Mat_<unsigned char>(1, 5) << 255, 255, 255, 255, 0);
  ScoreHistogram h;
  h.add(score, truth, valid);
  EXPECT_EQ(h.positives(), 2u);
  EXPECT_EQ(h.total(), 4u);
  const auto pr = prCurve(h);
  ASSERT_EQ(pr.size(), 4u);
  EXPECT_DOUBLE_EQ(pr[0].precision, 1.0);
  EXPECT_DOUBLE_EQ(pr[0].recall, 0.5);
  EXPECT_NEAR(pr[0].threshold, 0.95, 1e-12);
  EXPECT_DOUBLE_EQ(pr[1].precision, 0.5);
  EXPECT_DOUBLE_EQ(pr[2].precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(pr[2].recall, 1.0);
  EXPECT_DOUBLE_EQ(pr[3].precision, 0.5);
  // AP = 0.5 x 1 + 0 x 0.5 + 0.5 x 2/3 + 0 x 0.5
  EXPECT_NEAR(averagePrecision(h), 0.5 + 1.0 / 3.0, 1e-12);
  // A perfect ranking has AP 1; no positives has none.
  ScoreHistogram perfect;
  perfect.add((cv::Mat_<float>(1, 3) << 0.9f, 0.8f, 0.1f), (cv::Mat_<unsigned char>(1, 3) << 255, 255, 0));
  EXPECT_DOUBLE_EQ(averagePrecision(perfect), 1.0);
  ScoreHistogram none;
  none.add((cv::Mat_<float>(1, 2) << 0.9f, 0.1f), cv::Mat::zeros(1, 2, CV_8UC1));
  EXPECT_TRUE(std::isnan(averagePrecision(none)));
  EXPECT_THROW(h.add(score, cv::Mat::zeros(2, 2, CV_8UC1)), std::invalid_argument);
  // Scores outside [0, 1], infinite ones included, are clamped into the end bins.
  ScoreHistogram wild;
  const float inf = std::numeric_limits<float>::infinity();
  wild.add((cv::Mat_<float>(1, 4) << inf, 1e30f, -inf, -5.0f), (cv::Mat_<unsigned char>(1, 4) << 255, 255, 0, 0));
  EXPECT_EQ(wild.positive[ScoreHistogram::kBins - 1], 2u);
  EXPECT_EQ(wild.negative[0], 2u);
  EXPECT_DOUBLE_EQ(averagePrecision(wild), 1.0);
}

TEST(Quantile, Interpolates) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(quantile({1, NAN, 3}, 0.5), 2.0);
  EXPECT_TRUE(std::isnan(quantile({NAN}, 0.5)));
}

TEST(Bootstrap, MeanAndInterval) {
  const Interval same = bootstrapMean({0.5, 0.5, 0.5, NAN}, 200, 7);
  EXPECT_DOUBLE_EQ(same.value, 0.5);
  EXPECT_DOUBLE_EQ(same.lo, 0.5);
  EXPECT_DOUBLE_EQ(same.hi, 0.5);
  EXPECT_EQ(same.n, 3);
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i % 4 == 0 ? 1.0 : 0.0);  // mean 0.25
  const Interval a = bootstrapMean(v, 2000, 3), b = bootstrapMean(v, 2000, 3);
  EXPECT_DOUBLE_EQ(a.value, 0.25);
  EXPECT_LT(a.lo, 0.25);
  EXPECT_GT(a.hi, 0.25);
  // The normal approximation's 95 % half-width is 1.96 sqrt(0.25 0.75 / 100) = 0.085.
  EXPECT_NEAR(a.hi - a.lo, 2 * 0.085, 0.03);
  EXPECT_EQ(a.lo, b.lo);  // seeded
  EXPECT_EQ(bootstrapMean({NAN}, 10).n, 0);
  EXPECT_THROW(bootstrapMean(v, 0), std::invalid_argument);
}

// The AP interval summed by multiplicities equals the resampling written out draw by draw (the same
// stream of indices, the same histograms, the same quantiles), bit for bit.
TEST(Bootstrap, ApByMultiplicitiesIsTheDrawByDrawResampling) {
  SplitMix64 gen(5);
  for (const std::size_t n : {1u, 2u, 37u, 300u}) {
    std::vector<ScoreHistogram> frames(n);
    for (auto& h : frames) {
      for (int b = 0; b < ScoreHistogram::kBins; ++b) {
        h.positive[b] = gen.next() % 4 == 0 ? gen.next() % 5000 : 0;  // frames without landable pixels too
        h.negative[b] = gen.next() % 5000;
      }
    }
    const int resamples = 203;  // not a multiple of the group
    const std::uint64_t seed = 11;
    SplitMix64 rng(seed);
    std::vector<double> stats;
    std::vector<std::size_t> idx(n);
    for (int r = 0; r < resamples; ++r) {
      for (auto& i : idx) i = static_cast<std::size_t>(rng.next() % n);
      ScoreHistogram sum;
      for (auto i : idx) sum += frames[i];
      stats.push_back(averagePrecision(sum));
    }
    const Interval got = bootstrapAp(frames, resamples, seed, 0.9);
    EXPECT_EQ(got.lo, quantile(stats, 0.05)) << n;
    EXPECT_EQ(got.hi, quantile(stats, 0.95)) << n;
    ScoreHistogram all;
    for (const auto& h : frames) all += h;
    EXPECT_EQ(got.value, averagePrecision(all));
    EXPECT_EQ(got.n, static_cast<int>(n));
  }
}

TEST(Summarize, HandMadeFrames) {
  std::vector<FrameMetrics> frames;
  const auto add = [&](const std::string& m, double tilt, double top1, double ms) {
    FrameMetrics f;
    f.method = m;
    f.tilt_deg = tilt;
    f.height_m = 15;
    f.preset = "p";
    f.candidates = 10;
    f.top1 = top1;
    f.top5 = top1;
    f.top10 = top1;
    f.ms = ms;
    f.stage_ms = {{"a", ms / 2}, {"b", ms / 2}};
    frames.push_back(f);
  };
  add("x", 0, 1, 10);
  add("x", 0, 1, 20);
  add("x", 30, 0, 30);
  add("x", 30, 1, 40);
  add("y", 0, 0, 5);
  add("y", 0, NAN, 5);  // a frame without a site: counted, not rated
  frames.back().candidates = 0;
  SequenceMetrics q;
  q.method = "x";
  q.top1 = 1;
  const auto s = summarize({"x", "y"}, frames, {q}, 100, 1, 0.95);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].frames, 4);
  EXPECT_DOUBLE_EQ(s[0].top1.value, 0.75);
  EXPECT_DOUBLE_EQ(s[0].by_tilt.at(0).value, 1.0);
  EXPECT_DOUBLE_EQ(s[0].by_tilt.at(30).value, 0.5);
  EXPECT_EQ(s[0].by_tilt.at(30).n, 2);
  EXPECT_DOUBLE_EQ(s[0].ms_median, 25.0);
  ASSERT_EQ(s[0].stages.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].stages[0].second.first, 12.5);
  EXPECT_DOUBLE_EQ(s[0].seq_top1.value, 1.0);
  EXPECT_DOUBLE_EQ(s[1].top1.value, 0.0);
  EXPECT_EQ(s[1].frames, 2);
  EXPECT_EQ(s[1].frames_without_sites, 1);
  EXPECT_EQ(s[1].top1.n, 1);
  EXPECT_EQ(s[0].frames_without_sites, 0);
  EXPECT_EQ(s[1].seq_top1.n, 0);
  EXPECT_TRUE(std::isnan(s[1].ap.value));
}

SiteSet goldenSet() {
  SiteSet s;
  s.method = "mittal";
  s.scene = "test";
  s.threshold = 0.72;
  s.sites = {{{1, 2, 3}, 0.95, 10}, {{5, 5, 0}, 0.90, 4}, {{-3, 0, 1}, 0.80, 2}, {{8, 8, 0}, 0.73, 1}};
  return s;
}

TEST(Regress, PassesOnGoldenAndNamesEachChange) {
  const RegressTolerance tol;
  const SiteSet g = goldenSet();
  EXPECT_TRUE(compareSites({g}, {g}, tol).pass());

  SiteSet small = g;  // within tolerance
  small.sites[0].p_W.x() += 0.05;
  small.sites[1].score += 0.01;
  EXPECT_TRUE(compareSites({g}, {small}, tol).pass());

  SiteSet moved = g;
  moved.sites[0].p_W.x() += 0.3;
  auto r = compareSites({g}, {moved}, tol);
  EXPECT_EQ(r.differences, 1);
  ASSERT_GE(r.lines.size(), 2u);
  EXPECT_NE(r.lines[1].find("moved       #1 (1.000, 2.000, 3.000) -> (1.300, 2.000, 3.000): 0.300 m"), std::string::npos)
      << r.lines[1];

  SiteSet rescored = g;
  rescored.sites[2].score = 0.75;
  r = compareSites({g}, {rescored}, tol);
  EXPECT_EQ(r.differences, 1);
  EXPECT_NE(r.lines[1].find("rescored    #3 at (-3.000, 0.000, 1.000): 0.800 -> 0.750 (-0.050"), std::string::npos)
      << r.lines[1];

  SiteSet gone = g;
  gone.sites.erase(gone.sites.begin() + 1);
  r = compareSites({g}, {gone}, tol);
  EXPECT_EQ(r.differences, 1);
  EXPECT_NE(r.lines[1].find("disappeared #2 at (5.000, 5.000, 0.000) score 0.900"), std::string::npos) << r.lines[1];

  SiteSet extra = g;
  extra.sites.push_back({{20, 0, 0}, 0.85, 3});
  r = compareSites({g}, {extra}, tol);
  EXPECT_EQ(r.differences, 1);
  EXPECT_NE(r.lines.back().find("appeared    at (20.000, 0.000, 0.000) score 0.850"), std::string::npos);

  // A site within the score tolerance of the threshold may come and go: a note, not a difference.
  SiteSet marginal = g;
  marginal.sites.pop_back();
  r = compareSites({g}, {marginal}, tol);
  EXPECT_TRUE(r.pass());
  EXPECT_NE(r.lines.back().find("note"), std::string::npos);

  // Sets must pair up by method and scene, once each.
  SiteSet other = g;
  other.scene = "elsewhere";
  r = compareSites({g}, {other}, tol);
  EXPECT_EQ(r.differences, 2);
  EXPECT_THROW(compareSites({g}, {g, moved}, tol), std::invalid_argument);
  EXPECT_THROW(compareSites({g, g}, {g}, tol), std::invalid_argument);
}

TEST(Regress, GoldenFileRoundTripAndBadFiles) {
  const auto dir = std::filesystem::temp_directory_path() / ("autoland_regress_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Golden g;
  g.tolerance.position_m = 0.07;
  g.sets = {goldenSet()};
  g.sets[0].sites[0].p_W = {14.430213, 0.27240004, -3.0};
  g.sets[0].sites[0].score = 0.828160004;
  writeGolden(g, dir / "golden.json");
  const std::string text = readTextFile(dir / "golden.json");
  // Rounded to what the tolerances can see, and printed short.
  EXPECT_NE(text.find("14.4302,"), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("0.2724,"), std::string::npos);
  EXPECT_NE(text.find("0.82816,"), std::string::npos);
  g.sets[0].sites[0] = goldenSet().sites[0];
  writeGolden(g, dir / "golden.json");
  const Golden back = readGolden(dir / "golden.json");
  EXPECT_DOUBLE_EQ(back.tolerance.position_m, 0.07);
  ASSERT_EQ(back.sets.size(), 1u);
  EXPECT_EQ(back.sets[0].sites.size(), 4u);
  EXPECT_DOUBLE_EQ(back.sets[0].threshold, 0.72);
  EXPECT_TRUE(compareSites(back.sets, {goldenSet()}, back.tolerance).pass());
  writeFileAtomic(dir / "bad.json", std::string("{\"format\": \"autoland-golden-sites\", \"version\": 1"));
  EXPECT_THROW(readGolden(dir / "bad.json"), IoError);
  writeFileAtomic(dir / "v2.json", std::string("{\"format\": \"autoland-golden-sites\", \"version\": 2}"));
  try {
    readGolden(dir / "v2.json");
    FAIL() << "version 2 accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("version 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readSitesJson(dir / "missing.json"), IoError);
  writeFileAtomic(dir / "neg.json", std::string("{\"format\": \"autoland-golden-sites\", \"version\": 1, \"tolerance\": "
                                                    "{\"position_m\": 0.1, \"score\": 0.02, \"match_m\": -1}, \"sets\": []}"));
  EXPECT_THROW(readGolden(dir / "neg.json"), IoError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autoland::eval
