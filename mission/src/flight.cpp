#include "flight.hpp"

#include "frame_recorder.hpp"
#include "landing.hpp"
#include "mesh.hpp"
#include "world.hpp"

#include <autoland/base/files.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/sites_json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace autoland::mission {

namespace fs = std::filesystem;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string oneDecimal(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

Battery::Battery(const MissionJob& job, const Eigen::AlignedBox3d& box)
    : v_max_mps_(job.v_max_mps), confirm_(job.confirm), confirm_looks_s_(job.confirm_looks / job.rate_hz) {
  const double reserve = kMargin * cost_s(box.sizes().head<2>().norm(), box.sizes().z());
  charge_ = job.battery_s > 0 ? job.battery_s : (job.situation == "low-battery" ? 0.5 : 1.2) * job.duration_s + reserve;
  capacity_ = charge_;
}

void Battery::drain(double dt_s, double speed_mps) {
  const double s = speed_mps / v_max_mps_;
  charge_ -= dt_s * (1.0 + 0.2 * s * s);
}

double Battery::reserveFor(const Eigen::Vector3d& p_W, const Eigen::Vector3d& site_W) const {
  return kMargin * costFor(p_W, site_W);
}

double Battery::costFor(const Eigen::Vector3d& p_W, const Eigen::Vector3d& site_W) const {
  return cost_s((site_W - p_W).norm(), p_W.z() - site_W.z());
}

double Battery::cost_s(double distance_m, double above_m) const {
  double confirm_s = 0.0;
  if (confirm_) confirm_s = std::ceil(std::log2(std::max(kConfirmFloorM, above_m) / kConfirmFloorM)) * kStageS + confirm_looks_s_;
  return distance_m / (0.5 * v_max_mps_) + 10.0 + confirm_s;
}

std::string situationStop(const MissionJob& job, double t_s, const Battery& battery, const Eigen::Vector3d& p_W,
                          const Eigen::Vector3d& target_W) {
  if (job.situation == "lost-link" && t_s >= 0.5 * job.duration_s) {
    return "the link was lost at t = " + oneDecimal(t_s) + " s (half the budget): land at the safe cluster closest to the remote station";
  }
  if (battery.charge() <= battery.reserveFor(p_W, target_W)) {
    return "battery at " + oneDecimal(100.0 * battery.charge() / battery.capacity()) + " %, the reserve to land: land now";
  }
  return "";
}

void SeenSurface::add(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, double max_range_m) {
  for (int v = 4; v < depth_m.rows; v += 8) {
    for (int u = 4; u < depth_m.cols; u += 8) {
      const float z = depth_m.at<float>(v, u);
      if (!(z > 0) || z > max_range_m) continue;
      const Eigen::Vector3d q = T_W_C * camera.backProject(u, v, z);
      const std::int64_t key = (static_cast<std::int64_t>(std::floor(q.x() / 0.05)) * 73856093) ^
                               (static_cast<std::int64_t>(std::floor(q.y() / 0.05)) * 19349663) ^
                               (static_cast<std::int64_t>(std::floor(q.z() / 0.05)) * 83492791);
      if (keys_.insert(key).second) points_.push_back(q.cast<float>());
    }
  }
}

namespace {

// The job's methods, each with the preset it runs: the job's for the first, on stereo depth a method's stereo
// preset unless another is asked for (docs/mission.md), in the low-battery situation the emergency preset.
void makeDetectors(const MissionJob& job, const std::string& scene_id, std::vector<std::unique_ptr<Detector>>& detectors,
                   std::vector<std::unique_ptr<io::SequenceSites>>& sequences) {
  const auto& reg = detectors::registry();
  for (const std::string& m : job.methods) {
    DetectorConfig config;
    if (&m == &job.methods.front()) config.preset = job.preset;
    const auto& presets = reg.info(m).presets;
    if (config.preset.empty() && job.depth == "stereo" && std::find(presets.begin(), presets.end(), "stereo") != presets.end()) {
      config.preset = "stereo";
    }
    if (job.situation == "low-battery") config.preset = reg.info(m).emergency_preset;
    detectors.push_back(reg.create(m, config));
    sequences.push_back(std::make_unique<io::SequenceSites>(*detectors.back(), config.preset, scene_id, job.depth, "truth"));
  }
}

}  // namespace

Flight::Flight(const World& w, const MissionJob& job, const std::string& strategy, const fs::path& dir)
    : w_(w), job_(job), dir_(dir), sensors_(job), map_(0.5), grid_(w.box, 0.5),
      rng_(job.seed * 0x2545F4914F6CDD1Dull + (strategy == "nbv" ? 1 : 2)), battery_(job, w.box) {
  r_.result.strategy = strategy;
  r_.result.dir = dir;
  log_ = std::make_unique<LandingLog>();
  map_.trackChanges(true);
  grid_.setMeasured([&w](const Eigen::Vector3d& c) { return w.measured(c); });
  u0_ = grid_.unknownVolume();
  makeDetectors(job, w.scene_id, detectors_, sequences_);
  if (job.mesh) tsdf_ = std::make_unique<TsdfMesh>(0.1, 0.3, job.max_range_m);
  if (job.save_frames) {
    recorder_ = std::make_unique<FrameRecorder>(dir / "frames", sensors_.cam.camera, framesSensor(sensors_),
                                                framesDescription(job, strategy), w.scene_id, w.scene_json);
  }
  pos_ = w.start;
  last_high_ = w.start;
  map_.clearSphere(pos_, job.clear_radius_m);
  grid_.update(map_);
}

Flight::~Flight() = default;

FlownStrategy Flight::run() {
  const auto t_wall = Clock::now();
  capture(0.0, pos_, yaw_);
  explore();
  // The landing objective's site: tried at once; when that try fails, the exploration goes on from where it ended.
  while (first_safe_ && !tryObjectiveSite() && resumeExploration()) explore();
  r_.result.wall_s = secondsSince(t_wall);
  land();
  finishSeries();
  if (job_.mesh) buildMesh();
  r_.result.wall_s = secondsSince(t_wall);
  return std::move(r_);
}

bool Flight::tryObjectiveSite() {
  const LandingTarget target{*first_safe_, "the landing objective's site (" + first_safe_why_ + ")"};
  if (tryLanding(*this, w_, job_, target, *log_, r_)) return true;
  unplannable_.push_back(*first_safe_);
  first_safe_.reset();
  return false;
}

std::vector<plan::TrajectoryState> Flight::plannedStates(const Eigen::Vector3d& to) const {
  return plan::sample(plan::planFlight(map_, pos_, to, landingPlanner(job_)).trajectory, 1.0 / job_.rate_hz);
}

bool Flight::resumeExploration() {
  stop_ = false;
  stop_reason_.clear();
  if (next_wp_ > 0) --next_wp_;  // the lawn-mower's row end it was flying to when the exploration stopped
  if (t_ >= job_.duration_s) return false;
  checkSituation();
  if (stop_) return false;
  // Back to the flight height first, on a planned path to the last exploration frame there (air the map knows free).
  const Eigen::Vector3d up = last_high_;
  if ((up - pos_).norm() < 0.1) return true;
  try {
    const auto states = plannedStates(up);
    flyStates(states, states.size() - 1, up);
  } catch (const plan::PlanningError&) {
    return false;  // the landing goes on to the clusters from here
  }
  next_frame_t_ = std::max(next_frame_t_, t_);
  return t_ < job_.duration_s;
}

bool Flight::nextBestView(std::vector<plan::NbvNode>& carry, Eigen::Vector3d* to, double* to_yaw) {
  const auto t_plan = Clock::now();
  const plan::NbvResult nr = plan::planNextBestView(grid_, sensors_.cam, pos_, yaw_, job_.nbv, rng_, carry);
  timers_.nbv_ms.push_back(1e3 * secondsSince(t_plan));
  if (nr.finished || !nr.next) return false;
  carry.clear();
  for (std::size_t k = 2; k < nr.best_branch.size(); ++k) carry.push_back(nr.tree[static_cast<std::size_t>(nr.best_branch[k])]);
  *to = nr.next->p;
  *to_yaw = nr.next->yaw;
  return true;
}

bool Flight::nextRowEnd(const plan::LawnmowerPlan& mower, std::size_t& next, Eigen::Vector3d* to, double* to_yaw) const {
  if (next >= mower.waypoints.size()) return false;
  *to = mower.waypoints[next++];
  const Eigen::Vector3d d = *to - pos_;
  if (d.head<2>().norm() > 1e-6) *to_yaw = std::atan2(d.y(), d.x());
  return true;
}

void Flight::exploreFrontier() {
  const plan::FrontierParams& fp = job_.frontier;
  const PinholeCamera& cam = sensors_.cam.camera;
  const double narrow = std::min(cam.width * 0.5 / cam.fx, cam.height * 0.5 / cam.fy);
  const double footprint = 2.0 * (w_.fly_z - w_.ground_z) * narrow;
  const double side = std::min(w_.box.sizes().x(), w_.box.sizes().y());
  if (side < footprint) {
    throw std::invalid_argument("the mission box (" + oneDecimal(side) + " m across) is smaller than the camera's footprint at the flight height (" +
                                oneDecimal(footprint) + " m): one view sees it all; a lower --altitude-m or a larger scene");
  }
  const double tile = fp.tile_m > 0.0 ? fp.tile_m : std::max(1.0, 0.5 * footprint);
  grid_.trackChanges(true);
  plan::FrontierMap frontier(grid_, tile, w_.fly_z - fp.blind_m);
  const double tilt = sensors_.cam.tilt_rad;
  grid_.takeChanged();
  note_ = "frontier: tiles of " + oneDecimal(tile) + " m";
  plan::Follower f;
  f.p = pos_;
  f.yaw = yaw_;
  std::unordered_set<std::int64_t> dropped;  // tiles visited fp.visits times with the cluster still there
  std::unordered_map<std::int64_t, int> visits;
  std::unordered_map<std::int64_t, double> resting;  // until when a visited tile waits
  const double period = 1.0 / job_.rate_hz, dt = std::min(0.05, period);
  double next_plan = t_;
  Eigen::Vector3d target = pos_;
  std::int64_t target_tile = 0;
  bool last = false, have_target = false;
  while (t_ < job_.duration_s && !stop_) {
    if (t_ >= next_plan - 1e-9) {
      const auto t_plan = Clock::now();
      Eigen::Vector3d look, site;
      std::vector<plan::TrajectoryState> way;
      const double planned_s = timers_.site_look_planning_s;  // a way down planned is timed apart from the replan
      const auto replan_ms = [&] { return 1e3 * (secondsSince(t_plan) - (timers_.site_look_planning_s - planned_s)); };
      if (job_.objective == "landing" && nextSiteLook(&look, &site, &way)) {  // a look from low first, then the tour again
        timers_.nbv_ms.push_back(replan_ms());
        flySiteLook(f, look, site, way);
        next_plan = t_;
        have_target = false;
        continue;
      }
      frontier.update(grid_, grid_.takeChanged());
      std::vector<plan::FrontierCluster> clusters = frontier.clusters(grid_, fp.min_cluster_cells, w_.fly_z, 0.0);
      clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                    [&](const plan::FrontierCluster& c) {
                                      const auto r = resting.find(c.tile);
                                      return dropped.count(c.tile) != 0 || (r != resting.end() && r->second > t_);
                                    }),
                     clusters.end());
      std::vector<Eigen::Vector3d> points;
      for (const auto& c : clusters) points.push_back(c.viewpoint);
      std::vector<int> order = plan::planTour(pos_, points, fp.exact_tour_max);
      if (fp.commit && have_target) {  // the viewpoint flown to stays first while its cluster is there
        const auto kept = std::find_if(order.begin(), order.end(), [&](int k) { return clusters[static_cast<std::size_t>(k)].tile == target_tile; });
        if (kept != order.end()) std::rotate(order.begin(), kept, kept + 1);
      }
      timers_.nbv_ms.push_back(replan_ms());
      if (order.empty()) {  // no frontier left: the exploration is over (the landing starts from here)
        exploration_finished_ = true;
        break;
      }
      // The camera looks ahead by its tilt: stop short of the cluster's centroid so that the view's centre meets it.
      const plan::FrontierCluster& c = clusters[static_cast<std::size_t>(order[0])];
      target = c.viewpoint;
      const Eigen::Vector2d along = (c.viewpoint - pos_).head<2>();
      if (along.norm() > 1e-6) target.head<2>() -= along.normalized() * std::min(along.norm(), (w_.fly_z - c.centroid.z()) * std::tan(tilt));
      target_tile = c.tile;
      have_target = true;
      last = order.size() == 1;
      next_plan += fp.replan_s;
    }
    if ((target - f.p).head<2>().norm() < fp.reached_m) {  // a visit: the tile rests, and is dropped after its last
      if (++visits[target_tile] >= fp.visits) dropped.insert(target_tile);
      have_target = false;
      resting[target_tile] = t_ + fp.rest_s;
      next_plan = t_;
      continue;
    }
    frontierStep(f, std::max(1e-6, std::min({dt, next_plan - t_, next_frame_t_ - t_})), target, last);
  }
  // To rest where the braking ends (the landing starts from rest), the air around the UAV free as at a leg's end.
  const Eigen::Vector3d rest = f.p + f.v * (f.v.norm() / (2.0 * job_.a_max_mps2));
  for (int k = 0; k < 400 && f.v.norm() > 1e-3 && t_ < job_.duration_s && !stop_; ++k) {
    frontierStep(f, std::min(dt, std::max(1e-6, next_frame_t_ - t_)), rest, true);
  }
  map_.clearSphere(pos_, job_.clear_radius_m);
  grid_.update(map_);
}

void Flight::frontierStep(plan::Follower& f, double step, const Eigen::Vector3d& target, bool stop) {
  const double period = 1.0 / job_.rate_hz;
  if (t_ >= next_frame_t_ - 1e-9) {  // a frame due where the UAV is (the first one, at the start)
    capture(t_, pos_, yaw_);
    next_frame_t_ += period;
    checkSituation();
    return;
  }
  const Eigen::Vector3d prev = f.p;
  f.step(step, target, stop, job_.v_max_mps, job_.a_max_mps2, job_.yaw_rate_max_rps);
  path_m_ += (f.p - prev).norm();
  battery_.drain(step, f.v.norm());
  t_ += step;
  pos_ = f.p;
  yaw_ = f.yaw;
  if (t_ >= next_frame_t_ - 1e-9) {
    capture(t_, pos_, yaw_);
    next_frame_t_ += period;
    checkSituation();
  }
}

bool Flight::nextSiteLook(Eigen::Vector3d* look, Eigen::Vector3d* site, std::vector<plan::TrajectoryState>* path) {
  const plan::FrontierParams& fp = job_.frontier;
  std::vector<plan::SiteProposal> proposals;
  for (const Site& s : sequences_.front()->sites().sites()) {
    if (s.state == SiteState::kUnresolved || (s.state == SiteState::kFrame && !s.resolved)) proposals.push_back({s.p_W, s.score});
  }
  path->clear();
  const Eigen::AlignedBox2d area(w_.box.min().head<2>(), w_.box.max().head<2>());
  bool planned = false;  // at most one planned way down a call: RRT* costs what twenty straight checks do not
  for (int tries = 0; tries < 20; ++tries) {
    const int k = plan::pickProposal(pos_, proposals, looked_, fp.site_min_value, job_.v_max_mps, fp.site_seen_m);
    if (k < 0) return false;
    *site = proposals[static_cast<std::size_t>(k)].p_W;
    looked_.push_back(*site);
    const Eigen::Vector2d to = (*site - pos_).head<2>();
    const double yaw = to.norm() > 0.1 ? std::atan2(to.y(), to.x()) : yaw_;
    const double h = std::clamp(w_.fly_z - site->z(), 0.0, sensors_.confirmHeight());
    *look = lookPoint(*site, h, yaw, sensors_.cam.tilt_rad);
    if (!area.contains(look->head<2>())) continue;
    if (map_.segmentValid(pos_, *look, job_.planner.uav_radius_m, true)) return true;
    if (!planned && map_.pointValid(*look, job_.planner.uav_radius_m, true)) {  // no straight way: the planner's
      planned = true;
      const auto t0 = Clock::now();
      try {
        *path = plannedStates(*look);
      } catch (const plan::PlanningError&) {
        path->clear();
      }
      timers_.site_look_planning_s += secondsSince(t0);
      if (!path->empty()) return true;
    }
    ++r_.result.site_looks_refused;
  }
  return false;
}

void Flight::flySiteLook(plan::Follower& f, const Eigen::Vector3d& look, const Eigen::Vector3d& site,
                         const std::vector<plan::TrajectoryState>& path) {
  const double dt = std::min(0.05, 1.0 / job_.rate_hz), rate = job_.yaw_rate_max_rps;
  const Eigen::Vector3d from = f.p;
  const auto going = [&] { return !stop_ && t_ < job_.duration_s; };
  const auto step = [&] { return std::min(dt, std::max(1e-6, next_frame_t_ - t_)); };
  const auto flyTo = [&](const Eigen::Vector3d& to) {
    for (int k = 0; k < 1000000 && going() && ((f.p - to).norm() > 1e-6 || f.v.norm() > 1e-6); ++k) frontierStep(f, step(), to, true);
  };
  const auto flyPath = [&](const std::vector<plan::TrajectoryState>& states) {  // a planned path, its views into the map
    flyStates(states, states.size() - 1, site);
    f.p = pos_;
    f.v.setZero();
    next_frame_t_ = std::max(next_frame_t_, t_);
  };
  if (path.empty()) {
    flyTo(look);
  } else {
    flyPath(path);
  }
  const Eigen::Vector2d to_site = (site - look).head<2>();
  const double want = to_site.norm() > 0.1 ? std::atan2(to_site.y(), to_site.x()) : f.yaw;
  while (going() && std::fabs(plan::wrapAngle(want - f.yaw)) > 1e-6) {  // turned toward the site, at the yaw-rate limit
    const double s = step();
    f.yaw = plan::wrapAngle(f.yaw + std::clamp(plan::wrapAngle(want - f.yaw), -rate * s, rate * s));
    frontierStep(f, s, look, true);
  }
  for (const int until = frames_ + job_.frontier.site_looks; going() && frames_ < until;) frontierStep(f, step(), look, true);
  ++r_.result.site_looks;
  if (!going()) return;
  const Eigen::Vector3d up(look.x(), look.y(), std::max(look.z(), w_.fly_z));
  if (map_.segmentValid(look, up, job_.planner.uav_radius_m, true)) {
    flyTo(up);
    return;
  }
  if (path.empty()) {  // it came down straight: back the same way
    flyTo(from);
    return;
  }
  const auto t0 = Clock::now();
  try {  // back up to the last exploration frame at the flight height on a planned path
    const auto back = plannedStates(last_high_);
    timers_.site_look_planning_s += secondsSince(t0);
    flyPath(back);
  } catch (const plan::PlanningError&) {
    timers_.site_look_planning_s += secondsSince(t0);
    stop_ = true;
    stop_reason_ = "no planned way back to the flight height after a look from low: land from here";
  }
}

void Flight::checkFirstSafe(double t, const std::vector<Cluster>& clusters) {
  if (first_safe_ || (job_.objective != "landing" && r_.result.t_first_safe_s >= 0)) return;
  const std::vector<Site>& sites = sequences_.front()->sites().sites();
  // What the landing method resolves safe, best first: a terrain map's resolved-safe sites by score, or a per-frame
  // detector's clusters of min_cluster_sites resolved sites (best first already).
  std::vector<std::pair<double, Eigen::Vector3d>> safe;
  for (const Site& s : sites) {
    if (s.state == SiteState::kResolvedSafe) safe.emplace_back(s.score, s.p_W);
  }
  std::sort(safe.begin(), safe.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const bool map = !safe.empty();
  for (const Cluster& c : clusters) {
    if (map) break;
    if (static_cast<int>(c.members.size()) < job_.min_cluster_sites || !c.resolved || sites[c.members.front()].state != SiteState::kFrame) continue;
    safe.emplace_back(c.score, clusterTarget(c, sites));
  }
  if (safe.empty()) return;
  if (r_.result.t_first_safe_s < 0) {
    r_.result.t_first_safe_s = t;
    r_.result.first_safe_W = safe.front().second;
  }
  if (job_.objective != "landing" || stop_) return;
  // The landing objective ends the exploration at the first of them the landing planner can reach from here (at most
  // two new ones asked a frame); one it cannot is not asked again.
  int asked = 0;
  for (const auto& scored : safe) {
    const Eigen::Vector3d& p = scored.second;
    const bool refused = std::any_of(unplannable_.begin(), unplannable_.end(), [&](const Eigen::Vector3d& q) { return (q - p).norm() < 1.5; });
    if (refused) continue;
    if (asked++ == 2) break;
    try {
      plan::planLanding(map_, pos_, p, landingPlanner(job_));
    } catch (const plan::PlanningError&) {
      unplannable_.push_back(p);
      continue;
    }
    first_safe_ = p;
    first_safe_why_ = (map ? "resolved safe by the terrain map at t = " : "a cluster of resolved sites at t = ") + oneDecimal(t) + " s";
    stop_ = true;
    stop_reason_ = "landing objective: " + first_safe_why_;
    return;
  }
}

void Flight::explore() {
  if (r_.result.strategy == "frontier") {
    exploreFrontier();
    return;
  }
  std::vector<plan::NbvNode> carry;
  const bool nbv = r_.result.strategy == "nbv";
  if (!nbv && mower_.waypoints.empty()) {  // planned once: a resumed exploration goes on with the next row end
    const Eigen::AlignedBox2d area(w_.box.min().head<2>(), w_.box.max().head<2>());
    const double fov_h = 2.0 * std::atan(sensors_.cam.camera.width * 0.5 / sensors_.cam.camera.fx);
    mower_ = plan::planLawnmower(area, w_.fly_z, w_.fly_z - w_.ground_z, fov_h, job_.overlap);
    note_ = "lawn-mower: " + std::to_string(mower_.rows) + " rows " + std::to_string(mower_.spacing_m) + " m apart";
  }
  while (t_ < job_.duration_s && !stop_) {
    Eigen::Vector3d to;
    double to_yaw = yaw_;
    if (!(nbv ? nextBestView(carry, &to, &to_yaw) : nextRowEnd(mower_, next_wp_, &to, &to_yaw))) {
      exploration_finished_ = true;
      break;
    }
    fly(plan::Leg::make(pos_, to, yaw_, to_yaw, job_.v_max_mps, job_.a_max_mps2, job_.yaw_rate_max_rps));
  }
}

void Flight::fly(const plan::Leg& leg) {
  const double t0 = t_;
  const double period = 1.0 / job_.rate_hz;
  Eigen::Vector3d prev = pos_;
  while (!stop_) {
    const double t_next = next_frame_t_;
    if (t_next > t0 + leg.T || t_next > job_.duration_s) break;
    Eigen::Vector3d p;
    double v = 0, yaw = 0;
    leg.state(t_next - t0, &p, &v, &yaw);
    path_m_ += (p - prev).norm();
    prev = p;
    battery_.drain(t_next - t_, v);
    t_ = t_next;
    pos_ = p;
    yaw_ = yaw;
    capture(t_, p, yaw);
    next_frame_t_ += period;
    checkSituation();
  }
  if (stop_ || t0 + leg.T > job_.duration_s) return;  // stopped on the way (the landing starts from here)
  Eigen::Vector3d p;
  double v = 0, yaw = 0;
  leg.state(leg.T, &p, &v, &yaw);
  path_m_ += (p - prev).norm();
  battery_.drain(t0 + leg.T - t_, 0.0);
  t_ = t0 + leg.T;
  pos_ = p;
  yaw_ = yaw;
  map_.clearSphere(pos_, job_.clear_radius_m);
  grid_.update(map_);
  if (t_ < job_.duration_s) checkSituation();
}

void Flight::checkSituation() {
  std::string why = situationStop(job_, t_, battery_, pos_, best_cluster_ ? *best_cluster_ : w_.start);
  if (why.empty()) return;
  stop_ = true;
  stop_reason_ = std::move(why);
}

void Flight::capture(double t, const Eigen::Vector3d& p, double yaw) {
  if (p.z() >= w_.fly_z - 0.5) last_high_ = p;
  const Eigen::Isometry3d T_W_C = sensors_.cam.pose(p, yaw);
  const int every = job_.detect_hz > 0.0 ? std::max(1, static_cast<int>(std::lround(job_.rate_hz / job_.detect_hz))) : 1;
  if (frames_ % every != 0 && !tsdf_ && !recorder_) {  // a frame for the occupancy map only
    const auto t0 = Clock::now();
    const Sensors::MapView view = sensors_.senseForMap(*w_.renderer, T_W_C, job_.map_stride, frameSeed(job_.seed, frames_));
    timers_.render_ms += 1e3 * secondsSince(t0);
    const auto t1 = Clock::now();
    integrateView(view.depth, view.camera, view.stride, T_W_C, p);
    timers_.map_ms += 1e3 * secondsSince(t1);
    if (w_.collides(p, job_.planner.uav_radius_m)) ++collisions_;
    path_.push_back(p);
    ++frames_;
    addSeriesPoint(t);
    return;
  }
  FrameImages img;
  auto t_stage = Clock::now();
  const cv::Mat& depth = sensors_.sense(*w_.renderer, T_W_C, img, frameSeed(job_.seed, frames_));
  timers_.render_ms += 1e3 * secondsSince(t_stage);
  t_stage = Clock::now();
  integrateView(depth, sensors_.cam.camera, job_.map_stride, T_W_C, p);
  timers_.map_ms += 1e3 * secondsSince(t_stage);
  if (w_.collides(p, job_.planner.uav_radius_m)) ++collisions_;
  t_stage = Clock::now();
  const io::FrameRecord rec = io::viewRecord(frames_, p.x(), p.y(), std::max(0.0, p.z() - w_.ground_z), job_.mount_tilt_deg,
                                             std::fmod(radToDeg(yaw) + 360.0, 360.0), T_W_C);
  const DetectorFrame f = sensors_.detectorFrame(rec.frame_id, depth, img, T_W_C);
  for (std::size_t m = 0; m < detectors_.size(); ++m) {
    DetectorOutput out = detectors_[m]->process(f);
    sequences_[m]->add(f.frame_id, std::move(out.candidates), out.refused);
  }
  timers_.detect_ms += 1e3 * secondsSince(t_stage);
  if (tsdf_) {
    t_stage = Clock::now();
    tsdf_->integrate(img.rgb, depth, sensors_.cam.camera, T_W_C);
    timers_.tsdf_ms += 1e3 * secondsSince(t_stage);
    seen_.add(img.depth_m, sensors_.cam.camera, T_W_C, job_.max_range_m);
  }
  if (recorder_) recorder_->record(rec, img);
  path_.push_back(p);
  ++frames_;
  addSeriesPoint(t);
}

void Flight::addSeriesPoint(double t) {
  SeriesPoint s;
  s.t_s = t;
  s.unknown_m3 = grid_.unknownVolume();
  s.known_m3 = grid_.knownVolume();
  s.u = u0_ > 0 ? s.unknown_m3 / u0_ : 0.0;
  s.path_m = path_m_;
  s.frames = frames_;
  s.sites = static_cast<int>(sequences_.front()->sites().size());
  s.battery = battery_.left();
  // The clusters once a frame: the series counts them, the battery check flies to the best.
  const std::vector<Cluster> clusters = sequences_.front()->sites().clusters();
  s.clusters = static_cast<int>(clusters.size());
  if (!clusters.empty()) best_cluster_ = clusters.front().p_W;
  checkFirstSafe(t, clusters);
  r_.result.series.push_back(s);
  if (job_.progress && frames_ % 20 == 0) {
    char line[200];
    std::snprintf(line, sizeof line, "%s: t %.0f s, u %.3f, %d frames, %d sites", r_.result.strategy.c_str(), t, s.u, frames_, s.sites);
    job_.progress(line);
  }
}

void Flight::integrateView(const cv::Mat& depth, const PinholeCamera& camera, int stride, const Eigen::Isometry3d& T_W_C,
                           const Eigen::Vector3d& p) {
  map_.integrate(depth, camera, T_W_C, job_.max_range_m, stride);
  map_.clearSphere(p, job_.clear_radius_m);
  grid_.update(map_);
}

void Flight::mapView(const Eigen::Vector3d& p) {
  const auto t0 = Clock::now();
  const Eigen::Isometry3d T_W_C = sensors_.cam.pose(p, yaw_);
  const std::uint64_t noise_seed = frameSeed(job_.seed, 2000000 + mapped_views_++);
  const Sensors::MapView view = sensors_.senseForMap(*w_.renderer, T_W_C, job_.map_stride, noise_seed);
  integrateView(view.depth, view.camera, view.stride, T_W_C, p);
  timers_.descent_views_ms += 1e3 * secondsSince(t0);
}

void Flight::flyStates(const std::vector<plan::TrajectoryState>& states, std::size_t last, const Eigen::Vector3d& site_W) {
  const double period = job_.descent_view_hz > 0.0 ? 1.0 / job_.descent_view_hz : 0.0;
  double viewed_t = states.empty() ? 0.0 : states.front().t;
  for (std::size_t i = 1; i <= last && i < states.size(); ++i) {
    const double d = (states[i].p - states[i - 1].p).norm();
    path_m_ += d;
    path_.push_back(states[i].p);
    if (w_.collidesApproaching(states[i].p, site_W)) ++collisions_;
    const double dt = states[i].t - states[i - 1].t;
    battery_.drain(dt, d / std::max(dt, 1e-9));
    t_ += dt;
    // A view every period (the states are 1 / rate_hz apart; a microsecond's slack for their sums), and the last.
    if (states[i].t - viewed_t >= period - 1e-6 || i == last || i + 1 == states.size()) {
      mapView(states[i].p);
      viewed_t = states[i].t;
    }
  }
  if (last < states.size()) pos_ = states[last].p;
}

void Flight::standTurned(const Eigen::Vector3d& p_W, double yaw) {
  const double turn = plan::wrapAngle(yaw - yaw_);
  pos_ = p_W;
  const double dt = std::fabs(turn) / job_.yaw_rate_max_rps;
  battery_.drain(dt, 0.0);
  t_ += dt;
  yaw_ = yaw;
}

SiteView Flight::viewSite() {
  const Eigen::Isometry3d T_W_C = sensors_.cam.pose(pos_, yaw_);
  SiteView view;
  view.from_W = pos_;
  const cv::Mat& depth = sensors_.sense(*w_.renderer, T_W_C, view.img, frameSeed(job_.seed, 1000000 + confirmations_));
  // The map learns what the low view sees, as it does from every exploration frame: the air around the site, which
  // the survey from high up saw past buildings or not at all, so that the next, lower look point can be planned to.
  integrateView(depth, sensors_.cam.camera, job_.map_stride, T_W_C, pos_);
  view.frame = sensors_.detectorFrame("confirm-" + std::to_string(confirmations_), depth, view.img, T_W_C);
  ++confirmations_;
  view.out = detectors_.front()->process(view.frame);
  return view;
}

void Flight::hover(double dt_s) {
  battery_.drain(dt_s, 0.0);
  t_ += dt_s;
}

void Flight::flyTouchdown(const std::vector<plan::TrajectoryState>& states, double duration_s, const Eigen::Vector3d& site_W) {
  for (const auto& s : states) {
    path_.push_back(s.p);
    if (w_.collidesApproaching(s.p, site_W)) ++collisions_;
  }
  battery_.drain(duration_s, 0.5 * job_.v_max_mps);
}

const io::SitesDocument& Flight::finishSites() {
  const io::SitesDocument& doc = sequences_.front()->finish(w_.start);
  writeFileAtomic(dir_ / "sites.json", io::sitesToJson(doc));
  for (std::size_t m = 1; m < sequences_.size(); ++m) {
    writeFileAtomic(dir_ / ("sites-" + job_.methods[m] + ".json"), io::sitesToJson(sequences_[m]->finish(w_.start)));
  }
  return doc;
}

void Flight::land() {
  const auto t_land = Clock::now();
  const io::SitesDocument& doc = finishSites();
  landing_json_ = landFlight(*this, w_, job_, doc, sequences_.front()->sites().sites(), r_, *log_);
  StrategyResult& res = r_.result;
  if (res.t_first_safe_s < 0) {  // none in an exploration frame: the landing's first confirmation
    for (const auto& c : landing_json_["confirmations"]) {
      if (c.value("outcome", std::string()) != "confirmed") continue;
      res.t_first_safe_s = c["at_s"].get<double>();
      const auto& q = c["confirmed_W"];
      res.first_safe_W = Eigen::Vector3d(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
      break;
    }
  }
  if (res.t_first_safe_s >= 0) res.first_safe_in_truth = safeInTruth(w_, res.first_safe_W);
  timers_.landing_planning_s = secondsSince(t_land);
  r_.path = path_;
}

void Flight::finishSeries() {
  StrategyResult& res = r_.result;
  res.frames = frames_;
  for (const SeriesPoint& s : res.series) {
    if (res.t50_s < 0 && s.u <= 0.5) res.t50_s = s.t_s;
    if (res.t10_s < 0 && s.u <= 0.1) res.t10_s = s.t_s;
  }
}

void Flight::buildMesh() {
  const auto t0 = Clock::now();
  const ColouredMesh mesh = tsdf_->extract();
  writeMeshPly(mesh, dir_ / "mesh.ply");
  writeMeshGlb(mesh, dir_ / "mesh.glb");
  const double extract_s = secondsSince(t0);
  const auto t1 = Clock::now();
  const MeshQuality q = measureMesh(mesh, w_.scene.vertices(), w_.scene.triangles(), seen_.points());
  StrategyResult& res = r_.result;
  res.accuracy_10 = q.accuracy_10;
  res.accuracy_20 = q.accuracy_20;
  res.completeness_10 = q.completeness_10;
  res.completeness_20 = q.completeness_20;
  mesh_json_ = {{"voxel_m", 0.1}, {"truncation_m", 0.3}, {"vertices", mesh.vertices.size()}, {"triangles", mesh.triangles.size()},
                {"accuracy", {{"within_0.1_m", q.accuracy_10}, {"within_0.2_m", q.accuracy_20}, {"vertices_checked", q.vertices_checked}}},
                {"completeness", {{"within_0.1_m", q.completeness_10}, {"within_0.2_m", q.completeness_20},
                                  {"seen_samples", seen_.points().size()}, {"samples_checked", q.samples_checked}}},
                {"files", {"mesh.ply", "mesh.glb"}}, {"extract_s", extract_s}, {"measure_s", secondsSince(t1)}};
}

}  // namespace autoland::mission
