// Frontier exploration (plan/frontier.hpp): the frontier and its tiles kept incrementally, the tour, the follower.
#include <autoland/plan/frontier.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace autoland;
using namespace autoland::plan;
using Cell = OccupancyMap::Cell;

namespace {

// The frontier cells of a grid counted from scratch: unknown, with a free face neighbour.
std::size_t frontierByHand(const ExplorationGrid& g) {
  std::size_t n = 0;
  const Eigen::Vector3i& d = g.dims();
  for (int z = 0; z < d.z(); ++z) {
    for (int y = 0; y < d.y(); ++y) {
      for (int x = 0; x < d.x(); ++x) {
        if (g.state(g.index(x, y, z)) != Cell::kUnknown) continue;
        bool f = false;
        for (const Eigen::Vector3i& o : {Eigen::Vector3i(1, 0, 0), Eigen::Vector3i(-1, 0, 0), Eigen::Vector3i(0, 1, 0),
                                        Eigen::Vector3i(0, -1, 0), Eigen::Vector3i(0, 0, 1), Eigen::Vector3i(0, 0, -1)}) {
          const Eigen::Vector3i q = Eigen::Vector3i(x, y, z) + o;
          if ((q.array() < 0).any() || (q.array() >= d.array()).any()) continue;
          f = f || g.state(g.index(q.x(), q.y(), q.z())) == Cell::kFree;
        }
        n += f;
      }
    }
  }
  return n;
}

// Free cells in an x-y rectangle, all heights of a 20 x 20 x 4 m box at 1 m.
void clearRect(ExplorationGrid& g, double x0, double x1, double y0, double y1) {
  for (double x = x0 + 0.5; x < x1; x += 1.0) {
    for (double y = y0 + 0.5; y < y1; y += 1.0) {
      for (double z = 0.5; z < 4.0; z += 1.0) g.set({x, y, z}, Cell::kFree);
    }
  }
}

TEST(Frontier, KeptFromTheGridsChangesItIsTheFrontierCountedAfresh) {
  ExplorationGrid g(Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(20, 20, 4)), 1.0);
  g.trackChanges(true);
  FrontierMap f(g, 5.0);
  EXPECT_EQ(f.frontierCells(), 0u);  // nothing free: no frontier
  EXPECT_TRUE(f.clusters(g, 1, 3.0, 0.0).empty());
  clearRect(g, 0, 5, 0, 5);  // the corner tile seen
  f.update(g, g.takeChanged());
  EXPECT_EQ(f.frontierCells(), frontierByHand(g));
  EXPECT_EQ(f.frontierCells(), 2u * 5u * 4u);  // the faces toward +x and +y, 5 x 4 cells each
  auto clusters = f.clusters(g, 1, 3.0, 0.0);
  ASSERT_EQ(clusters.size(), 2u);  // in the tiles beside the corner
  for (const auto& c : clusters) {
    EXPECT_EQ(c.cells, 20);
    EXPECT_DOUBLE_EQ(c.viewpoint.z(), 3.0);
  }
  clearRect(g, 5, 12, 0, 5);
  f.update(g, g.takeChanged());
  EXPECT_EQ(f.frontierCells(), frontierByHand(g));
  const FrontierMap fresh(g, 5.0);
  EXPECT_EQ(fresh.frontierCells(), f.frontierCells());
  EXPECT_EQ(fresh.clusters(g, 1, 3.0, 0.0).size(), f.clusters(g, 1, 3.0, 0.0).size());
  // A tile with fewer cells than asked for is no cluster; cells above max_z are no frontier.
  EXPECT_LT(f.clusters(g, 21, 3.0, 0.0).size(), f.clusters(g, 1, 3.0, 0.0).size());
  const FrontierMap low(g, 5.0, 1.9);
  EXPECT_EQ(low.frontierCells() * 2, f.frontierCells());  // two of the four layers
  // Everything known: the tour has nothing left to visit.
  clearRect(g, 0, 20, 0, 20);
  f.update(g, g.takeChanged());
  EXPECT_EQ(f.frontierCells(), 0u);
  EXPECT_TRUE(planTour(Eigen::Vector3d::Zero(), {}, 8).empty());
}

double tourLength(const Eigen::Vector3d& start, const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& order) {
  double l = 0;
  Eigen::Vector3d at = start;
  for (const int k : order) {
    l += (pts[static_cast<std::size_t>(k)] - at).norm();
    at = pts[static_cast<std::size_t>(k)];
  }
  return l;
}

TEST(Frontier, TheTourIsExactForAFewPointsAndVisitsEachOnceForMany) {
  std::vector<Eigen::Vector3d> pts;
  std::uint64_t s = 12345;
  const auto uniform = [&] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) / 9007199254740992.0 * 50.0;
  };
  for (int k = 0; k < 7; ++k) pts.emplace_back(uniform(), uniform(), 0.0);
  const Eigen::Vector3d start(1, 1, 0);
  const std::vector<int> exact = planTour(start, pts, 8);
  std::vector<int> perm(pts.size());
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e18;
  do {
    best = std::min(best, tourLength(start, pts, perm));
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_NEAR(tourLength(start, pts, exact), best, 1e-9);  // Held-Karp finds the best of the 5,040 orders
  const std::vector<int> heuristic = planTour(start, pts, 0);  // nearest neighbour and 2-opt on the same points
  EXPECT_LE(tourLength(start, pts, heuristic), 1.25 * best);
  for (int k = 0; k < 193; ++k) pts.emplace_back(uniform(), uniform(), 0.0);
  std::vector<int> many = planTour(start, pts, 8);
  ASSERT_EQ(many.size(), pts.size());
  std::sort(many.begin(), many.end());
  for (std::size_t k = 0; k < many.size(); ++k) EXPECT_EQ(many[k], static_cast<int>(k));
  // Points on a line from the start are visited in order along it.
  const std::vector<Eigen::Vector3d> line = {{9, 0, 0}, {3, 0, 0}, {6, 0, 0}, {12, 0, 0}};
  EXPECT_EQ(planTour(Eigen::Vector3d::Zero(), line, 0), (std::vector<int>{1, 2, 0, 3}));
  EXPECT_EQ(planTour(Eigen::Vector3d::Zero(), line, 8), (std::vector<int>{1, 2, 0, 3}));
}

TEST(Frontier, TheFollowerKeepsItsLimitsTurnsWithoutStoppingAndStopsWhereAsked) {
  Follower f;
  const double dt = 0.05, v_max = 3.0, a_max = 2.0, yaw_rate = 1.0;
  Eigen::Vector3d v_prev = f.v;
  double yaw_prev = f.yaw, slowest_after_start = 1e9;
  // Toward (30, 0), then, half-way, turned toward (30, 30) without stopping.
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d target = k < 150 ? Eigen::Vector3d(30, 0, 0) : Eigen::Vector3d(30, 30, 0);
    f.step(dt, target, false, v_max, a_max, yaw_rate);
    EXPECT_LE(f.v.norm(), v_max + 1e-9);
    EXPECT_LE((f.v - v_prev).norm(), a_max * dt + 1e-9);
    EXPECT_LE(std::fabs(wrapAngle(f.yaw - yaw_prev)), yaw_rate * dt + 1e-9);
    if (k > 60 && k < 250) slowest_after_start = std::min(slowest_after_start, f.v.norm());
    v_prev = f.v;
    yaw_prev = f.yaw;
  }
  EXPECT_GT(slowest_after_start, 1.0);  // the turn toward the new target keeps it moving
  Follower g;
  for (int k = 0; k < 400; ++k) g.step(dt, Eigen::Vector3d(10, 0, 0), true, v_max, a_max, yaw_rate);
  EXPECT_NEAR((g.p - Eigen::Vector3d(10, 0, 0)).norm(), 0.0, 1e-3);
  EXPECT_NEAR(g.v.norm(), 0.0, 1e-3);
}

// The landing objective's choice: the most value per second of flight, not the most value; a proposal worth less than
// the least value, or near a site already looked at, is never taken; none left: -1.
TEST(Frontier, AProposalIsPickedByValuePerSecondAmongThoseNotLookedAt) {
  const Eigen::Vector3d from(0, 0, 10);
  const std::vector<SiteProposal> proposals = {
      {Eigen::Vector3d(60, 0, 0), 0.10},   // the most value, 60 m away: 0.10 / (1 + 20) = 0.005
      {Eigen::Vector3d(6, 0, 0), 0.06},    // 0.06 / (1 + 3.9) = 0.012
      {Eigen::Vector3d(3, 0, 0), 0.02},    // below the least value
      {Eigen::Vector3d(0, 9, 0), 0.07},    // 0.07 / (1 + 4.5) = 0.013, but looked at from (1, 8)
  };
  std::vector<Eigen::Vector3d> looked = {Eigen::Vector3d(1, 8, 0)};
  EXPECT_EQ(pickProposal(from, proposals, looked, 0.05, 3.0, 3.0), 1);
  EXPECT_EQ(pickProposal(from, proposals, {}, 0.05, 3.0, 3.0), 3);
  looked.push_back(proposals[1].p_W);
  EXPECT_EQ(pickProposal(from, proposals, looked, 0.05, 3.0, 3.0), 0);
  looked.push_back(proposals[0].p_W + Eigen::Vector3d(2.5, 0, 5));  // within 3 m horizontally
  EXPECT_EQ(pickProposal(from, proposals, looked, 0.05, 3.0, 3.0), -1);
  EXPECT_EQ(pickProposal(from, {{Eigen::Vector3d(NAN, 0, 0), 1.0}}, {}, 0.0, 3.0, 3.0), -1);
}

TEST(Frontier, ParametersOutOfRangeAreRefusedWithTheirName) {
  FrontierParams p;
  p.replan_s = 0.0;
  try {
    p.validate();
    FAIL() << "a zero replanning period was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("replan_s"), std::string::npos) << e.what();
  }
  p = FrontierParams();
  p.validate();
  ExplorationGrid g(Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 4, 4)), 1.0);
  EXPECT_THROW(FrontierMap(g, 0.0), std::invalid_argument);
}

}  // namespace
