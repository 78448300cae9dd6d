// The landing planner (docs/planning.md sections 3-4): RRT* (OMPL) to an approach point above the site
// in the OctoMap, greedy line-of-sight pruning, a minimum-snap trajectory with optimised times, scaled to
// the limits, checked against the map and repaired; then the vertical descent.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/plan/min_snap.hpp>
#include <autoland/plan/occupancy.hpp>

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace autoland::plan {

struct PlannerParams {
  double uav_radius_m = 0.4;        // robot radius for the inflation
  double margin_m = 0.5;            // added to the radius: rho = radius + margin
  double approach_height_m = 2.0;   // h_a above the site
  double min_clearance_z_m = 1.0;   // the path stays this far above the map's lowest known cell
  double v_max_mps = 2.0;
  double a_max_mps2 = 2.0;
  double time_limit_s = 1.5;        // RRT* budget
  double rrt_range_m = 3.0;         // maximum edge
  double goal_bias = 0.05;
  int seed = 42;                    // OMPL's random seed (deterministic plans)
  bool unknown_blocked = true;      // unknown space blocks (landing policy)
  double box_margin_m = 5.0;        // the planning box around start and approach point
  double k_T = 500.0;               // time penalty of the time optimisation
  int max_repairs = 10;
  // The open sky a landing site needs: from the approach point up to this far above the site, no surface (a voxel at
  // occupancy 0.8 or more) on the column over it (a crown or eaves: docs/planning-impl.md, "Open sky"); 0: unchecked.
  double open_sky_m = 15.0;
  Eigen::Vector3d start_velocity = Eigen::Vector3d::Zero();      // measured in flight (rest: zero)
  Eigen::Vector3d start_acceleration = Eigen::Vector3d::Zero();  // measured in flight (rest: zero)
  // The scalar members (the start state is a measurement, not a parameter).
  static const ParamTable<PlannerParams>& table();
  void validate() const;
};

// A planning request that cannot be met: the message says why (one line), the kind which rule refused it (for
// whoever counts refusals: a campaign's records, docs/mission.md).
class PlanningError : public std::runtime_error {
 public:
  enum class Kind {
    kInvalidRequest,    // an empty map, a point not finite or outside the map's range
    kSiteBlocked,       // the site is inside an obstacle
    kSiteUnknown,       // the site is in unknown space
    kStartBlocked,      // the start is in or too close to an obstacle (or in unknown space)
    kApproachBlocked,   // the approach point above the site is blocked
    kSiteCovered,       // something occupied overhead: the site has no open sky (PlannerParams::open_sky_m)
    kGoalNearObstacle,  // a flight's goal within the UAV's inflation of an occupied cell
    kGoalUnknown,       // a flight's goal in or within the inflation of unknown space
    kNoPath,            // RRT* found no collision-free path within its budget
    kLimits,            // the velocity and acceleration limits cannot be met from the start state
  };
  PlanningError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// The kind's name, as records and reports write it: "invalid request", "site blocked", "site in unknown space",
// "start blocked", "approach point blocked", "site covered", "goal near an obstacle", "goal in unknown space", "RRT* budget",
// "limits".
const char* planningErrorKindName(PlanningError::Kind kind);

struct PlanResult {
  std::vector<Eigen::Vector3d> rrt_path;    // RRT* states, start to approach point
  std::vector<Eigen::Vector3d> waypoints;   // after pruning (and repairs), then the site
  Trajectory trajectory;                    // through the waypoints, descent included
  int repairs = 0;
  bool stop_and_go = false;                 // the fallback was needed
  double planning_s = 0.0;
  double rrt_s = 0.0;
};

PlanResult planLanding(const OccupancyMap& map, const Eigen::Vector3d& start_W, const Eigen::Vector3d& site_W,
                       const PlannerParams& params);

// Throws PlanningError (kSiteCovered) when a surface lies over the site: a voxel of occupancy 0.8 or more (seen
// occupied in more frames than free; a stereo mismatch hit once is at 0.7) on the vertical from the approach height to
// open_sky_m above the site. planLanding checks it; a landing checks it before it flies to look at a site.
void requireOpenSky(const OccupancyMap& map, const Eigen::Vector3d& site_W, const PlannerParams& params);

// A flight from start to goal (RRT*, pruning, minimum snap, repairs) that ends at rest at the goal, without the
// landing's descent: the confirmation's flight to its look point (docs/mission.md). Throws PlanningError.
PlanResult planFlight(const OccupancyMap& map, const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W,
                      const PlannerParams& params);

// The plan that flies first, then then (which starts where first ends, at rest: planFlight's end): its segments,
// paths and counters appended to first's. The landing with a stop at a look point (`plan --confirm`).
void appendPlan(PlanResult& first, const PlanResult& then);

// The RRT* search box: around start and approach point by box_margin_m, above the map's lowest known
// cell by min_clearance_z_m.
Eigen::AlignedBox3d planningBox(const OccupancyMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& approach,
                                const PlannerParams& params);

// OMPL seeds every generator from one process-wide sequence, which the first plan of a process starts at its
// PlannerParams::seed: a plan's draws depend on the generators the process made before it. After this call the next
// plan starts the sequence again, so that what follows (a whole mission) plans as it would in a fresh process (a
// campaign flies many missions in one).
void restartPlannerRandomness();
// RRT* alone (OMPL) between two points: the states of the solution; throws PlanningError when none.
std::vector<Eigen::Vector3d> planRrtStar(const OccupancyMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                         const PlannerParams& params, const Eigen::AlignedBox3d& box);
// Greedy line of sight: keeps the start, the needed corners and the goal.
std::vector<Eigen::Vector3d> pruneLineOfSight(const std::vector<Eigen::Vector3d>& path, const OccupancyMap& map,
                                              double rho_m, bool unknown_blocked);

// A rest-to-rest minimum-snap trajectory through the waypoints (times optimised, scaled to the limits),
// collision-checked in the map and repaired by inserting the midpoint of a colliding segment's straight
// line (up to max_repairs times), then the stop-and-go fallback. wps gains the inserted points.
Trajectory flyThrough(std::vector<Eigen::Vector3d>& wps, const OccupancyMap& map, const PlannerParams& params, int* repairs,
                      bool* stop_and_go);

// Sampled states every dt seconds, end included.
std::vector<TrajectoryState> sample(const Trajectory& trajectory, double dt_s);

}  // namespace autoland::plan
