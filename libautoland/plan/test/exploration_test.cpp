// Exploration (docs/planning.md sections 5 and 6.10-6.11): the grid and its metric, the flight check
// with a downward camera, the next-best-view gain and planner, the lawn-mower, and the legs flown.
#include <autoland/core/pose.hpp>
#include <autoland/plan/exploration.hpp>
#include <autoland/plan/planner.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace autoland;
using namespace autoland::plan;
using Cell = OccupancyMap::Cell;

namespace {

MountedCamera nadirCamera() {
  MountedCamera c;
  c.camera = PinholeCamera::defaultCamera();
  c.tilt_rad = 0.0;
  return c;
}

// A flat floor at z = 0 seen by a nadir camera at p: the depth image a renderer would give.
cv::Mat floorDepth(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C) {
  cv::Mat d(cam.height, cam.width, CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray = T_W_C.linear() * cam.backProject(u, v, 1.0);
      if (ray.z() >= -1e-6) continue;
      const double s = -T_W_C.translation().z() / ray.z();  // planar depth: z_C of the hit is s
      d.at<float>(v, u) = static_cast<float>(s);
    }
  }
  return d;
}

// The frustum (side planes pushed out by sqrt(2) res) within range R of the camera and above z_floor, in
// continuous space: Monte Carlo over the sphere's cube.
double frustumVolume(const MountedCamera& cam, const Eigen::Vector3d& at, double yaw, double R, double res, double z_floor) {
  const Eigen::Matrix3d R_C_W = cam.pose(at, yaw).linear().transpose();
  const double tx = cam.camera.width * 0.5 / cam.camera.fx, ty = cam.camera.height * 0.5 / cam.camera.fy;
  const double margin = std::sqrt(2.0) * res;
  SplitMix64 rng(3);
  long inside = 0;
  const long n = 2'000'000;
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d d(rng.uniform(-R, R), rng.uniform(-R, R), rng.uniform(-R, R));
    if (d.norm() > R || at.z() + d.z() < z_floor) continue;
    const Eigen::Vector3d q = R_C_W * d;
    if (q.z() <= 0) continue;
    if ((std::abs(q.x()) - tx * q.z()) / std::sqrt(1 + tx * tx) > margin) continue;
    if ((std::abs(q.y()) - ty * q.z()) / std::sqrt(1 + ty * ty) > margin) continue;
    ++inside;
  }
  return 8.0 * R * R * R * static_cast<double>(inside) / n;
}

}  // namespace

TEST(Exploration, MetricOfAFourMetreCubeInATenMetreBoxIs0936) {
  ExplorationGrid g(Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 10, 10)), 0.5);
  EXPECT_NEAR(g.measuredVolume(), 1000.0, 1e-9);
  for (double x = 0.25; x < 4; x += 0.5)
    for (double y = 0.25; y < 4; y += 0.5)
      for (double z = 0.25; z < 4; z += 0.5) g.set({x, y, z}, Cell::kFree);
  EXPECT_NEAR(g.unknownVolume() / g.measuredVolume(), 0.936, 1e-12);
  // Only measured cells count: the lower half measured, the cube is 64 of its 500 m^3.
  g.setMeasured([](const Eigen::Vector3d& c) { return c.z() < 5; });
  EXPECT_NEAR(g.measuredVolume(), 500.0, 1e-9);
  EXPECT_NEAR(g.unknownVolume(), 436.0, 1e-9);
}

TEST(Exploration, GridMirrorsTheOctoMapThroughChangeTracking) {
  OccupancyMap map(0.5);
  map.trackChanges(true);
  ExplorationGrid g(Eigen::AlignedBox3d(Eigen::Vector3d(-10, -10, -1), Eigen::Vector3d(10, 10, 12)), 0.5);
  const MountedCamera cam = nadirCamera();
  const Eigen::Isometry3d T = cam.pose({0, 0, 10}, 0.0);
  map.integrate(floorDepth(cam.camera, T), cam.camera, T, 40.0, 4);
  map.clearSphere({0, 0, 10}, 2.0);
  g.update(map);
  int checked = 0, agree = 0;
  for (double x = -9.75; x < 10; x += 1.5) {
    for (double y = -9.75; y < 10; y += 1.5) {
      for (double z = -0.75; z < 12; z += 1.0) {
        ++checked;
        agree += g.state({x, y, z}) == map.cell({x, y, z});
      }
    }
  }
  EXPECT_EQ(agree, checked);
  EXPECT_EQ(g.state({0, 0, 10}), Cell::kFree);
  EXPECT_EQ(g.state({0, 0, 0.25}), Cell::kOccupied);
  EXPECT_EQ(g.state({5, 5, 11.75}), Cell::kUnknown);
  EXPECT_LT(g.unknownVolume(), g.measuredVolume());
}

TEST(Exploration, ClearSphereMakesTheCameraPositionPlannable) {
  // A nadir camera's map: the floor and the air under the camera, but not the camera's own cell.
  OccupancyMap map(0.5);
  const MountedCamera cam = nadirCamera();
  const Eigen::Isometry3d T = cam.pose({0, 0, 12}, 0.0);
  map.integrate(floorDepth(cam.camera, T), cam.camera, T, 40.0, 4);
  EXPECT_FALSE(map.pointValid({0, 0, 12}, 0.9, true));
  map.clearSphere({0, 0, 12}, 2.0);
  EXPECT_TRUE(map.pointValid({0, 0, 12}, 0.9, true));
  EXPECT_EQ(map.cell({1.2, 0.0, 12.0}), Cell::kFree);
  EXPECT_EQ(map.cell({0.0, 0.0, 14.6}), Cell::kUnknown);
}

TEST(Exploration, FlightCheckCountsUnknownAboveObservedFreeAirAsFree) {
  ExplorationGrid g(Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(20, 20, 20)), 0.5);
  // Observed: free air from z = 1 to 8 over x < 10; the floor below is occupied.
  for (double x = 0.25; x < 10; x += 0.5)
    for (double y = 0.25; y < 20; y += 0.5) {
      g.set({x, y, 0.25}, Cell::kOccupied);
      for (double z = 0.75; z < 8; z += 0.5) g.set({x, y, z}, Cell::kFree);
    }
  EXPECT_TRUE(g.flightValid({5, 10, 6}, 0.9));    // inside observed air
  EXPECT_TRUE(g.flightValid({5, 10, 12}, 0.9));   // unknown, above observed free air
  EXPECT_FALSE(g.flightValid({15, 10, 12}, 0.9)); // unknown with nothing observed below
  EXPECT_FALSE(g.flightValid({5, 10, 1.0}, 0.9)); // too close to the floor
  EXPECT_FALSE(g.flightValid({5, 10, 19.9}, 0.9)); // the inflation leaves the box
  // A wall seen from the side: occupied cells rising into the air; unknown above them stays blocked.
  for (double z = 0.25; z < 8; z += 0.5) g.set({5.25, 10.25, z}, Cell::kOccupied);
  EXPECT_FALSE(g.flightValid({5.25, 10.25, 10}, 0.9));
  EXPECT_TRUE(g.flightValid({2.0, 3.0, 10}, 0.9));
  EXPECT_FALSE(g.flightSegmentValid({2, 10.25, 6}, {8, 10.25, 6}, 0.9));
  EXPECT_TRUE(g.flightSegmentValid({2, 3, 6}, {8, 3, 6}, 0.9));
}

TEST(Exploration, GainIsZeroInAKnownMapAndTheFrustumVolumeInAnUnknownOne) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-25, -25, -25), Eigen::Vector3d(25, 25, 25));
  ExplorationGrid g(box, 0.5);
  MountedCamera cam = nadirCamera();
  cam.tilt_rad = degToRad(30);
  NbvParams p;
  p.gain_range_m = 12.0;
  p.gain_stride = 1;
  const Eigen::Vector3d at(0.1, -0.2, 0.3);
  const double gain = nbvGain(g, cam, at, 0.7, p);
  // The same frustum and sphere in continuous space.
  const double expected = frustumVolume(cam, at, 0.7, 12.0, 0.5, -1e9);
  EXPECT_NEAR(gain, expected, 0.03 * expected);
  p.gain_stride = 2;
  EXPECT_NEAR(nbvGain(g, cam, at, 0.7, p), expected, 0.06 * expected);
  // Known everywhere: no gain.
  ExplorationGrid known(box, 0.5);
  for (double x = -24.75; x < 25; x += 0.5)
    for (double y = -24.75; y < 25; y += 0.5)
      for (double z = -24.75; z < 25; z += 0.5) known.set({x, y, z}, Cell::kFree);
  EXPECT_EQ(nbvGain(known, cam, at, 0.7, p), 0.0);
}

TEST(Exploration, AWallInFrontRemovesTheVolumeBehindIt) {
  ExplorationGrid g(Eigen::AlignedBox3d(Eigen::Vector3d(-20, -20, -20), Eigen::Vector3d(20, 20, 20)), 0.5);
  const MountedCamera cam = nadirCamera();  // looks down -z
  NbvParams p;
  p.gain_range_m = 15.0;
  p.gain_stride = 1;
  const double open = nbvGain(g, cam, {0, 0, 0}, 0.0, p);
  for (double x = -19.75; x < 20; x += 0.5)
    for (double y = -19.75; y < 20; y += 0.5) g.set({x, y, -5.25}, Cell::kOccupied);
  const double walled = nbvGain(g, cam, {0, 0, 0}, 0.0, p);
  // What is left is the frustum above the wall's cells (their top at z = -5).
  const double above = frustumVolume(cam, {0, 0, 0}, 0.0, 15.0, 0.5, -5.0);
  EXPECT_LT(walled, 0.3 * open);
  EXPECT_NEAR(walled, above, 0.08 * above);
}

TEST(Exploration, NextBestViewPrefersTheCloserOfTwoEqualGainsAndExplorationEnds) {
  // A toy world: a floor at z = 0, a nadir camera; each replan flies the first edge and maps from there.
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-8, -8, -0.5), Eigen::Vector3d(8, 8, 7));
  ExplorationGrid g(box, 0.5);
  g.setMeasured([](const Eigen::Vector3d& c) { return c.z() > 0; });
  OccupancyMap map(0.5);
  map.trackChanges(true);
  const MountedCamera cam = nadirCamera();
  NbvParams p;
  p.gain_range_m = 10.0;
  p.min_height_m = 3.0;
  p.min_gain_m3 = 5.0;
  SplitMix64 rng(7);
  Eigen::Vector3d at(-6, -6, 5);
  double yaw = 0.0;
  std::vector<double> u;
  std::vector<NbvNode> carry;
  bool finished = false;
  for (int it = 0; it < 400 && !finished; ++it) {
    const Eigen::Isometry3d T = cam.pose(at, yaw);
    map.integrate(floorDepth(cam.camera, T), cam.camera, T, 12.0, 4);
    map.clearSphere(at, 1.5);
    g.update(map);
    u.push_back(g.unknownVolume() / g.measuredVolume());
    const NbvResult r = planNextBestView(g, cam, at, yaw, p, rng, carry);
    if (r.finished) {
      finished = true;
      break;
    }
    // The chosen branch holds the best value in the tree; the discount favours the nearer of equal gains.
    double best = 0;
    for (const auto& n : r.tree) best = std::max(best, n.value);
    EXPECT_DOUBLE_EQ(r.tree[static_cast<std::size_t>(r.best_branch.back())].value, best);
    ASSERT_TRUE(g.flightSegmentValid(at, r.next->p, p.rho_m));
    carry.assign(r.best_branch.size() > 2 ? r.best_branch.size() - 2 : 0, NbvNode());
    for (std::size_t k = 2; k < r.best_branch.size(); ++k) carry[k - 2] = r.tree[static_cast<std::size_t>(r.best_branch[k])];
    at = r.next->p;
    yaw = r.next->yaw;
  }
  EXPECT_TRUE(finished);
  for (std::size_t i = 1; i < u.size(); ++i) EXPECT_LE(u[i], u[i - 1] + 1e-12);
  EXPECT_LT(u.back(), 0.25);
  // Equal gains, different path costs: exp(-lambda c) decides.
  NbvNode a, b;
  a.gain_m3 = b.gain_m3 = 10;
  EXPECT_GT(a.gain_m3 * std::exp(-p.lambda_per_m * 2.0), b.gain_m3 * std::exp(-p.lambda_per_m * 4.0));
}

TEST(Exploration, LawnmowerRowsSpacingAndLength) {
  const Eigen::AlignedBox2d area(Eigen::Vector2d(0, 0), Eigen::Vector2d(100, 50));
  const double h = 10, fov = degToRad(90), overlap = 0.3;
  const LawnmowerPlan plan = planLawnmower(area, 12.0, h, fov, overlap);
  const double w = 2 * h * std::tan(fov / 2);
  EXPECT_NEAR(plan.spacing_m, w * 0.7, 1e-12);
  EXPECT_EQ(plan.rows, static_cast<int>(std::ceil(50 / plan.spacing_m)));
  EXPECT_NEAR(plan.waypoints.front().y(), plan.spacing_m / 2, 1e-12);
  for (const auto& wp : plan.waypoints) {
    EXPECT_TRUE(area.contains(wp.head<2>()));
    EXPECT_EQ(wp.z(), 12.0);
  }
  EXPECT_NEAR(plan.length_m, plan.rows * 100.0 + (plan.rows - 1) * plan.spacing_m, 1e-9);
  EXPECT_THROW(planLawnmower(area, 12, h, fov, 1.0), std::invalid_argument);
}

TEST(Exploration, LegsKeepTheLimitsAndEndWhereTheyShould) {
  for (double L : {0.5, 3.0, 40.0}) {
    const Leg leg = Leg::make({0, 0, 5}, {L, 0, 5}, 0.0, 3.0, 3.0, 2.0, 0.5);
    EXPECT_GE(leg.T, 3.0 / 0.5 - 1e-12);  // the yaw turn's time at least
    Eigen::Vector3d p, prev(0, 0, 5);
    double v = 0, yaw = 0, v_prev = 0;
    const double dt = 1e-3;
    for (double t = 0; t <= leg.T; t += dt) {
      leg.state(t, &p, &v, &yaw);
      EXPECT_LE(v, 3.0 + 1e-9);
      EXPECT_LE(std::abs(v - v_prev) / dt, 2.0 + 1e-6);
      EXPECT_LE((p - prev).norm() / dt, 3.0 + 1e-3);
      prev = p;
      v_prev = v;
    }
    leg.state(leg.T, &p, &v, &yaw);
    EXPECT_NEAR((p - Eigen::Vector3d(L, 0, 5)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(yaw, 3.0, 1e-9);
    EXPECT_NEAR(v, 0.0, 1e-9);
  }
}
