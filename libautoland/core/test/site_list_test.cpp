#include <autoland/core/selection.hpp>
#include <autoland/core/site_list.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

namespace autoland {
namespace {

Candidate cand(double x, double y, double z, double score) {
  Candidate c;
  c.p_W = Eigen::Vector3d(x, y, z);
  c.score = score;
  return c;
}

TEST(SiteList, SitesPointFourApartMergePointSixApartDoNot) {
  SiteList list;  // 0.5 m / 0.01 m
  list.add({cand(0, 0, 1, 0.8), cand(0.4, 0, 1, 0.9)}, 0);
  EXPECT_EQ(list.clusters().size(), 1u);
  SiteList apart;
  apart.add({cand(0, 0, 1, 0.8), cand(0.6, 0, 1, 0.9)}, 0);
  EXPECT_EQ(apart.clusters().size(), 2u);
}

TEST(SiteList, AZGapAboveTheThresholdSplits) {
  SiteList list;
  list.add({cand(0, 0, 1.0, 0.8), cand(0.3, 0, 1.02, 0.9)}, 0);  // dz 2 cm > 1 cm
  EXPECT_EQ(list.clusters().size(), 2u);
  SiteListParams real;
  real.cluster_dz_m = 0.05;
  SiteList list_real(real);
  list_real.add({cand(0, 0, 1.0, 0.8), cand(0.3, 0, 1.02, 0.9)}, 0);
  EXPECT_EQ(list_real.clusters().size(), 1u);
}

TEST(SiteList, CentroidAndMeanScore) {
  SiteList list;
  list.add({cand(0, 0, 2, 0.7), cand(0.3, 0, 2, 0.8), cand(0.6, 0.3, 2, 0.9)}, 0);  // a chain
  list.add({cand(10, 10, 0, 0.75)}, 1);
  const auto clusters = list.clusters();
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].score, 0.8, 1e-12);  // best first
  EXPECT_TRUE(clusters[0].p_W.isApprox(Eigen::Vector3d(0.3, 0.1, 2.0), 1e-12));
  EXPECT_EQ(clusters[0].members.size(), 3u);
  EXPECT_NEAR(clusters[1].score, 0.75, 1e-12);
  EXPECT_EQ(list.sites()[clusters[1].members[0]].frame_index, 1);
}

TEST(SiteList, KdTreeDeduplicatesRepeats) {
  SiteList list;  // dedup radius 0.1 m
  EXPECT_EQ(list.add({cand(1, 1, 0, 0.8)}, 0), 1u);
  EXPECT_EQ(list.add({cand(1.05, 1, 0, 0.9), cand(1, 1.02, 0.01, 0.9)}, 1), 0u);
  EXPECT_EQ(list.add({cand(1.2, 1, 0, 0.9)}, 2), 1u);
  EXPECT_EQ(list.size(), 2u);
  // Non-finite points are ignored.
  EXPECT_EQ(list.add({cand(std::nan(""), 0, 0, 0.9)}, 3), 0u);
}

TEST(SiteList, MemoryIsBounded) {
  SiteListParams p;
  p.max_sites = 3;
  SiteList list(p);
  list.add({cand(0, 0, 0, 1), cand(5, 0, 0, 1), cand(10, 0, 0, 1), cand(15, 0, 0, 1), cand(20, 0, 0, 1)}, 0);
  EXPECT_EQ(list.size(), 3u);
  EXPECT_EQ(list.droppedCount(), 2u);
  list.reset();
  EXPECT_EQ(list.size(), 0u);
  EXPECT_EQ(list.droppedCount(), 0u);
}

// The incremental union-find gives exactly the clusters of a batch single-linkage run.
TEST(SiteList, IncrementalEqualsBatchSingleLinkage) {
  SplitMix64 rng(42);
  SiteListParams p;
  p.cluster_dz_m = 0.05;
  SiteList list(p);
  for (int frame = 0; frame < 20; ++frame) {
    std::vector<Candidate> cs;
    for (int i = 0; i < 50; ++i) {
      cs.push_back(cand(rng.uniform(0, 8), rng.uniform(0, 8), rng.uniform(0, 0.3), rng.uniform(0.7, 1)));
    }
    list.add(cs, frame);
  }
  const auto& sites = list.sites();
  const std::size_t n = sites.size();
  std::vector<int> label(n, -1);
  int next = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    std::vector<std::size_t> stack{s};
    label[s] = next;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (std::size_t j = 0; j < n; ++j) {
        if (label[j] >= 0) continue;
        if ((sites[i].p_W - sites[j].p_W).norm() <= 0.5 &&
            std::fabs(sites[i].p_W.z() - sites[j].p_W.z()) <= 0.05) {
          label[j] = next;
          stack.push_back(j);
        }
      }
    }
    ++next;
  }
  const auto clusters = list.clusters();
  EXPECT_EQ(static_cast<int>(clusters.size()), next);
  for (const Cluster& c : clusters) {
    std::set<int> labels;
    for (std::size_t m : c.members) labels.insert(label[m]);
    EXPECT_EQ(labels.size(), 1u);
  }
}

Candidate mapCand(double x, double y, double score, SiteState state) {
  Candidate c = cand(x, y, 0.0, score);
  c.sigma_height_m = 0.01;
  c.state = state;
  return c;
}

TEST(SiteList, AMapsLatestVerdictReplacesTheSitesInsteadOfFusingIt) {
  SiteList list;
  list.add({mapCand(0, 0, 0.4, SiteState::kUnresolved)}, 0);
  list.add({mapCand(0, 0, 0.9, SiteState::kResolvedSafe)}, 1);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.sites()[0].score, 0.9);  // fused with equal sigmas it would be 0.65
  EXPECT_EQ(list.sites()[0].state, SiteState::kResolvedSafe);
  EXPECT_EQ(list.sites()[0].observations, 2);
}

TEST(SiteList, ARefusedSiteLeavesItsClusterAndAClusterOfRefusedSitesIsGone) {
  SiteList list;
  list.add({mapCand(0, 0, 0.45, SiteState::kUnresolved), mapCand(0.3, 0, 0.25, SiteState::kUnresolved),
            mapCand(5, 5, 0.3, SiteState::kUnresolved)},
           0);
  EXPECT_EQ(list.refuse({mapCand(0, 0.02, 0.0, SiteState::kResolvedUnsafe), mapCand(9, 9, 0.0, SiteState::kResolvedUnsafe)}), 1u);
  EXPECT_EQ(list.size(), 3u);  // refusing adds no site
  std::vector<Cluster> clusters = list.clusters();
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].score, 0.3, 1e-12);  // the far site now ranks first; the other cluster lost its best
  ASSERT_EQ(clusters[1].members.size(), 1u);
  EXPECT_NEAR(clusters[1].p_W.x(), 0.3, 1e-12);
  list.refuse({mapCand(0.3, 0, 0.0, SiteState::kResolvedUnsafe)});
  clusters = list.clusters();
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].p_W.x(), 5.0, 1e-12);
  list.add({mapCand(0.3, 0, 0.6, SiteState::kUnresolved)}, 1);  // the map changes its mind: the site is back
  EXPECT_EQ(list.clusters().size(), 2u);
}

TEST(Selection, ThreeSituations) {
  std::vector<Cluster> clusters(3);
  clusters[0].p_W = {10, 0, 0};
  clusters[0].score = 0.9;
  clusters[1].p_W = {1, 0, 0};
  clusters[1].score = 0.8;
  clusters[2].p_W = {0.5, 0, 0};
  clusters[2].score = 0.5;
  EXPECT_EQ(rankForOperator(clusters, 2).size(), 2u);
  EXPECT_DOUBLE_EQ(chooseLowBattery(clusters)->score, 0.9);
  // Closest to the station among those scoring at least 0.7: the one at x = 1, not the nearer 0.5.
  const auto lost = chooseLostLink(clusters, {0, 0, 0}, 0.7);
  ASSERT_TRUE(lost);
  EXPECT_DOUBLE_EQ(lost->p_W.x(), 1.0);
  EXPECT_FALSE(chooseLostLink(clusters, {0, 0, 0}, 0.95));
  EXPECT_FALSE(chooseLowBattery({}));
}

}  // namespace
}  // namespace autoland
