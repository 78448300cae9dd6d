// The flight of one strategy (docs/mission.md): the exploration's legs at the job's speed, acceleration and yaw-rate
// limits, a camera frame at the job's rate into the OctoMap, the exploration grid, the detectors, the TSDF and the
// frame recorder; the battery and the situation that end the exploration; then the landing (landing.hpp) and the
// mesh. Flight orchestrates; each part is a file of its own. Internal to autoland::mission. Not thread-safe.
#pragma once

#include "page.hpp"
#include "sensors.hpp"

#include <autoland/base/rng.hpp>
#include <autoland/mission/mission.hpp>
#include <autoland/plan/exploration.hpp>
#include <autoland/plan/frontier.hpp>
#include <autoland/plan/min_snap.hpp>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

namespace autoland {
class Detector;
struct Cluster;
}
namespace autoland::io {
class SequenceSites;
struct SitesDocument;
}  // namespace autoland::io

namespace autoland::mission {

struct World;
class FrameRecorder;
class TsdfMesh;
struct LandingLog;
struct SiteView;

// The wall clock of the timings.
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0);
// v with one decimal (printf's %.1f), as the notes of mission.json write numbers.
std::string oneDecimal(double v);

// Energy in hover-seconds: hovering costs 1 per second, full speed (the job's v_max) 1.2.
class Battery {
 public:
  // The capacity: job.battery_s, or by default the budget (half of it in the low-battery situation) plus the
  // reserve to land from the far corner of the box (its horizontal diagonal away, its height above), so that only the
  // low-battery situation lands early.
  Battery(const MissionJob& job, const Eigen::AlignedBox3d& box);
  void drain(double dt_s, double speed_mps);
  // The reserve to fly from p to the site at half the top speed and descend, and with descend-and-confirm
  // (MissionJob::confirm) its stages (one for each halving of the height above the site down to kConfirmFloorM,
  // kStageS each: a turn of up to half a revolution at the yaw-rate limit, the flight down, the look) and its looks
  // at the confirmation height; with 50 % margin.
  double reserveFor(const Eigen::Vector3d& p_W, const Eigen::Vector3d& site_W) const;
  // The same without the margin: what flying there, confirming and landing is expected to cost.
  double costFor(const Eigen::Vector3d& p_W, const Eigen::Vector3d& site_W) const;
  static constexpr double kConfirmFloorM = 1.5, kStageS = 10.0, kMargin = 1.5;
  double charge() const { return charge_; }
  double capacity() const { return capacity_; }
  double left() const { return charge_ / capacity_; }  // the share of the capacity

 private:
  double cost_s(double distance_m, double above_m) const;
  double v_max_mps_;
  bool confirm_;
  double confirm_looks_s_;
  double charge_;
  double capacity_;
};

// Why the exploration ends at time t with the UAV at p, or "" while it goes on: the lost link at half the budget
// (MissionJob::situation), or the battery down to the reserve to reach target (the best cluster so far, else the
// start) and land.
std::string situationStop(const MissionJob& job, double t_s, const Battery& battery, const Eigen::Vector3d& p_W,
                          const Eigen::Vector3d& target_W);

// Where the flight's wall time went (mission.json's "timing").
struct FlightTimers {
  double render_ms = 0, map_ms = 0, detect_ms = 0, tsdf_ms = 0;  // over every exploration frame
  std::vector<double> nbv_ms;                                     // each next-best-view (or frontier tour) replan's
  double landing_planning_s = 0;                                  // the landing, its descent included
  double descent_views_ms = 0;                                    // the views of the descent, into the map only
  double site_look_planning_s = 0;                                // the landing objective's planned ways down and back
};

// The true surface the frames saw, for the mesh's completeness: points 5 cm apart at most once.
class SeenSurface {
 public:
  // Every 8th pixel of the exact depth within max_range_m.
  void add(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, double max_range_m);
  const std::vector<Eigen::Vector3f>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector3f> points_;
  std::unordered_set<std::int64_t> keys_;
};

class Flight {
 public:
  // w and job outlive the flight. Writes into dir (the frames' dataset.json, with job.save_frames, at once).
  Flight(const World& w, const MissionJob& job, const std::string& strategy, const std::filesystem::path& dir);
  ~Flight();
  Flight(const Flight&) = delete;
  Flight& operator=(const Flight&) = delete;

  // Explores, lands, builds the mesh; writes sites.json (and one per further method) and the mesh files.
  FlownStrategy run();

  // What mission.json says of the flight once run.
  const nlohmann::ordered_json& landingJson() const { return landing_json_; }
  const nlohmann::ordered_json& meshJson() const { return mesh_json_; }
  const FlightTimers& timers() const { return timers_; }
  const std::string& stopReason() const { return stop_reason_; }
  const std::string& note() const { return note_; }
  bool explorationFinished() const { return exploration_finished_; }
  int frames() const { return frames_; }
  int descentViews() const { return mapped_views_; }
  int collisions() const { return collisions_; }

  // What the landing flies with (landing.cpp).
  const Eigen::Vector3d& position() const { return pos_; }
  double yaw() const { return yaw_; }
  double time() const { return t_; }
  double pathLength() const { return path_m_; }
  const Battery& battery() const { return battery_; }
  const plan::OccupancyMap& map() const { return map_; }
  const Sensors& sensors() const { return sensors_; }
  // Flies the sampled states (at the camera rate) up to index last: the path, the battery and the clock, ending
  // there. The camera keeps running: each state's view (or, with the job's descent_view_hz, one every 1 / that many
  // seconds and the last state's) goes into the map (not to the detectors), so that the air
  // the UAV descends into is known by the time it plans the next, lower look point. (With stereo depth each view is
  // a stereo render and SGBM: in cli.mission.city_stereo's low stereo mission 156 views, 52 s of its 103 s wall. A
  // view every 1.5 m instead, 38 views, landed 1 of the 3 rubble-field missions of scripts/stereo-missions.sh that
  // every view landed; docs/results.md.) A state closer than 0.6 m to the site may touch it.
  void flyStates(const std::vector<plan::TrajectoryState>& states, std::size_t last, const Eigen::Vector3d& site_W);
  // Stands at p and turns to yaw, which costs its time at the yaw-rate limit.
  void standTurned(const Eigen::Vector3d& p_W, double yaw);
  // One view from where the UAV stands, into the map, detected by the landing method (the first of the job's).
  SiteView viewSite();
  // Hovers where it stands for dt_s: the clock and the battery.
  void hover(double dt_s);
  // Flies the landing's sampled states to the touchdown at the site: the path and the battery (at half the top
  // speed for duration_s). The clock and the position stay where the landing began.
  void flyTouchdown(const std::vector<plan::TrajectoryState>& states, double duration_s, const Eigen::Vector3d& site_W);

 private:
  // The exploration's next goal: the next-best-view planner's first node, the lawn-mower's next row end; false
  // when the exploration is finished.
  bool nextBestView(std::vector<plan::NbvNode>& carry, Eigen::Vector3d* to, double* to_yaw);
  bool nextRowEnd(const plan::LawnmowerPlan& mower, std::size_t& next, Eigen::Vector3d* to, double* to_yaw) const;
  void explore();
  // Frontier exploration (plan/frontier.hpp): the tour replanned every FrontierParams::replan_s, flown without
  // stopping; frames at the camera rate.
  void exploreFrontier();
  // One step of the frontier follower: the path, the battery, the clock; a frame when one is due.
  void frontierStep(plan::Follower& f, double step_s, const Eigen::Vector3d& target, bool stop);
  // The landing objective's next look (frontier): the landing method's most promising unresolved site
  // (plan::pickProposal) and the point at the confirmation height from which the camera sees it, toward it from
  // where the UAV is. Flown straight when the map knows that segment free (path empty), else on the flight planner's
  // path (path; at most one planned a call); false when there is none (a site refused is not proposed again).
  bool nextSiteLook(Eigen::Vector3d* look, Eigen::Vector3d* site, std::vector<plan::TrajectoryState>* path);
  // Flies the follower to the look point (or the planned path there, its views into the map only) and hovers there
  // FrontierParams::site_looks frames turned toward the site, then climbs back to the flight height: straight up
  // when the map knows that air free, else the way it came down (straight), or a planned path to the last exploration
  // frame at the flight height (none found: the exploration stops, to land from there). Frames at the camera rate.
  void flySiteLook(plan::Follower& f, const Eigen::Vector3d& look, const Eigen::Vector3d& site,
                   const std::vector<plan::TrajectoryState>& path);
  // The landing objective's site tried (tryLanding) once the exploration stopped for it; true when it touched down.
  // Else the site is not taken again.
  bool tryObjectiveSite();
  // The landing planner's flight from where the UAV is to `to`, sampled at the camera rate; plan::PlanningError when
  // none is found.
  std::vector<plan::TrajectoryState> plannedStates(const Eigen::Vector3d& to) const;
  // After a try that did not land: back to the flight height (a planned path) so that the exploration can go on; false
  // when the budget, the battery or the link says land now, or no path up is found.
  bool resumeExploration();
  // After each exploration frame: the first site the landing method resolves safe (StrategyResult::t_first_safe_s);
  // with the landing objective, the first such site the landing planner can reach from where the UAV is ends the
  // exploration.
  void checkFirstSafe(double t, const std::vector<Cluster>& clusters);
  // Flies a leg; frames at the camera rate (the next one due after the last).
  void fly(const plan::Leg& leg);
  void checkSituation();
  // One exploration frame at time t from p at yaw: the map, the detectors, the mesh, the recorder, the series.
  void capture(double t, const Eigen::Vector3d& p, double yaw);
  void addSeriesPoint(double t);
  // A view's depth into the OctoMap and the exploration grid, every stride-th pixel per axis of camera's image
  // (the full camera and map_stride, or the map's rays already subsampled and 1); the air around the UAV at p is free.
  void integrateView(const cv::Mat& depth, const PinholeCamera& camera, int stride, const Eigen::Isometry3d& T_W_C,
                     const Eigen::Vector3d& p);
  // The view from p at the UAV's yaw, into the map only. Exact depth is rendered at the map's rays alone (the
  // pixels integrateView would take of a full render, and their depths, the same); stereo needs both full images.
  void mapView(const Eigen::Vector3d& p);
  // The clusters' sites files; the landing method's document.
  const io::SitesDocument& finishSites();
  void land();
  void finishSeries();
  void buildMesh();

  const World& w_;
  const MissionJob& job_;
  std::filesystem::path dir_;
  Sensors sensors_;
  plan::OccupancyMap map_;
  plan::ExplorationGrid grid_;
  SplitMix64 rng_;
  Battery battery_;
  std::vector<std::unique_ptr<Detector>> detectors_;  // the job's methods, the landing's first
  std::vector<std::unique_ptr<io::SequenceSites>> sequences_;
  std::unique_ptr<TsdfMesh> tsdf_;
  SeenSurface seen_;
  std::unique_ptr<FrameRecorder> recorder_;
  FlownStrategy r_;
  std::vector<Eigen::Vector3d> path_;
  Eigen::Vector3d pos_;
  Eigen::Vector3d last_high_;  // the last exploration frame's position at the flight height
  double yaw_ = 0.0, t_ = 0.0, next_frame_t_ = 0.0, path_m_ = 0.0, u0_ = 0.0;
  bool stop_ = false, exploration_finished_ = false;
  std::string stop_reason_, note_;
  int frames_ = 0, collisions_ = 0, confirmations_ = 0, mapped_views_ = 0;
  std::optional<Eigen::Vector3d> best_cluster_;
  std::optional<Eigen::Vector3d> first_safe_;  // the landing objective's site: resolved safe, and the planner reaches it
  std::vector<Eigen::Vector3d> unplannable_;   // sites resolved safe that the landing planner could not reach
  std::string first_safe_why_;
  std::unique_ptr<LandingLog> log_;            // the landing's tries, the landing objective's among them
  plan::LawnmowerPlan mower_;                  // the lawn-mower's rows, and the next row end to fly to
  std::size_t next_wp_ = 0;
  std::vector<Eigen::Vector3d> looked_;        // the sites the landing objective looked at (or the map refused)
  FlightTimers timers_;
  nlohmann::ordered_json landing_json_ = nlohmann::ordered_json::object(), mesh_json_ = nlohmann::ordered_json::object();
};

}  // namespace autoland::mission
