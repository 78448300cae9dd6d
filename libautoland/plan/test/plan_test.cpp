// The planner's known answers (docs/planning.md section 6).
#include <autoland/core/pose.hpp>
#include <autoland/plan/min_snap.hpp>
#include <autoland/plan/occupancy.hpp>
#include <autoland/plan/planner.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <string>

#include <cmath>
#include <random>

namespace autoland::plan {
namespace {

TEST(MinSnap, QMatchesGaussLegendreAndAMatchesDerivatives) {
  // 10-point Gauss-Legendre nodes and weights on [-1, 1].
  const double x[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845, 0.9739065285171717};
  const double w[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820, 0.1494513491505806, 0.0666713443086881};
  SplitMix64 rng(1);
  for (double T : {0.7, 1.0, 2.3}) {
    Coeffs c;
    for (int i = 0; i < kCoeffs; ++i) c[i] = rng.uniform(-1, 1);
    double integral = 0;
    for (int k = 0; k < 5; ++k) {
      for (double sgn : {-1.0, 1.0}) {
        const double t = 0.5 * T * (1 + sgn * x[k]);
        integral += 0.5 * T * w[k] * std::pow(evalPoly(c, t, 4), 2);
      }
    }
    const auto Q = snapCost(T);
    EXPECT_NEAR(c.dot(Q * c), integral, 1e-9 * std::max(1.0, integral));
    EXPECT_TRUE(Q.isApprox(Q.transpose()));
    EXPECT_EQ(Q.topRows(4).norm(), 0.0);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q).eigenvalues().minCoeff(), -1e-6 * Q.norm());
    const auto A = endpointMap(T);
    const Coeffs d = A * c;
    for (int r = 0; r < 5; ++r) {
      EXPECT_NEAR(d[r], evalPoly(c, 0, r), 1e-12);
      EXPECT_NEAR(d[5 + r], evalPoly(c, T, r), 1e-9 * std::max(1.0, std::fabs(d[5 + r])));
    }
    EXPECT_TRUE((A.inverse() * A).isIdentity(T == 1.0 ? 1e-10 : 1e-8)) << T;
  }
}

TEST(MinSnap, OneRestToRestSegmentHasTheKnownPolynomial) {
  double J = 0;
  const auto c = solveAxis({0, 1}, {1}, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), false, &J);
  ASSERT_EQ(c.size(), 1u);
  const double expected[5] = {126, -420, 540, -315, 70};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(c[0][i], 0.0, 1e-9);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(c[0][5 + i], expected[i], 1e-6);
  EXPECT_NEAR(J, 1814400.0 / 11.0, 1e-3);
  for (double t : {0.1, 0.3, 0.45}) EXPECT_NEAR(evalPoly(c[0], t, 0) + evalPoly(c[0], 1 - t, 0), 1.0, 1e-12);
  EXPECT_NEAR(evalPoly(c[0], 0.5, 0), 0.5, 1e-12);
  EXPECT_NEAR(evalPoly(c[0], 0.5, 2), 0.0, 1e-9);
  EXPECT_NEAR(evalPoly(c[0], 0.5, 4), 0.0, 1e-7);
  Trajectory tr = solveMinSnap({{0, 0, 0}, {1, 0, 0}}, {1.0});
  EXPECT_NEAR(tr.peak(1), 315.0 / 128.0, 1e-9);
  EXPECT_NEAR(tr.peak(2), 9.372, 1e-3);
  // Distance D over time T: J = J1 D^2 / T^7, peak v = 2.4609 D / T.
  double J2 = 0;
  solveAxis({0, 3}, {2}, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), false, &J2);
  EXPECT_NEAR(J2, 1814400.0 / 11.0 * 9.0 / 128.0, 1e-6 * J2);
  EXPECT_NEAR(solveMinSnap({{0, 0, 0}, {3, 0, 0}}, {2.0}).peak(1), 2.4609 * 3.0 / 2.0, 1e-3);
}

TEST(MinSnap, TwoSegmentsAndOptimality) {
  double J = 0;
  const auto c = solveAxis({0, 1, 2}, {1, 1}, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), false, &J);
  EXPECT_NEAR(J, 4032.0, 1e-6);
  EXPECT_NEAR(evalPoly(c[0], 1.0, 1), 91.0 / 40.0, 1e-9);
  EXPECT_NEAR(evalPoly(c[0], 1.0, 2), 0.0, 1e-8);
  EXPECT_NEAR(evalPoly(c[0], 1.0, 3), -77.0 / 5.0, 1e-7);
  EXPECT_NEAR(evalPoly(c[0], 1.0, 4), 0.0, 1e-6);
  double J1 = 0;
  solveAxis({0, 2}, {2}, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), false, &J1);
  EXPECT_NEAR(J1, 5154.5, 0.1);
  EXPECT_LE(J, J1);
  // C4 continuity and the waypoint at the junction.
  for (int r = 0; r <= 4; ++r) EXPECT_NEAR(evalPoly(c[0], 1.0, r), evalPoly(c[1], 0.0, r), 1e-7) << r;
  EXPECT_NEAR(evalPoly(c[0], 1.0, 0), 1.0, 1e-12);
  // Any other choice of the free derivatives costs more: perturb the junction's velocity.
  for (double dv : {-0.3, 0.2}) {
    const Eigen::Matrix<double, 10, 10> A = endpointMap(1.0).inverse();
    Coeffs d0, d1;
    for (int r = 0; r < 5; ++r) {
      d0[r] = evalPoly(c[0], 0, r);
      d0[5 + r] = evalPoly(c[0], 1, r);
      d1[r] = evalPoly(c[1], 0, r);
      d1[5 + r] = evalPoly(c[1], 1, r);
    }
    d0[6] += dv;
    d1[1] += dv;
    const Coeffs c0 = A * d0, c1 = A * d1;
    EXPECT_GT(c0.dot(snapCost(1) * c0) + c1.dot(snapCost(1) * c1), J);
  }
}

TEST(MinSnap, TimeOptimisationHitsTheClosedFormOptimum) {
  TimeOptions to;
  to.k_T = 1.0;
  to.ftol_rel = 1e-8;
  const auto T = optimizeTimes({{0, 0, 0}, {1, 0, 0}}, {2.0}, to);
  const double expected = std::pow(7.0 * 1814400.0 / 11.0 / 1.0, 1.0 / 8.0);
  EXPECT_NEAR(expected, 5.7254, 1e-4);
  EXPECT_NEAR(T[0], expected, 0.005 * expected);
  to.k_T = 100.0;
  const auto T2 = optimizeTimes({{0, 0, 0}, {1, 0, 0}}, {2.0}, to);
  EXPECT_LT(T2[0], T[0]);  // a larger time penalty flies faster
}

TEST(MinSnap, StretchingMeetsTheLimits) {
  EXPECT_NEAR(initialTimes({{0, 0, 0}, {1, 0, 0}}, 2, 2)[0], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(initialTimes({{0, 0, 0}, {10, 0, 0}}, 2, 2)[0], 6.0, 1e-12);
  Trajectory tr = solveMinSnap({{0, 0, 0}, {4, 1, 0}, {6, 5, 2}, {9, 5, 2}}, {1.0, 1.0, 1.0});
  const double v0 = tr.peak(1), a0 = tr.peak(2);
  const double s = scaleToLimits(tr, 2.0, 1.5);
  EXPECT_GT(s, 1.0);
  EXPECT_LE(tr.peak(1), 2.0 * 1.001);
  EXPECT_LE(tr.peak(2), 1.5 * 1.001);
  EXPECT_NEAR(tr.peak(1), v0 / s, 1e-6 * v0);
  EXPECT_NEAR(tr.peak(2), a0 / (s * s), 1e-6 * a0);
  // Roots and dense sampling agree.
  double vs = 0;
  for (const auto& st : sample(tr, 0.001)) vs = std::max(vs, st.v.norm());
  EXPECT_NEAR(vs, tr.peak(1), 1e-3);
}

OccupancyMap wallMap() {
  OccupancyMap m(0.5);
  for (double x = -2; x <= 12; x += 0.5) {
    for (double y = -10; y <= 10; y += 0.5) {
      for (double z = 0.25; z <= 7; z += 0.5) m.setFree({x, y, z});
    }
  }
  for (double y = -5; y <= 5; y += 0.25) {
    for (double z = 0.0; z <= 6; z += 0.25) m.setOccupied({5.0, y, z});
  }
  return m;
}

TEST(Occupancy, InflatedValidityAndUnknownPolicy) {
  OccupancyMap m(0.5);
  for (double x = -3; x <= 3; x += 0.5) {
    for (double y = -3; y <= 3; y += 0.5) {
      for (double z = -3; z <= 3; z += 0.5) m.setFree({x, y, z});
    }
  }
  m.setOccupied({0.25, 0.25, 0.25});  // voxel centre (0.25, 0.25, 0.25)
  const double rho = 0.9, reach = rho + 0.5 * std::sqrt(3.0) / 2;
  EXPECT_FALSE(m.pointValid({0.25 + reach - 0.1, 0.25, 0.25}, rho, true));
  EXPECT_TRUE(m.pointValid({0.25 + reach + 0.5, 0.25, 0.25}, rho, true));
  EXPECT_FALSE(m.pointValid({0.25 + rho - 0.1, 0.25, 0.25}, rho, true));
  EXPECT_TRUE(m.pointValid({0.25 + rho + 0.5 + 0.5, 0.25, 0.25}, rho, true));
  const Eigen::Vector3d edge(2.9, 2.9, 2.9);  // near unknown space
  EXPECT_FALSE(m.pointValid(edge, rho, true));
  EXPECT_TRUE(m.pointValid(edge, rho, false));
}

TEST(RrtStar, AroundAWall) {
  const OccupancyMap m = wallMap();
  PlannerParams p;
  p.uav_radius_m = 0.4;
  p.margin_m = 0.5;
  p.time_limit_s = 4.0;  // an 8000-iteration budget
  Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -9, 1), Eigen::Vector3d(11, 9, 4));
  const auto path = planRrtStar(m, {0, 0, 2}, {10, 0, 2}, p, box);
  const double rho = 0.9;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d a = path[i - 1], b = path[i];
    for (double t = 0; t <= 1.0; t += 0.1 / std::max(0.1, (b - a).norm())) EXPECT_TRUE(m.pointValid(a + t * (b - a), rho, true));
  }
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  const double Y = 5.0 + 0.125 + rho;  // wall edge plus inflation
  EXPECT_GE(length, 2 * std::sqrt(25 + Y * Y) - 0.5);
  EXPECT_LE(length, 1.10 * 2 * std::sqrt(25 + Y * Y) + 1.0);
  const auto pruned = pruneLineOfSight(path, m, rho, true);
  // docs/planning.md expects 3-4 points. Here the inflated wall end is round (reach 1.33 m) and the
  // RRT* path hugs it, so greedy pruning over the path's own states keeps 5-6 (docs/planning-impl.md).
  EXPECT_GE(pruned.size(), 3u);
  EXPECT_LE(pruned.size(), 6u);
  RecordProperty("pruned_points", static_cast<int>(pruned.size()));
  for (std::size_t i = 1; i < pruned.size(); ++i) EXPECT_TRUE(m.segmentValid(pruned[i - 1], pruned[i], rho, true));
  EXPECT_EQ(pruneLineOfSight(pruned, m, rho, true).size(), pruned.size());  // idempotent
  // An empty map: two points, the straight line.
  OccupancyMap open(0.5);
  for (double x = -3; x <= 23; x += 0.5) {
    for (double y = -4; y <= 4; y += 0.5) {
      for (double z = 0.25; z <= 6; z += 0.5) open.setFree({x, y, z});
    }
  }
  const auto straight = pruneLineOfSight(planRrtStar(open, {0, 0, 2}, {20, 0, 2}, p, Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -2, 1), Eigen::Vector3d(20.5, 2, 3))), open, rho, true);
  ASSERT_EQ(straight.size(), 2u);
  EXPECT_NEAR((straight[1] - straight[0]).norm(), 20.0, 0.25);
}

TEST(RrtStar, NoPathThroughAFullWallIsAnError) {
  OccupancyMap m(0.5);
  for (double x = -2; x <= 12; x += 0.5) {
    for (double y = -4; y <= 4; y += 0.5) {
      for (double z = 0.25; z <= 5; z += 0.5) {
        if (std::fabs(x - 5.0) < 0.5) m.setOccupied({x, y, z});
        else m.setFree({x, y, z});
      }
    }
  }
  PlannerParams p;
  p.time_limit_s = 0.3;
  EXPECT_THROW(planRrtStar(m, {0, 0, 2}, {10, 0, 2}, p, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -3, 1), Eigen::Vector3d(11, 3, 4))),
               PlanningError);
}

TEST(Planner, StopAndGoFallbackStaysOnStraightLines) {
  const std::vector<Eigen::Vector3d> wps = {{0, 0, 0}, {4, 0, 0}, {4, 3, 1}};
  MinSnapOptions o;
  o.stop_at_waypoints = true;
  const Trajectory tr = solveMinSnap(wps, initialTimes(wps, 2, 2), o);
  double t0 = 0;
  for (std::size_t k = 0; k < tr.segments.size(); ++k) {
    const Eigen::Vector3d a = wps[k], d = (wps[k + 1] - wps[k]).normalized();
    for (double t = 0; t <= tr.segments[k].T; t += 0.05) {
      const Eigen::Vector3d p = tr.state(t0 + t).p - a;
      EXPECT_LT((p - p.dot(d) * d).norm(), 1e-9);
    }
    t0 += tr.segments[k].T;
  }
}

TEST(Planner, RepairKeepsAnLShapedCorridorFree) {
  // A corridor 3 m wide along +x, then along +y: the smooth curve through the corner cuts it.
  OccupancyMap m(0.5);
  for (double x = -4; x <= 14; x += 0.5) {
    for (double y = -4; y <= 14; y += 0.5) {
      for (double z = -2; z <= 6; z += 0.5) {
        const bool corridor = (y >= -1.5 && y <= 1.5 && x <= 11.5) || (x >= 8.5 && x <= 11.5 && y >= -1.5);
        if (corridor && z >= 0.5 && z <= 3.5) m.setFree({x, y, z});
        else m.setOccupied({x, y, z});
      }
    }
  }
  PlannerParams p;
  p.uav_radius_m = 0.3;
  p.margin_m = 0.2;
  p.v_max_mps = 4.0;
  p.a_max_mps2 = 4.0;
  p.k_T = 50.0;
  std::vector<Eigen::Vector3d> wps = {{0, 0, 2}, {10, 0, 2}, {10, 10, 2}};
  ASSERT_TRUE(m.segmentValid(wps[0], wps[1], 0.5, true));
  ASSERT_TRUE(m.segmentValid(wps[1], wps[2], 0.5, true));
  // Without repair the smooth curve leaves the corridor.
  MinSnapOptions o;
  Trajectory raw = solveMinSnap(wps, initialTimes(wps, p.v_max_mps, p.a_max_mps2), o);
  bool raw_collides = false;
  for (const auto& s : sample(raw, 0.02)) raw_collides |= !m.pointValid(s.p, 0.5, true);
  EXPECT_TRUE(raw_collides);
  int repairs = 0;
  bool fallback = false;
  const Trajectory tr = flyThrough(wps, m, p, &repairs, &fallback);
  EXPECT_GT(wps.size(), 3u);
  EXPECT_GT(repairs + (fallback ? 1 : 0), 0);
  for (const auto& s : sample(tr, 0.01)) EXPECT_TRUE(m.pointValid(s.p, 0.5, true)) << s.p.transpose();
  // Continuity up to snap at every waypoint.
  double t = 0;
  for (std::size_t k = 0; k + 1 < tr.segments.size(); ++k) {
    t += tr.segments[k].T;
    const TrajectoryState a = tr.state(t - 1e-9), b = tr.state(t + 1e-9);
    EXPECT_LT((a.p - b.p).norm(), 1e-6);
    EXPECT_LT((a.v - b.v).norm(), 1e-5);
    EXPECT_LT((a.a - b.a).norm(), 1e-4);
  }
}

// On an analytic scene: a map from rendered depth, a plan to a roof, and every sampled state of the final
// trajectory at least the UAV's radius from every occupied voxel.
// The confirmation's flight to its look point: around the wall, ending at rest on the goal, within the limits;
// a goal in the wall or in unknown space is refused.
TEST(Planner, FlightToAPointEndsThereAtRestClearOfTheWall) {
  const OccupancyMap m = wallMap();
  PlannerParams p;
  p.time_limit_s = 4.0;
  p.box_margin_m = 8.0;  // the way round the wall's end (y = 5 plus the inflation) lies inside the box
  const Eigen::Vector3d start(0, 0, 2), goal(10, 1, 3);
  const PlanResult r = planFlight(m, start, goal, p);
  const double T = r.trajectory.duration();
  EXPECT_LT((r.trajectory.state(0).p - start).norm(), 1e-6);
  EXPECT_LT((r.trajectory.state(T).p - goal).norm(), 1e-6);
  EXPECT_LT(r.trajectory.state(T).v.norm(), 1e-6);
  EXPECT_LE(r.trajectory.peak(1), p.v_max_mps * 1.001);
  EXPECT_LE(r.trajectory.peak(2), p.a_max_mps2 * 1.001);
  for (const auto& s : sample(r.trajectory, 0.02)) EXPECT_GE(m.distanceToOccupied(s.p, 3.0), p.uav_radius_m) << s.p.transpose();
  EXPECT_LT((r.waypoints.back() - goal).norm(), 1e-9);  // no descent after it
  // The message says why, the kind names the rule (what a campaign counts).
  const auto why = [&](const Eigen::Vector3d& goal) {
    try {
      planFlight(m, start, goal, p);
    } catch (const PlanningError& e) {
      return std::string(planningErrorKindName(e.kind())) + ": " + e.what();
    }
    return std::string("planned");
  };
  EXPECT_EQ(why({5.0, 0, 3}).rfind("goal near an obstacle: the goal is", 0), 0u) << why({5.0, 0, 3});  // in the wall
  EXPECT_EQ(why({10, 0, 6.9}).rfind("goal in unknown space: the goal is in or within", 0), 0u) << why({10, 0, 6.9});  // the known air's top
  EXPECT_EQ(why({10, 0, 40}).rfind("goal in unknown space", 0), 0u) << why({10, 0, 40});   // above the mapped air
  EXPECT_EQ(why({1e6, 0, 3}).rfind("invalid request: the goal", 0), 0u) << why({1e6, 0, 3});  // beyond the map's keys
}

// appendPlan joins a flight to a look point and the landing from it into one plan (`plan --confirm`).
TEST(Planner, AFlightThenALandingAreOnePlan) {
  const OccupancyMap m = wallMap();
  PlannerParams p;
  p.time_limit_s = 2.0;
  p.box_margin_m = 8.0;
  const Eigen::Vector3d start(0, 0, 2), look(10, 1, 3), site(11, 1, 0.5);
  PlanResult r = planFlight(m, start, look, p);
  const PlanResult down = planLanding(m, look, site, p);
  const double t1 = r.trajectory.duration();
  const std::size_t waypoints = r.waypoints.size(), rrt = r.rrt_path.size();
  const int repairs = r.repairs;
  appendPlan(r, down);
  EXPECT_NEAR(r.trajectory.duration(), t1 + down.trajectory.duration(), 1e-9);
  EXPECT_LT((r.trajectory.state(t1).p - look).norm(), 1e-6);  // at rest at the look point, then down
  EXPECT_LT(r.trajectory.state(t1).v.norm(), 1e-6);
  EXPECT_LT((r.trajectory.state(r.trajectory.duration()).p - site).norm(), 1e-6);
  EXPECT_EQ(r.waypoints.size(), waypoints + down.waypoints.size() - 1);  // the look point once
  EXPECT_EQ(r.rrt_path.size(), rrt + down.rrt_path.size() - 1);
  EXPECT_EQ(r.repairs, repairs + down.repairs);
  for (std::size_t i = 1; i < r.waypoints.size(); ++i) EXPECT_GT((r.waypoints[i] - r.waypoints[i - 1]).norm(), 1e-9);
}

// A look point over a flat roof seen only from above (nadir views from 15 to 25 m): the air over the roof is known
// free, so a look point 2 m over its middle plans, with the landing's own inflation (0.4 m + 0.5 m).
TEST(Planner, ALookPointOverARoofSeenFromAbovePlans) {
  sim::AnalyticWorld world = sim::AnalyticWorld::named("ground", 1);
  world.addBox({-3.75, -3.75, -0.5}, {3.75, 3.75, 4.0}, SemanticClass::kHouses);
  OccupancyMap map(0.5);
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  for (int i = 0; i < 7; ++i) {
    const Eigen::Isometry3d T = cameraPoseFromMount({-6.0 + 2.0 * i, 0.0, 15.0 + 10.0 * i / 6.0}, 0.0, 0.0);
    map.integrate(world.render(cam, T).depth_m, cam, T, 60.0, 4);
    map.clearSphere(T.translation(), 2.0);
  }
  PlannerParams p;
  p.time_limit_s = 0.3;  // RRT* is anytime: its first path is found well within this
  const PlanResult r = planFlight(map, {0, 0, 20}, {0, 0, 6}, p);
  EXPECT_LT((r.trajectory.state(r.trajectory.duration()).p - Eigen::Vector3d(0, 0, 6)).norm(), 1e-6);
  const PlanResult land = planLanding(map, {0, 0, 20}, {1.0, 1.0, 4.0}, p);
  EXPECT_GE(land.waypoints.size(), 2u);
}

// A site under an overhang (a slab 5 m up, as a tree's crown or eaves) has no open sky: refused before any flight,
// with its kind; beside the overhang (under a cell hit once), and with the check off, the same ground plans.
TEST(Planner, ALandingUnderAnOverhangIsRefused) {
  OccupancyMap m(0.5);
  for (double x = -6.25; x <= 8; x += 0.5) {
    for (double y = -4.25; y <= 4; y += 0.5) {
      m.setOccupied({x, y, 0.25});  // the ground
      for (double z = 0.75; z <= 8; z += 0.5) m.setFree({x, y, z});
      if (x > 2 && x < 6 && y > -2 && y < 2) {
        for (int seen = 0; seen < 3; ++seen) m.setOccupied({x, y, 5.25});  // the overhang, seen in three frames
      }
    }
  }
  PlannerParams p;
  p.time_limit_s = 0.5;
  const Eigen::Vector3d start(-4, 0, 3), under(4, 0, 0.5), beside(-2, 0, 0.5);
  try {
    planLanding(m, start, under, p);
    ADD_FAILURE() << "a site under the overhang was planned";
  } catch (const PlanningError& e) {
    EXPECT_EQ(e.kind(), PlanningError::Kind::kSiteCovered);
    EXPECT_STREQ(planningErrorKindName(e.kind()), "site covered");
    EXPECT_EQ(std::string(e.what()).rfind("the site is covered: occupied space 4.", 0), 0u) << e.what();
  }
  EXPECT_NO_THROW(requireOpenSky(m, beside, p));
  m.setOccupied({-2, 0, 6.25});  // one hit over the site beside: a stereo mismatch, not a surface
  EXPECT_NO_THROW(requireOpenSky(m, beside, p));
  EXPECT_GE(planLanding(m, start, beside, p).waypoints.size(), 2u);
  p.open_sky_m = 0.0;
  EXPECT_NO_THROW(requireOpenSky(m, under, p));
  EXPECT_GE(planLanding(m, start, under, p).waypoints.size(), 2u);
}

TEST(Planner, LandingOnARoofKeepsClearOfEveryVoxel) {
  sim::AnalyticWorld world = sim::AnalyticWorld::named("ground", 1);
  world.addBox({-3, -3, -0.5}, {3, 3, 6}, SemanticClass::kHouses);       // the roof to land on
  world.addBox({-10, -1, -0.5}, {-7, 1, 12}, SemanticClass::kHouses);    // a tower between start and roof
  OccupancyMap map(0.5);
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  for (double x : {-16.0, -12.0, -8.0, -4.0, 0.0}) {
    for (double tilt : {0.0, 30.0}) {
      const Eigen::Isometry3d T = cameraPoseFromMount({x, 0.0, 18.0}, degToRad(tilt), 0.0);
      map.integrate(world.render(cam, T).depth_m, cam, T, 60.0, 2);
    }
  }
  PlannerParams p;
  p.uav_radius_m = 0.4;
  p.margin_m = 0.3;
  const Eigen::Vector3d start(-16, 0, 14), site(0, 0, 6);
  const PlanResult r = planLanding(map, start, site, p);
  ASSERT_GE(r.waypoints.size(), 2u);
  EXPECT_LT((r.trajectory.state(r.trajectory.duration()).p - site).norm(), 1e-6);
  EXPECT_LT((r.trajectory.state(0).p - start).norm(), 1e-6);
  EXPECT_LE(r.trajectory.peak(1), p.v_max_mps * 1.001);
  EXPECT_LE(r.trajectory.peak(2), p.a_max_mps2 * 1.001);
  const auto states = sample(r.trajectory, 0.01);
  const double descent_start = r.trajectory.duration() - r.trajectory.segments.back().T;
  for (const auto& s : states) {
    if (s.t >= descent_start) continue;  // the descent ends on the roof's own voxels
    EXPECT_GE(map.distanceToOccupied(s.p, 3.0), p.uav_radius_m) << s.p.transpose();
  }
  // From a measured velocity: the trajectory starts with it and still keeps the limits and the clearance.
  PlannerParams moving = p;
  moving.start_velocity = Eigen::Vector3d(1.0, 0.0, -0.5);
  const PlanResult m = planLanding(map, start, site, moving);
  EXPECT_LT((m.trajectory.state(0).v - moving.start_velocity).norm(), 1e-6);
  EXPECT_LE(m.trajectory.peak(1), p.v_max_mps * 1.001);
  EXPECT_LE(m.trajectory.peak(2), p.a_max_mps2 * 1.001);
  const double m_descent = m.trajectory.duration() - m.trajectory.segments.back().T;
  for (const auto& s : sample(m.trajectory, 0.01)) {
    if (s.t < m_descent) {
      EXPECT_GE(map.distanceToOccupied(s.p, 3.0), p.uav_radius_m);
    }
  }
  // Bad requests.
  const auto refused = [&](const OccupancyMap& in, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    try {
      planLanding(in, from, to, p);
    } catch (const PlanningError& e) {
      return std::string(planningErrorKindName(e.kind()));
    }
    return std::string("planned");
  };
  EXPECT_EQ(refused(map, start, {0, 0, 3}), "site in unknown space");    // inside the building: never seen
  EXPECT_EQ(refused(map, start, {0, 0, 5.4}), "site blocked");           // under the roof: its voxel over the site
  EXPECT_EQ(refused(map, start, {0, 60, 0}), "site in unknown space");    // unknown space
  EXPECT_EQ(refused(map, {-8.5, 0, 6}, site), "start blocked");           // start inside the tower
  EXPECT_EQ(refused(OccupancyMap(0.5), start, site), "invalid request");  // an empty map
  PlannerParams bad = p;
  bad.v_max_mps = -1;
  EXPECT_THROW(planLanding(map, start, site, bad), std::invalid_argument);
}

}  // namespace
}  // namespace autoland::plan
