#include "landing.hpp"

#include "flight.hpp"
#include "small_world.hpp"

#include <autoland/core/pose.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace autoland::mission {
namespace {

using ojson = nlohmann::ordered_json;

// A cluster of the given sites, its centroid their mean.
Cluster clusterOf(const std::vector<Site>& sites, const std::vector<std::size_t>& members) {
  Cluster c;
  c.members = members;
  for (std::size_t m : members) c.p_W += sites[m].p_W / static_cast<double>(members.size());
  return c;
}

// Seven clusters of three sites each, 10 m apart along x, best first; the second holds two sites only.
struct Clusters {
  std::vector<Site> sites;
  io::SitesDocument doc;
};
Clusters sevenClusters() {
  Clusters c;
  for (int k = 0; k < 7; ++k) {
    std::vector<std::size_t> members;
    for (int i = 0; i < (k == 1 ? 2 : 3); ++i) {
      Site s;
      s.p_W = Eigen::Vector3d(10.0 * k + 0.3 * i, 0.2 * i, 1.0);
      members.push_back(c.sites.size());
      c.sites.push_back(s);
    }
    c.doc.clusters.push_back(clusterOf(c.sites, members));
  }
  c.doc.low_battery = c.doc.clusters[3];
  c.doc.lost_link = c.doc.clusters[5];
  return c;
}

TEST(MissionClusterTarget, IsTheMemberSiteNearestTheCentroid) {
  std::vector<Site> sites(3);
  sites[0].p_W = {0, 0, 0};
  sites[1].p_W = {1, 0, 0};
  sites[2].p_W = {3, 0, 0};
  const Cluster c = clusterOf(sites, {0, 1, 2});  // centroid (4/3, 0, 0), on no site
  EXPECT_EQ(clusterTarget(c, sites), Eigen::Vector3d(1, 0, 0));
}

// Planned: the clusters best first, those with fewer than min_cluster_sites sites left out (how many are tried is
// landFlight's: kMaxFlownTries, kMaxTries); the situations' own choices are not tried.
TEST(MissionLandingOrder, PlannedTriesTheClustersBestFirstWithEnoughSites) {
  const Clusters c = sevenClusters();
  const std::vector<LandingTarget> order = landingOrder(c.doc, c.sites, "planned", 3);
  ASSERT_EQ(order.size(), 6u);
  const int ranks[6] = {1, 3, 4, 5, 6, 7};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(order[i].why, "cluster ranked " + std::to_string(ranks[i]) + " (3 sites)");
    EXPECT_EQ(order[i].site_W, clusterTarget(c.doc.clusters[ranks[i] - 1], c.sites));
  }
  const std::vector<LandingTarget> all = landingOrder(c.doc, c.sites, "planned", 2);
  ASSERT_EQ(all.size(), 7u);
  EXPECT_EQ(all[1].why, "cluster ranked 2 (2 sites)");
  EXPECT_TRUE(landingOrder(c.doc, c.sites, "planned", 4).empty());
}

// Low battery and lost link try their own choice first, then fall back to the clusters best first; a choice with
// too few sites, or none (no cluster safe enough for the lost link), is left out.
TEST(MissionLandingOrder, TheSituationsChoiceComesFirstThenTheClusters) {
  Clusters c = sevenClusters();
  std::vector<LandingTarget> order = landingOrder(c.doc, c.sites, "low-battery", 3);
  ASSERT_EQ(order.size(), 7u);
  EXPECT_EQ(order[0].why, "low-battery choice (best cluster, emergency preset)");
  EXPECT_EQ(order[0].site_W, clusterTarget(c.doc.clusters[3], c.sites));
  EXPECT_EQ(order[1].why, "cluster ranked 1 (3 sites)");
  EXPECT_EQ(order[4].why, "cluster ranked 5 (3 sites)");
  order = landingOrder(c.doc, c.sites, "lost-link", 3);
  EXPECT_EQ(order[0].why, "lost-link choice (safe cluster closest to the remote station)");
  EXPECT_EQ(order[0].site_W, clusterTarget(c.doc.clusters[5], c.sites));
  EXPECT_EQ(order[1].why, "cluster ranked 1 (3 sites)");
  c.doc.lost_link.reset();
  EXPECT_EQ(landingOrder(c.doc, c.sites, "lost-link", 3)[0].why, "cluster ranked 1 (3 sites)");
  c.doc.low_battery = c.doc.clusters[1];  // two sites
  EXPECT_EQ(landingOrder(c.doc, c.sites, "low-battery", 3)[0].why, "cluster ranked 1 (3 sites)");
  EXPECT_TRUE(landingOrder(io::SitesDocument(), {}, "low-battery", 1).empty());
}

// From the look point h above the site, the camera on the mount sees the site on its optical axis.
TEST(MissionLookPoint, TheTiltedCameraSeesTheSiteOnItsAxis) {
  const Eigen::Vector3d site(3, -2, 1.5);
  for (const double tilt_deg : {0.0, 30.0, 45.0}) {
    for (const double yaw : {0.0, 1.0, -2.5}) {
      const Eigen::Vector3d p = lookPoint(site, 4.0, yaw, degToRad(tilt_deg));
      EXPECT_NEAR(p.z() - site.z(), 4.0, 1e-12);
      const Eigen::Vector3d site_C = cameraPoseFromMount(p, degToRad(tilt_deg), yaw).inverse() * site;
      EXPECT_NEAR(site_C.x(), 0.0, 1e-9) << tilt_deg << " " << yaw;
      EXPECT_NEAR(site_C.y(), 0.0, 1e-9) << tilt_deg << " " << yaw;
      EXPECT_NEAR(site_C.z(), 4.0 / std::cos(degToRad(tilt_deg)), 1e-9) << tilt_deg << " " << yaw;
    }
  }
}

// The confirmation views: a 10 m x 10 m roof 6 m high on flat ground, seen from the look point 3 m above a site with
// the mission's 30-degree mount, in exact depth.
const Eigen::Vector3d kRoof(0, 0, 6), kRoofEdge(4.9, 0, 6);

sim::AnalyticWorld roofWorld() {
  sim::AnalyticWorld w;
  w.addGround(0.0, SemanticClass::kTerrain);
  w.addBox({-5, -5, 0}, {5, 5, 6}, SemanticClass::kHouses);
  return w;
}

SiteView viewOf(const Eigen::Vector3d& site, std::vector<Candidate> candidates = {}, double h = 3.0) {
  static const sim::AnalyticWorld world = roofWorld();
  const double tilt = degToRad(30.0);
  SiteView v;
  v.from_W = lookPoint(site, h, 0.0, tilt);
  v.frame = autoland::testing::analyticFrame(world, cameraPoseFromMount(v.from_W, tilt, 0.0));
  v.img.depth_m = v.frame.depth_m;
  v.out.candidates = std::move(candidates);
  return v;
}

Candidate candidateAt(const Eigen::Vector3d& p, bool resolved, double sigma_height_m = 0.0) {
  Candidate c;
  c.p_W = p;
  c.resolved = resolved;
  c.sigma_height_m = sigma_height_m;
  return c;
}

ConfirmRule lastStage() { return ConfirmRule(); }
ConfirmRule descending() {
  ConfirmRule r;
  r.radius_m = 2.0;
  r.need_resolved = false;
  return r;
}

TEST(MissionConfirm, AFlatRoofWithoutACandidateIsConfirmedByItsFootprint) {
  ojson rec;
  const Look look = confirmOnView(viewOf(kRoof), kRoof, lastStage(), DepthNoise{}, rec);
  ASSERT_TRUE(look.site);
  EXPECT_TRUE(look.confirmed);
  EXPECT_NEAR((*look.site - kRoof).norm(), 0.0, 0.02);
  EXPECT_EQ(rec["confirmed_by"], "footprint");
  EXPECT_EQ(rec["outcome"], "confirmed");
  EXPECT_EQ(rec["footprint_plane"]["flat"], true);
  EXPECT_EQ(rec["depth_valid_share_at_site"], 1.0);
  EXPECT_NEAR(rec["height_m"].get<double>(), 3.0, 1e-9);
  // Without the footprint check only a candidate confirms.
  ConfirmRule no_check = lastStage();
  no_check.footprint_check = false;
  ojson rec2;
  EXPECT_FALSE(confirmOnView(viewOf(kRoof), kRoof, no_check, DepthNoise{}, rec2).site);
  EXPECT_EQ(rec2["outcome"], "not confirmed");
  EXPECT_TRUE(rec2["confirmed_by"].is_null());
}

TEST(MissionConfirm, TheRoofsEdgeIsNeitherConfirmedNorFollowed) {
  for (const ConfirmRule& rule : {lastStage(), descending()}) {
    ojson rec;
    const Look look = confirmOnView(viewOf(kRoofEdge), kRoofEdge, rule, DepthNoise{}, rec);
    EXPECT_FALSE(look.site);
    EXPECT_FALSE(look.confirmed);
    EXPECT_EQ(rec["footprint_plane"]["flat"], false);
    EXPECT_EQ(rec["outcome"], "not confirmed");
  }
}

// At the last stage only a resolved candidate within the radius (and 0.5 m in height) counts: the best of them
// confirms itself; the others leave the decision to the footprint.
TEST(MissionConfirm, AtTheLastStageTheBestResolvedCandidateNearTheSiteConfirmsIt) {
  const Eigen::Vector3d resolved_near(0.3, 0.1, 6.05);
  ojson rec;
  Look look = confirmOnView(viewOf(kRoof, {candidateAt({0.1, 0, 6}, false), candidateAt(resolved_near, true),
                                           candidateAt({0.2, 0, 6}, true)}),
                            kRoof, lastStage(), DepthNoise{}, rec);
  ASSERT_TRUE(look.site);
  EXPECT_TRUE(look.confirmed);
  EXPECT_EQ(*look.site, resolved_near);
  EXPECT_EQ(rec["confirmed_by"], "detector");
  EXPECT_EQ(rec["candidates"], 3);
  EXPECT_EQ(rec["resolved"], 2);
  EXPECT_EQ(rec["near_site"], 2);
  // Too far in x-y or in z: no candidate near; the edge's footprint is not flat.
  const std::vector<Candidate> off = {candidateAt(kRoofEdge + Eigen::Vector3d(-0.6, 0, 0), true),
                                      candidateAt(kRoofEdge + Eigen::Vector3d(0, 0, 0.8), true)};
  rec = ojson();
  look = confirmOnView(viewOf(kRoofEdge, off), kRoofEdge, lastStage(), DepthNoise{}, rec);
  EXPECT_FALSE(look.site);
  EXPECT_EQ(rec["near_site"], 0);
  // On the flat roof the same candidates leave it to the footprint: the site itself.
  rec = ojson();
  const std::vector<Candidate> off_roof = {candidateAt({0.6, 0, 6}, true), candidateAt({0, 0, 6.8}, true)};
  look = confirmOnView(viewOf(kRoof, off_roof), kRoof, lastStage(), DepthNoise{}, rec);
  ASSERT_TRUE(look.site);
  EXPECT_EQ(rec["confirmed_by"], "footprint");
  EXPECT_NEAR((*look.site - kRoof).norm(), 0.0, 0.02);
}

// A terrain map's resolved-safe site near the target confirms as the map's; the footprint check beside it is recorded
// as the second opinion.
TEST(MissionConfirm, ATerrainMapsResolvedSafeSiteConfirmsAsTheMapsWithTheFootprintsOpinionBeside) {
  Candidate c = candidateAt({0.1, 0.1, 6.0}, true);
  c.state = SiteState::kResolvedSafe;
  ojson rec;
  const Look look = confirmOnView(viewOf(kRoof, {c}), kRoof, lastStage(), DepthNoise{}, rec);
  ASSERT_TRUE(look.site);
  EXPECT_TRUE(look.confirmed);
  EXPECT_EQ(rec["confirmed_by"], "map");
  EXPECT_EQ(rec["second_opinion_flat"], true);  // the roof is flat
}

// While descending the best candidate within 2 m (in z 1 m plus 2 sigma), resolved or not, is followed: the descent
// goes on over it.
TEST(MissionConfirm, WhileDescendingTheBestCandidateNearIsFollowed) {
  const Eigen::Vector3d unresolved(1.5, 0.5, 6.0 + 1.3);
  ojson rec;
  const Look look = confirmOnView(viewOf(kRoofEdge, {candidateAt({4.0, 3.0, 6.0}, true), candidateAt(unresolved, false, 0.2)}),
                                  kRoofEdge, descending(), DepthNoise{}, rec);
  EXPECT_FALSE(look.site);  // both more than 2 m from the edge's site, whose footprint is not flat
  rec = ojson();
  const Look follow = confirmOnView(viewOf(kRoof, {candidateAt(unresolved, false, 0.2)}), kRoof, descending(), DepthNoise{}, rec);
  ASSERT_TRUE(follow.site);
  EXPECT_FALSE(follow.confirmed);
  EXPECT_EQ(*follow.site, unresolved);
  EXPECT_EQ(rec["outcome"], "followed");
  EXPECT_TRUE(rec["confirmed_by"].is_null());
}

// Depth too noisy to resolve the footprint at this range: its flat plane is followed down while descending, and
// confirms nothing at the last stage.
TEST(MissionConfirm, AnUnresolvedFlatFootprintIsFollowedButConfirmsNothing) {
  const DepthNoise noisy{0.05};  // 0.6 m at the site's 3.5 m
  ojson rec;
  const Look look = confirmOnView(viewOf(kRoof), kRoof, descending(), noisy, rec);
  ASSERT_TRUE(look.site);
  EXPECT_FALSE(look.confirmed);
  EXPECT_EQ(rec["followed"], "footprint");
  EXPECT_EQ(rec["outcome"], "followed");
  EXPECT_EQ(rec["footprint_plane"]["resolved"], false);
  rec = ojson();
  EXPECT_FALSE(confirmOnView(viewOf(kRoof), kRoof, lastStage(), noisy, rec).site);
  EXPECT_EQ(rec["outcome"], "not confirmed");
}

// A flight over the small world whose landing confirms no target (a confirmation radius of a millimetre and no
// footprint check): it tries the clusters best first, at most five, each descended over and looked at or found
// unreachable, and says why it did not land. The descents cost time, path and energy.
TEST(MissionLandingFlight, FallsBackThroughTheTargetsInOrderAndSaysWhyItDidNotLand) {
  MissionJob job;
  job.strategy = "lawnmower";
  job.duration_s = 8.0;
  job.altitude_m = 8.0;
  job.start_W = Eigen::Vector3d(-6, -8, 8);
  job.mesh = false;
  job.min_cluster_sites = 1;
  job.confirm_radius_m = 1e-3;
  job.footprint_check = false;
  const World w = smallWorld(job);
  const std::filesystem::path dir = missionScratch("fallback");
  Flight flight(w, job, "lawnmower", dir);
  const FlownStrategy flown = flight.run();
  EXPECT_FALSE(flown.result.landed);
  EXPECT_EQ(flown.result.landing_note, "no cluster was confirmed from where the rig resolves its footprint");
  const std::size_t clusters = io::readSitesFile(dir / "sites.json").clusters.size();
  const ojson& tries = flight.landingJson()["tries"];
  ASSERT_GE(tries.size(), 2u);  // a fallback happened
  EXPECT_EQ(tries.size(), std::min<std::size_t>(5, clusters));
  std::size_t not_confirmed = 0;
  for (std::size_t k = 0; k < tries.size(); ++k) {
    EXPECT_EQ(tries[k]["why"].get<std::string>().rfind("cluster ranked " + std::to_string(k + 1) + " (", 0), 0u) << tries[k];
    const std::string outcome = tries[k]["outcome"];
    const bool seen = outcome.rfind("not confirmed at ", 0) == 0;
    EXPECT_TRUE(seen || outcome.rfind("no plan: ", 0) == 0) << outcome;
    not_confirmed += seen;
  }
  std::size_t views_not_confirmed = 0;
  for (const ojson& c : flight.landingJson()["confirmations"]) views_not_confirmed += c["outcome"] == "not confirmed";
  EXPECT_EQ(views_not_confirmed, not_confirmed);  // each such try ended on a view that confirmed nothing
  EXPECT_GE(not_confirmed, 1u);
  EXPECT_GT(flown.result.flight_s, job.duration_s);
  EXPECT_LT(flight.landingJson()["battery_left"].get<double>(), flown.result.series.back().battery);
  EXPECT_GT(flown.path.size(), static_cast<std::size_t>(flown.result.frames));
}

}  // namespace
}  // namespace autoland::mission
