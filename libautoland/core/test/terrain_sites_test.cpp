// Sites on the terrain map (core/terrain_sites.hpp) and the detector around them (core/map_detector.hpp): each state
// on the smallest world that shows it.
#include <autoland/base/rng.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/map_detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/core/terrain_sites.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace autoland {
namespace {

const PinholeCamera& kSitesCam = testing::kCam;

// The map of `world` after `looks` frames from a nadir camera at `height_m` over (x, y), with noise k.
TerrainMap sitesMapOf(const sim::AnalyticWorld& world, double x, double y, double height_m, double k = 0.0, int looks = 1) {
  TerrainMapParams p;
  p.cells = 200;  // 10 m
  TerrainMap map(p);
  map.recentre(x, y);
  const Eigen::Isometry3d T = cameraPoseFromMount({x, y, height_m}, 0.0, 0.0);
  SplitMix64 rng(3);
  for (int i = 0; i < looks; ++i) {
    cv::Mat d = world.render(kSitesCam, T).depth_m;
    if (k > 0.0) addDepthNoise(d, DepthNoise{k}, rng);
    map.fuse(d, kSitesCam, T, DepthNoise{k});
  }
  return map;
}

TerrainSite sitesJudged(const TerrainMap& map, double x, double y) {
  TerrainSiteFinder finder(TerrainSiteParams(), map.params().cell_m);
  return finder.judge(map, x, y, {x, y, 5.0});
}

sim::AnalyticWorld sitesGround() {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  return w;
}

TEST(TerrainSites, LevelGroundSeenExactlyIsResolvedSafe) {
  const TerrainMap map = sitesMapOf(sitesGround(), 0.0, 0.0, 4.0);
  const TerrainSite s = sitesJudged(map, 0.5, 0.5);
  EXPECT_EQ(s.state, SiteState::kResolvedSafe);
  EXPECT_NEAR(s.p_W.z(), 0.0, 1e-3);
  EXPECT_LT(s.slope_deg.hi, 1.0);
  EXPECT_LT(s.roughness_m.hi, 0.02);
  EXPECT_GE(s.coverage, 0.99);
}

TEST(TerrainSites, ASteepRampIsResolvedUnsafeAndAGentleOneSafe) {
  for (const auto& [deg, state] : {std::pair<double, SiteState>{25.0, SiteState::kResolvedUnsafe}, {8.0, SiteState::kResolvedSafe}}) {
    sim::AnalyticWorld w = sitesGround();
    w.addRamp(-3.0, -3.0, 6.0, 6.0, 0.0, deg * 3.14159265358979 / 180.0, SemanticClass::kHouses);
    const TerrainMap map = sitesMapOf(w, 0.0, 0.0, 8.0);
    const TerrainSite s = sitesJudged(map, 0.0, 0.0);
    EXPECT_EQ(s.state, state) << deg << " deg: slope " << s.slope_deg.value;
    EXPECT_NEAR(s.slope_deg.value, deg, 0.5);
  }
}

TEST(TerrainSites, AStepInTheFootprintAndAPoleBesideItAreResolvedUnsafe) {
  sim::AnalyticWorld step = sitesGround();
  step.addBox({0.0, -2.0, 0.0}, {2.0, 2.0, 0.2}, SemanticClass::kRocks);  // a 20 cm step through the site
  const TerrainSite on_step = sitesJudged(sitesMapOf(step, 0.0, 0.0, 4.0), 0.0, 0.0);
  EXPECT_EQ(on_step.state, SiteState::kResolvedUnsafe);
  EXPECT_GT(on_step.roughness_m.lo, 0.05);

  sim::AnalyticWorld pole = sitesGround();
  pole.addCylinder({0.5, 0.0, 0.0}, 0.1, 3.0, SemanticClass::kOther);  // in the ring of a site at the origin
  const TerrainSite by_pole = sitesJudged(sitesMapOf(pole, 0.0, 0.0, 6.0), 0.0, 0.0);
  EXPECT_EQ(by_pole.state, SiteState::kResolvedUnsafe);
  EXPECT_GT(by_pole.rise_m.lo, 0.5);
}

TEST(TerrainSites, DepthWithGrossErrorsShowsAHazardOnlyWhereASecondLookConfirmsIt) {
  sim::AnalyticWorld step = sitesGround();
  step.addBox({0.0, -2.0, 0.0}, {2.0, 2.0, 0.2}, SemanticClass::kRocks);
  const auto judgedWithOutliers = [](const TerrainMap& map) {
    TerrainSiteFinder finder(TerrainSiteParams(), map.params().cell_m);
    finder.setDepthOutliers(true);  // a stereo matcher's depth: one look's step may be a wrong match
    return finder.judge(map, 0.0, 0.0, {0.0, 0.0, 4.0});
  };
  const TerrainMap once = sitesMapOf(step, 0.0, 0.0, 4.0);
  EXPECT_EQ(judgedWithOutliers(once).state, SiteState::kUnresolved);
  EXPECT_EQ(sitesJudged(once, 0.0, 0.0).state, SiteState::kResolvedUnsafe);  // exact depth: one look shows it
  EXPECT_EQ(judgedWithOutliers(sitesMapOf(step, 0.0, 0.0, 4.0, 0.0, 2)).state, SiteState::kResolvedUnsafe);
}

TEST(TerrainSites, TheRigsNoiseFromAltitudeLeavesGroundUnresolvedAndLooksFromLowResolveIt) {
  const double k = 0.0052;  // the 12 cm rig with SGBM's 0.2 px: sigma_z 0.47 m at 9.5 m, 1.3 cm at 1.6 m
  const TerrainSite high = sitesJudged(sitesMapOf(sitesGround(), 0.0, 0.0, 9.5, k, 4), 0.3, 0.3);
  EXPECT_EQ(high.state, SiteState::kUnresolved);
  const TerrainSite low = sitesJudged(sitesMapOf(sitesGround(), 0.0, 0.0, 1.6, k, 10), 0.3, 0.3);
  EXPECT_EQ(low.state, SiteState::kResolvedSafe) << "roughness bound " << low.roughness_m.hi;
}

TEST(TerrainSites, UnresolvedSitesRankByTheirChanceOfBeingSafe) {
  // From altitude with the rig's noise nothing resolves; a 0.3 m block beside open ground is less likely safe.
  sim::AnalyticWorld w = sitesGround();
  w.addBox({1.0, -5.0, 0.0}, {5.0, 5.0, 0.3}, SemanticClass::kRocks);
  const TerrainMap map = sitesMapOf(w, 0.0, 0.0, 6.0, 0.0052, 4);
  const TerrainSite open = sitesJudged(map, -1.5, 0.5), edge = sitesJudged(map, 1.0, 0.5);
  EXPECT_EQ(open.state, SiteState::kUnresolved);
  EXPECT_GT(open.p_safe, 0.0);
  EXPECT_LT(open.p_safe, 1.0);
  EXPECT_LT(edge.p_safe, open.p_safe);
  TerrainSiteFinder finder(TerrainSiteParams(), map.params().cell_m);
  std::vector<TerrainSite> out;
  finder.find(map, {0.0, 0.0, 6.0}, out);
  ASSERT_GT(out.size(), 2u);
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (out[i - 1].state == SiteState::kUnresolved) {
      EXPECT_GE(out[i - 1].score * out[i - 1].p_safe, out[i].score * out[i].p_safe);
    }
  }
  // What the map resolves is certain.
  const TerrainSite exact = sitesJudged(sitesMapOf(w, 0.0, 0.0, 5.0), -1.5, 0.5);
  EXPECT_EQ(exact.state, SiteState::kResolvedSafe);
  EXPECT_EQ(exact.p_safe, 1.0);
}

TEST(TerrainSites, AnUnseenFootprintIsNoSite) {
  TerrainMap map;  // nothing fused
  const TerrainSite s = sitesJudged(map, 0.0, 0.0);
  EXPECT_EQ(s.state, SiteState::kUnresolved);
  EXPECT_EQ(s.coverage, 0.0);
  std::vector<TerrainSite> out;
  TerrainSiteFinder finder(TerrainSiteParams(), map.params().cell_m);
  TerrainSiteCounts counts;
  finder.find(map, Eigen::Vector3d::Zero(), out, &counts);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(counts.footprints, 0);
}

TEST(TerrainSites, FindRanksResolvedSafeFirstAndKeepsSitesApart) {
  sim::AnalyticWorld w = sitesGround();
  w.addBox({1.0, -5.0, 0.0}, {5.0, 5.0, 0.3}, SemanticClass::kRocks);
  const TerrainMap map = sitesMapOf(w, 0.0, 0.0, 5.0);
  TerrainSiteFinder finder(TerrainSiteParams(), map.params().cell_m);
  std::vector<TerrainSite> out, unsafe;
  TerrainSiteCounts counts;
  finder.find(map, {0.0, 0.0, 5.0}, out, &counts, &unsafe);
  ASSERT_FALSE(out.empty());
  EXPECT_FALSE(unsafe.empty());  // along the box's edge
  EXPECT_EQ(out.front().state, SiteState::kResolvedSafe);
  for (std::size_t i = 1; i < out.size(); ++i) {
    EXPECT_FALSE(out[i - 1].state == SiteState::kUnresolved && out[i].state == SiteState::kResolvedSafe);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((out[i].p_W - out[j].p_W).head<2>().norm(), 0.31 - 1e-9);
  }
  for (const TerrainSite& s : unsafe) EXPECT_EQ(s.state, SiteState::kResolvedUnsafe);
  EXPECT_EQ(counts.resolved_safe + counts.unresolved + counts.resolved_unsafe, counts.footprints);
}

TEST(TerrainSites, BadParametersAreRefusedWithTheirName) {
  TerrainSiteParams p;
  p.c1 = 0.5;  // the weights no longer sum to 1
  EXPECT_THROW(TerrainSiteFinder(p, 0.05), std::invalid_argument);
  TerrainSiteParams q;
  q.radius_m = -1.0;
  try {
    TerrainSiteFinder f(q, 0.05);
    FAIL() << "a negative radius was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("site_radius_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TerrainSiteFinder(TerrainSiteParams(), 0.0), std::invalid_argument);
}

TEST(MapDetector, CandidatesCarryTheirStateAndAJumpResetsTheMap) {
  DetectorConfig cfg;
  cfg.overrides["map_cells"] = 200;
  const auto det = makeMapDetector(cfg);
  EXPECT_TRUE(det->keepsSequenceState());
  DetectorFrame f;
  f.camera = kSitesCam;
  f.T_W_C = cameraPoseFromMount({0.0, 0.0, 4.0}, 0.0, 0.0);
  f.depth_m = sitesGround().render(kSitesCam, f.T_W_C).depth_m;
  const DetectorOutput out = det->process(f);
  ASSERT_FALSE(out.candidates.empty());
  EXPECT_EQ(out.candidates.front().state, SiteState::kResolvedSafe);
  EXPECT_GE(out.candidates.front().score, det->minSafeScore());
  const auto resets = [&] {
    double n = -1.0;
    for (const auto& [name, value] : det->params()) {
      if (name == "map_resets") n = value;
    }
    return n;
  };
  // A jump with a bad frame is refused before the map or its jump count change.
  DetectorFrame broken = f;
  broken.T_W_C = cameraPoseFromMount({50.0, 0.0, 4.0}, 0.0, 0.0);
  broken.depth_sigma_m = cv::Mat(3, 3, CV_32FC1, cv::Scalar(0.01f));  // not the depth's size
  EXPECT_THROW(det->process(broken), std::invalid_argument);
  EXPECT_EQ(resets(), 0.0);
  EXPECT_EQ(det->process(f).candidates.front().state, SiteState::kResolvedSafe);  // and it goes on fusing
  f.T_W_C = cameraPoseFromMount({50.0, 0.0, 4.0}, 0.0, 0.0);  // a relocalisation far away
  det->process(f);
  EXPECT_EQ(resets(), 1.0);
  DetectorConfig bad;
  bad.overrides["map_cell_m"] = 100.0;
  EXPECT_THROW(makeMapDetector(bad), std::invalid_argument);
}

}  // namespace
}  // namespace autoland
