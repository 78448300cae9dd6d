// `autoland plan`: an OctoMap from a dataset's depth frames, a landing trajectory to a site (given, or
// chosen from a detector's sites.json), and its files: trajectory.json, waypoints.csv, plan.png.
#pragma once

#include <autoland/plan/planner.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>

namespace autoland::jobs {

struct PlanJob {
  std::filesystem::path dataset;
  std::string scene;                       // default: the first scene
  std::optional<Eigen::Vector3d> site_W;   // or from_sites
  std::filesystem::path from_sites;        // sites.json of autoland detect
  std::string mode = "planned";            // planned | low-battery | lost-link (with from_sites)
  std::optional<Eigen::Vector3d> start_W;  // default: the last frame's camera position
  std::filesystem::path out;
  double resolution_m = 0.5;
  double max_range_m = 40.0;
  // Known free around every frame's camera position (the volume the UAV flew through); at least the
  // planner's inflation rho + res sqrt(3)/2 (1.33 m by default) so that a start there is valid.
  double clear_radius_m = 2.0;
  plan::PlannerParams params;
  // Descend and confirm (docs/mission.md): the trajectory passes the point above the site from which the
  // dataset's sensor resolves the footprint (confirmationHeight with the rig, or the depth's noise, and the last
  // frame's tilt), where the UAV is to detect again before it descends; trajectory.json's `confirm` says where.
  bool confirm = true;
};

struct PlanSummary {
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), site = Eigen::Vector3d::Zero();
  plan::PlanResult result;
  double length_m = 0.0;
  std::size_t frames = 0;
  double confirm_height_m = 0.0;  // 0: no confirmation planned
};

// Throws IoError, std::invalid_argument or plan::PlanningError with one line.
PlanSummary runPlanJob(const PlanJob& job);

}  // namespace autoland::jobs
