#include <autoland/plan/planner.hpp>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <atomic>

namespace autoland::plan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const ParamTable<PlannerParams>& PlannerParams::table() {
  using P = PlannerParams;
  static const ParamTable<P> t = {
      {"uav_radius_m", "m", 1e-6, 50, "robot radius for the inflation", [](P& p) -> ParamRef { return &p.uav_radius_m; }},
      {"margin_m", "m", 0, 50, "added to the radius: rho = radius + margin", [](P& p) -> ParamRef { return &p.margin_m; }},
      {"approach_height_m", "m", 1e-6, 100, "h_a above the site", [](P& p) -> ParamRef { return &p.approach_height_m; }},
      {"min_clearance_z_m", "m", 0, 100, "the path stays this far above the map's lowest known cell",
       [](P& p) -> ParamRef { return &p.min_clearance_z_m; }},
      {"v_max_mps", "m/s", 1e-6, 50, "velocity limit", [](P& p) -> ParamRef { return &p.v_max_mps; }},
      {"a_max_mps2", "m/s^2", 1e-6, 100, "acceleration limit", [](P& p) -> ParamRef { return &p.a_max_mps2; }},
      {"time_limit_s", "s", 1e-6, 3600, "RRT* budget", [](P& p) -> ParamRef { return &p.time_limit_s; }},
      {"rrt_range_m", "m", 1e-6, 1e3, "longest RRT* edge", [](P& p) -> ParamRef { return &p.rrt_range_m; }},
      {"goal_bias", "", 0, 1, "RRT*'s goal bias", [](P& p) -> ParamRef { return &p.goal_bias; }},
      {"seed", "", 0, 2147483647, "OMPL's random seed (deterministic plans)", [](P& p) -> ParamRef { return &p.seed; }},
      {"unknown_blocked", "", 0, 1, "unknown space blocks (landing policy)", [](P& p) -> ParamRef { return &p.unknown_blocked; }},
      {"box_margin_m", "m", 0, 1e3, "the planning box around start and approach point", [](P& p) -> ParamRef { return &p.box_margin_m; }},
      {"k_T", "", 0, 1e9, "time penalty of the time optimisation", [](P& p) -> ParamRef { return &p.k_T; }},
      {"max_repairs", "", 0, 1000, "waypoints inserted before the stop-and-go fallback", [](P& p) -> ParamRef { return &p.max_repairs; }},
      {"open_sky_m", "m", 0, 1e3, "the vertical over a landing site free of surfaces (occupancy 0.8 or more) up to this height (0: unchecked)",
       [](P& p) -> ParamRef { return &p.open_sky_m; }},
  };
  return t;
}

void PlannerParams::validate() const {
  checkParams(*this, table(), "PlannerParams");
  if (!start_velocity.allFinite() || !start_acceleration.allFinite()) {
    throw std::invalid_argument("PlannerParams: the start velocity and acceleration must be finite");
  }
}

namespace {

Eigen::Vector3d toEigen(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

}  // namespace

namespace {
std::atomic<bool> restart_pending{true};  // the next plan restarts OMPL's seed sequence: a process's first, or after a restart
}  // namespace

void restartPlannerRandomness() { restart_pending = true; }

std::vector<Eigen::Vector3d> planRrtStar(const OccupancyMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                         const PlannerParams& p, const Eigen::AlignedBox3d& box) {
  if (restart_pending.exchange(false)) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(p.seed));  // restarts the sequence every generator's seed comes from
  }
  const double rho = p.uav_radius_m + p.margin_m;
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, box.min()[i]);
    bounds.setHigh(i, box.max()[i]);
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* s) { return map.pointValid(toEigen(s), rho, p.unknown_blocked); });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.25 / space->getMaximumExtent());
  ob::ScopedState<> s0(space), s1(space);
  for (int i = 0; i < 3; ++i) {
    s0[i] = start[i];
    s1[i] = goal[i];
  }
  ss.setStartAndGoalStates(s0, s1, 0.25);
  auto planner = std::make_shared<og::RRTstar>(ss.getSpaceInformation());
  planner->setRange(p.rrt_range_m);
  planner->setGoalBias(p.goal_bias);
  planner->setRewireFactor(1.1);
  ss.setPlanner(planner);
  ss.getProblemDefinition()->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation()));
  // An iteration budget (deterministic) with the time limit as a guard.
  const auto t0 = std::chrono::steady_clock::now();
  long iterations = 0;
  const long max_iterations = static_cast<long>(2000.0 * p.time_limit_s);
  const ob::PlannerTerminationCondition ptc([&] {
    return ++iterations > max_iterations ||
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > 4.0 * p.time_limit_s;
  });
  const ob::PlannerStatus status = ss.solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) throw PlanningError(PlanningError::Kind::kNoPath, "RRT* found no collision-free path within its budget");
  std::vector<Eigen::Vector3d> out;
  for (const ob::State* s : ss.getSolutionPath().getStates()) out.push_back(toEigen(s));
  return out;
}

std::vector<Eigen::Vector3d> pruneDense(const std::vector<Eigen::Vector3d>& path, const OccupancyMap& map, double rho,
                                        bool unknown_blocked);

std::vector<Eigen::Vector3d> pruneLineOfSight(const std::vector<Eigen::Vector3d>& path, const OccupancyMap& map, double rho,
                                              bool unknown_blocked) {
  if (path.size() <= 2) return path;
  // Densified first (steps of at most res / 2), so that the points kept can sit where the free space
  // turns, not only at the planner's states.
  std::vector<Eigen::Vector3d> dense{path.front()};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[k] - path[k - 1]).norm() / (0.5 * map.resolution()))));
    for (int i = 1; i <= n; ++i) dense.push_back(path[k - 1] + (path[k] - path[k - 1]) * (static_cast<double>(i) / n));
  }
  return pruneDense(dense, map, rho, unknown_blocked);
}

std::vector<Eigen::Vector3d> pruneDense(const std::vector<Eigen::Vector3d>& path, const OccupancyMap& map, double rho,
                                        bool unknown_blocked) {
  std::vector<Eigen::Vector3d> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !map.segmentValid(path[i], path[j], rho, unknown_blocked)) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

std::vector<TrajectoryState> sample(const Trajectory& tr, double dt) {
  std::vector<TrajectoryState> out;
  const double T = tr.duration();
  const int n = static_cast<int>(std::floor(T / dt + 1e-9));
  for (int i = 0; i <= n; ++i) out.push_back(tr.state(i * dt));
  if (out.empty() || out.back().t < T - 1e-9) out.push_back(tr.state(T));
  return out;
}

namespace {

// First segment whose samples collide, or -1.
int firstCollision(const Trajectory& tr, const OccupancyMap& map, double rho, bool unknown_blocked, double dt) {
  double t0 = 0;
  for (std::size_t k = 0; k < tr.segments.size(); ++k) {
    const double T = tr.segments[k].T;
    const int n = std::max(2, static_cast<int>(std::ceil(T / dt)));
    for (int i = 0; i <= n; ++i) {
      if (!map.pointValid(tr.state(t0 + T * i / n).p, rho, unknown_blocked)) return static_cast<int>(k);
    }
    t0 += T;
  }
  return -1;
}

Trajectory smooth(const std::vector<Eigen::Vector3d>& wps, const PlannerParams& p, bool stop, bool from_start) {
  MinSnapOptions o;
  o.stop_at_waypoints = stop;
  if (from_start) {
    o.start_velocity = p.start_velocity;
    o.start_acceleration = p.start_acceleration;
  }
  std::vector<double> T = initialTimes(wps, p.v_max_mps, p.a_max_mps2);
  if (!stop) {
    TimeOptions to;
    to.k_T = p.k_T;
    T = optimizeTimes(wps, T, to, o);
  }
  Trajectory tr = solveMinSnap(wps, T, o);
  const bool at_rest = o.start_velocity.isZero() && o.start_acceleration.isZero();
  if (at_rest) {
    scaleToLimits(tr, p.v_max_mps, p.a_max_mps2);  // stretching keeps a rest-to-rest solution optimal
    return tr;
  }
  // With a measured start the boundary derivatives must stay as measured: stretch the times and solve again.
  for (int it = 0; it < 20; ++it) {
    const double rv = tr.peak(1) / p.v_max_mps, ra = tr.peak(2) / p.a_max_mps2;
    if (rv <= 1.0 + 1e-3 && ra <= 1.0 + 1e-3) return tr;
    const double s = std::max({1.0, rv, std::sqrt(ra)}) * (1.0 + 1e-3);
    for (double& t : T) t *= s;
    tr = solveMinSnap(wps, T, o);
  }
  if (tr.peak(1) > p.v_max_mps * (1.0 + 1e-3) || tr.peak(2) > p.a_max_mps2 * (1.0 + 1e-3)) {
    throw PlanningError(PlanningError::Kind::kLimits, "the limits cannot be met from the measured start velocity and acceleration");
  }
  return tr;
}

}  // namespace

Trajectory flyThrough(std::vector<Eigen::Vector3d>& wps, const OccupancyMap& map, const PlannerParams& p, int* repairs,
                      bool* stop_and_go) {
  const double rho = p.uav_radius_m + p.margin_m;
  const double dt = 0.5 * map.resolution() / p.v_max_mps;
  int n = 0;
  bool fallback = false;
  Trajectory flight = smooth(wps, p, false, true);
  for (int hit = firstCollision(flight, map, rho, p.unknown_blocked, dt); hit >= 0;
       hit = firstCollision(flight, map, rho, p.unknown_blocked, dt)) {
    if (n >= p.max_repairs) {
      flight = smooth(wps, p, true, true);  // stop-and-go: exactly on the free straight segments
      fallback = true;
      break;
    }
    wps.insert(wps.begin() + hit + 1, 0.5 * (wps[hit] + wps[hit + 1]));
    flight = smooth(wps, p, false, true);
    ++n;
  }
  if (repairs) *repairs = n;
  if (stop_and_go) *stop_and_go = fallback;
  return flight;
}

Eigen::AlignedBox3d planningBox(const OccupancyMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& approach,
                                const PlannerParams& p) {
  Eigen::AlignedBox3d box;
  box.extend(start);
  box.extend(approach);
  box.min() -= Eigen::Vector3d::Constant(p.box_margin_m);
  box.max() += Eigen::Vector3d::Constant(p.box_margin_m);
  box.min().z() = std::max(box.min().z(), map.bounds().min().z() + p.min_clearance_z_m);
  return box;
}

namespace {

// "(x, y, z)" for the messages.
std::string pointText(const Eigen::Vector3d& v) {
  char b[128];
  std::snprintf(b, sizeof b, "(%g, %g, %g)", v.x(), v.y(), v.z());
  return std::string(b);
}

// Throws when the map's keys cannot hold the point (above: the point that much higher as well).
void requireRepresentable(const OccupancyMap& map, const char* what, const Eigen::Vector3d& q, double above_m) {
  if (map.representable(q) && map.representable(q + Eigen::Vector3d(0, 0, above_m))) return;
  throw PlanningError(PlanningError::Kind::kInvalidRequest, std::string("the ") + what + " " + pointText(q) + " is outside the range of the occupancy map (mapped: " +
                      pointText(map.bounds().min()) + " to " + pointText(map.bounds().max()) + ")");
}

// RRT* from start to goal in the planning box, pruned, through a minimum-snap trajectory (the checks on start
// and goal are the caller's).
PlanResult flightTo(const OccupancyMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const PlannerParams& p) {
  const double rho = p.uav_radius_m + p.margin_m;
  const Eigen::AlignedBox3d box = planningBox(map, start, goal, p);
  PlanResult r;
  const auto t_rrt = std::chrono::steady_clock::now();
  r.rrt_path = planRrtStar(map, start, goal, p, box);
  r.rrt_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_rrt).count();
  std::vector<Eigen::Vector3d> wps = pruneLineOfSight(r.rrt_path, map, rho, p.unknown_blocked);
  wps.back() = goal;
  r.trajectory = flyThrough(wps, map, p, &r.repairs, &r.stop_and_go);
  r.waypoints = wps;
  return r;
}

}  // namespace

const char* planningErrorKindName(PlanningError::Kind kind) {
  switch (kind) {
    case PlanningError::Kind::kInvalidRequest: return "invalid request";
    case PlanningError::Kind::kSiteBlocked: return "site blocked";
    case PlanningError::Kind::kSiteUnknown: return "site in unknown space";
    case PlanningError::Kind::kStartBlocked: return "start blocked";
    case PlanningError::Kind::kApproachBlocked: return "approach point blocked";
    case PlanningError::Kind::kSiteCovered: return "site covered";
    case PlanningError::Kind::kGoalNearObstacle: return "goal near an obstacle";
    case PlanningError::Kind::kGoalUnknown: return "goal in unknown space";
    case PlanningError::Kind::kNoPath: return "RRT* budget";
    case PlanningError::Kind::kLimits: return "limits";
  }
  return "invalid request";
}

void requireOpenSky(const OccupancyMap& map, const Eigen::Vector3d& site, const PlannerParams& p) {
  if (!(p.open_sky_m > p.approach_height_m) || map.empty()) return;
  // A surface seen again and again (a crown, eaves) is at OctoMap's upper clamp; a stereo mismatch hit once is at the
  // sensor's hit probability (0.7) and falls when later rays pass through it: only cells at 0.8 or more (two hits more
  // than misses) cover a site.
  constexpr double kSurfaceOccupancy = 0.8;
  const double top = std::min(site.z() + p.open_sky_m, map.bounds().max().z());
  for (double z = site.z() + p.approach_height_m; z <= top + 1e-9; z += 0.5 * map.resolution()) {
    const double occupancy = map.occupancy({site.x(), site.y(), z});
    if (occupancy >= kSurfaceOccupancy) {
      char b[160];
      std::snprintf(b, sizeof b, "the site is covered: occupied space %.1f m above it (a landing needs open sky up to %.1f m)",
                    z - site.z(), p.open_sky_m);
      throw PlanningError(PlanningError::Kind::kSiteCovered, b);
    }
  }
}

PlanResult planLanding(const OccupancyMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& site, const PlannerParams& p) {
  p.validate();
  const auto t0 = std::chrono::steady_clock::now();
  if (map.empty()) throw PlanningError(PlanningError::Kind::kInvalidRequest, "the occupancy map is empty");
  if (!start.allFinite() || !site.allFinite()) throw PlanningError(PlanningError::Kind::kInvalidRequest, "start and site must be finite");
  requireRepresentable(map, "start", start, p.approach_height_m);
  requireRepresentable(map, "site", site, p.approach_height_m);
  const double rho = p.uav_radius_m + p.margin_m, res = map.resolution();
  // The site lies on a surface, whose own voxel is occupied; the voxel checked is the one above it. One and
  // a half voxels up, not one: a surface at a voxel boundary (a roof at 6.0 m with 0.5 m voxels) has its
  // points on either side of it, and one voxel up would land in the surface's voxel.
  const Eigen::Vector3d above_site = site + Eigen::Vector3d(0, 0, 1.5 * res);
  if (map.cell(above_site) == OccupancyMap::Cell::kOccupied) throw PlanningError(PlanningError::Kind::kSiteBlocked, "the site is inside an obstacle");
  if (map.cell(above_site) == OccupancyMap::Cell::kUnknown && p.unknown_blocked) throw PlanningError(PlanningError::Kind::kSiteUnknown, "the site is in unknown space");
  if (!map.pointValid(start, rho, p.unknown_blocked)) throw PlanningError(PlanningError::Kind::kStartBlocked, "the start is inside or too close to an obstacle (or in unknown space)");
  const Eigen::Vector3d approach = site + Eigen::Vector3d(0, 0, p.approach_height_m);
  if (!map.pointValid(approach, rho, p.unknown_blocked)) throw PlanningError(PlanningError::Kind::kApproachBlocked, "the approach point above the site is blocked");
  requireOpenSky(map, site, p);
  PlanResult r = flightTo(map, start, approach, p);
  // The vertical, rest-to-rest descent from the approach point to the site.
  const Trajectory descent = smooth({approach, site}, p, true, false);
  r.trajectory.segments.insert(r.trajectory.segments.end(), descent.segments.begin(), descent.segments.end());
  r.trajectory.snap_cost += descent.snap_cost;
  r.waypoints.push_back(site);
  r.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void appendPlan(PlanResult& first, const PlanResult& then) {
  for (const auto& seg : then.trajectory.segments) first.trajectory.segments.push_back(seg);
  first.trajectory.snap_cost += then.trajectory.snap_cost;
  // then's first states are first's last (the same point): not twice.
  if (!then.rrt_path.empty()) first.rrt_path.insert(first.rrt_path.end(), then.rrt_path.begin() + 1, then.rrt_path.end());
  if (!then.waypoints.empty()) first.waypoints.insert(first.waypoints.end(), then.waypoints.begin() + 1, then.waypoints.end());
  first.repairs += then.repairs;
  first.stop_and_go = first.stop_and_go || then.stop_and_go;
  first.planning_s += then.planning_s;
  first.rrt_s += then.rrt_s;
}

PlanResult planFlight(const OccupancyMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const PlannerParams& p) {
  p.validate();
  const auto t0 = std::chrono::steady_clock::now();
  if (map.empty()) throw PlanningError(PlanningError::Kind::kInvalidRequest, "the occupancy map is empty");
  if (!start.allFinite() || !goal.allFinite()) throw PlanningError(PlanningError::Kind::kInvalidRequest, "start and goal must be finite");
  requireRepresentable(map, "start", start, 0.0);
  requireRepresentable(map, "goal", goal, 0.0);
  const double rho = p.uav_radius_m + p.margin_m;
  if (!map.pointValid(start, rho, p.unknown_blocked)) throw PlanningError(PlanningError::Kind::kStartBlocked, "the start is inside or too close to an obstacle (or in unknown space)");
  if (!map.pointValid(goal, rho, p.unknown_blocked)) {
    // Which of the two: an obstacle within the inflation, or (when unknown space blocks) unknown space.
    const double reach = rho + map.resolution() * std::sqrt(3.0) / 2.0;
    const double d = map.distanceToOccupied(goal, reach + map.resolution());
    char b[160];
    if (d <= reach) {
      std::snprintf(b, sizeof b, "the goal is %.2f m from an obstacle (the UAV needs %.2f m)", d, reach);
      throw PlanningError(PlanningError::Kind::kGoalNearObstacle, b);
    }
    std::snprintf(b, sizeof b, "the goal is in or within %.2f m of unknown space", reach);
    throw PlanningError(PlanningError::Kind::kGoalUnknown, b);
  }
  PlanResult r = flightTo(map, start, goal, p);
  r.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace autoland::plan
