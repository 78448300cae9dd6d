// RRT* alone (its path flown stop-and-go) against the joint method (RRT*, line-of-sight pruning,
// minimum-snap with optimised times), as the paper compares them: planning time, path length, flight
// time and snap cost on the same map. Run: build/dev/libautoland/bench/plan_bench
#include <autoland/core/pose.hpp>
#include <autoland/plan/planner.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <benchmark/benchmark.h>

namespace autoland::plan {
namespace {

const OccupancyMap& map() {
  static const OccupancyMap m = [] {
    sim::AnalyticWorld world = sim::AnalyticWorld::named("ground", 1);
    world.addBox({-3, -3, -0.5}, {3, 3, 6}, SemanticClass::kHouses);
    world.addBox({-10, -1, -0.5}, {-7, 1, 12}, SemanticClass::kHouses);
    OccupancyMap om(0.5);
    const PinholeCamera cam = PinholeCamera::defaultCamera();
    for (double x : {-16.0, -12.0, -8.0, -4.0, 0.0}) {
      for (double tilt : {0.0, 30.0}) {
        const Eigen::Isometry3d T = cameraPoseFromMount({x, 0.0, 18.0}, degToRad(tilt), 0.0);
        om.integrate(world.render(cam, T).depth_m, cam, T, 60.0, 2);
      }
    }
    return om;
  }();
  return m;
}

const Eigen::Vector3d kStart(-16, 0, 14), kSite(0, 0, 6);

double pathLength(const Trajectory& tr) {
  double L = 0;
  const auto s = sample(tr, 0.01);
  for (std::size_t i = 1; i < s.size(); ++i) L += (s[i].p - s[i - 1].p).norm();
  return L;
}

void report(benchmark::State& state, const Trajectory& tr) {
  state.counters["path_m"] = pathLength(tr);
  state.counters["flight_s"] = tr.duration();
  state.counters["snap_cost"] = tr.snap_cost;
  state.counters["peak_v"] = tr.peak(1);
}

// The same UAV for both.
PlannerParams benchParams() {
  PlannerParams p;
  p.uav_radius_m = 0.4;
  p.margin_m = 0.3;
  return p;
}

void BM_RrtStarAlone_StopAndGo(benchmark::State& state) {
  const PlannerParams p = benchParams();
  map();
  Trajectory tr;
  for (auto _ : state) {
    const Eigen::Vector3d approach = kSite + Eigen::Vector3d(0, 0, p.approach_height_m);
    std::vector<Eigen::Vector3d> path = planRrtStar(map(), kStart, approach, p, planningBox(map(), kStart, approach, p));
    path.push_back(kSite);
    MinSnapOptions o;
    o.stop_at_waypoints = true;
    tr = solveMinSnap(path, initialTimes(path, p.v_max_mps, p.a_max_mps2), o);
    scaleToLimits(tr, p.v_max_mps, p.a_max_mps2);
  }
  report(state, tr);
}
BENCHMARK(BM_RrtStarAlone_StopAndGo)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Joint_RrtStarPruneMinSnap(benchmark::State& state) {
  const PlannerParams p = benchParams();
  map();
  PlanResult r;
  for (auto _ : state) r = planLanding(map(), kStart, kSite, p);
  report(state, r.trajectory);
  state.counters["waypoints"] = static_cast<double>(r.waypoints.size());
}
BENCHMARK(BM_Joint_RrtStarPruneMinSnap)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace autoland::plan

BENCHMARK_MAIN();
