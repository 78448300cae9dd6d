#include "landing.hpp"

#include "flight.hpp"
#include "world.hpp"

#include <autoland/core/pose.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/io/json_codecs.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/plan/planner.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace autoland::mission {

using ojson = nlohmann::ordered_json;

Eigen::Vector3d clusterTarget(const Cluster& cluster, const std::vector<Site>& sites) {
  Eigen::Vector3d best = cluster.p_W;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t m : cluster.members) {
    const double e = (sites[m].p_W - cluster.p_W).squaredNorm();
    if (e < d) {
      d = e;
      best = sites[m].p_W;
    }
  }
  return best;
}

std::vector<LandingTarget> landingOrder(const io::SitesDocument& doc, const std::vector<Site>& sites, const std::string& situation,
                                        int min_cluster_sites) {
  const std::size_t min_sites = static_cast<std::size_t>(min_cluster_sites);
  std::vector<LandingTarget> order;
  if (situation == "low-battery" && doc.low_battery && doc.low_battery->members.size() >= min_sites) {
    order.push_back({clusterTarget(*doc.low_battery, sites), "low-battery choice (best cluster, emergency preset)"});
  }
  if (situation == "lost-link" && doc.lost_link && doc.lost_link->members.size() >= min_sites) {
    order.push_back({clusterTarget(*doc.lost_link, sites), "lost-link choice (safe cluster closest to the remote station)"});
  }
  for (const Cluster& c : doc.clusters) {
    if (c.members.size() < min_sites) continue;
    order.push_back({clusterTarget(c, sites), "cluster ranked " + std::to_string(&c - doc.clusters.data() + 1) + " (" +
                                                  std::to_string(c.members.size()) + " sites)"});
  }
  return order;
}

Eigen::Vector3d lookPoint(const Eigen::Vector3d& site_W, double h_m, double yaw, double tilt_rad) {
  return site_W + Eigen::Vector3d(0, 0, h_m) - h_m * std::tan(tilt_rad) * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
}

ojson footprintCheckToJson(const FootprintCheck& c) {
  ojson j = {{"radius_m", c.radius_m}, {"cell_m", c.cell_m}, {"cells", c.cells}, {"cells_measured", c.cells_measured},
             {"ring_cells", c.ring_cells}, {"ring_cells_measured", c.ring_cells_measured}, {"sigma_z_m", c.sigma_z_m},
             {"resolved", c.resolved}, {"flat", c.flat()}};
  if (c.has_plane) {
    j["slope_deg"] = c.slope_deg;
    j["offset_m"] = c.offset_m;
    j["max_residual_m"] = c.max_residual_m;
    j["rms_residual_m"] = c.rms_residual_m;
    j["ring_max_rise_m"] = c.ring_max_rise_m;
  }
  j["allowed"] = {{"max_residual_m", c.max_residual_allowed_m}, {"rms_residual_m", c.rms_allowed_m},
                  {"ring_rise_m", c.rise_allowed_m}};
  if (!c.flat()) j["failed"] = c.failed;
  return j;
}

namespace {

// The candidates of a view near the site: the best that counts (best first), and how many were resolved and near.
struct NearSite {
  std::optional<Eigen::Vector3d> best;
  SiteState best_state = SiteState::kFrame;  // the state a terrain map gave the best (kFrame: a per-frame detector's)
  int resolved = 0, near = 0;
};

NearSite candidatesNear(const std::vector<Candidate>& candidates, const Eigen::Vector3d& site, const ConfirmRule& rule) {
  NearSite n;
  for (const Candidate& c : candidates) {  // best first
    n.resolved += c.resolved;
    const double dz = rule.need_resolved ? 0.5 : 1.0 + 2.0 * c.sigma_height_m;
    const bool close = (c.p_W - site).head<2>().norm() <= rule.radius_m && std::fabs(c.p_W.z() - site.z()) <= dz;
    if (!close || (rule.need_resolved && !c.resolved)) continue;
    ++n.near;
    if (!n.best) {
      n.best = c.p_W;
      n.best_state = c.state;
    }
  }
  return n;
}

// What the sensor gave over the footprint around the site (site_C in front of the camera): the share of pixels with a
// depth, and the median of its error against the rendered depth there (the pixel box clamped to the image in doubles).
void recordDepthAtSite(const DetectorFrame& f, const cv::Mat& depth_true, const Eigen::Vector3d& site_C, ojson& rec) {
  const Eigen::Vector2d uv = f.camera.project(site_C);
  const double r_px = f.camera.fx * 0.5 / site_C.z();  // a 0.5 m disk
  const auto clampTo = [](double x, int size) { return static_cast<int>(std::clamp(std::floor(x), -1.0, static_cast<double>(size))); };
  int n = 0, valid = 0;
  std::vector<float> err;
  for (int v = clampTo(uv.y() - r_px, f.depth_m.rows); v <= clampTo(uv.y() + r_px, f.depth_m.rows); ++v) {
    for (int u = clampTo(uv.x() - r_px, f.depth_m.cols); u <= clampTo(uv.x() + r_px, f.depth_m.cols); ++u) {
      if (u < 0 || v < 0 || u >= f.depth_m.cols || v >= f.depth_m.rows || std::hypot(u - uv.x(), v - uv.y()) > r_px) continue;
      ++n;
      const float z = f.depth_m.at<float>(v, u), z_true = depth_true.at<float>(v, u);
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      ++valid;
      if (z_true > 0.0f) err.push_back(std::fabs(z - z_true));
    }
  }
  rec["site_px"] = {uv.x(), uv.y()};
  rec["depth_valid_share_at_site"] = n > 0 ? static_cast<double>(valid) / n : 0.0;
  if (!err.empty()) {
    std::nth_element(err.begin(), err.begin() + static_cast<long>(err.size() / 2), err.end());
    rec["depth_error_median_at_site_m"] = err[err.size() / 2];
  }
}

// The footprint check (core/footprint_check.hpp) with the planner's UAV radius, as mission.json records it.
FootprintCheck footprintAt(const cv::Mat& depth, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                           const Eigen::Vector3d& site, const DepthNoise& noise, double uav_radius_m) {
  FootprintCheckParams p;
  p.radius_m = uav_radius_m;
  return checkFootprint(depth, camera, T_W_C, site, noise, p);
}

}  // namespace

Look confirmOnView(const SiteView& view, const Eigen::Vector3d& site, const ConfirmRule& rule, const DepthNoise& noise, ojson& rec) {
  const DetectorFrame& f = view.frame;
  NearSite near = candidatesNear(view.out.candidates, site, rule);
  const Eigen::Vector3d site_C = f.T_W_C.inverse() * site;
  const double depth_at_site = site_C.z();
  if (depth_at_site > 0.0) recordDepthAtSite(f, view.img.depth_m, site_C, rec);
  // The footprint check on the sensed depth with its noise, and on the rendered depth as exact (the truth's view of
  // the same rule). Without a resolved candidate near the site, a flat footprint confirms the site itself at the
  // plane's height (rule.footprint_check).
  const FootprintCheck fc = footprintAt(f.depth_m, f.camera, f.T_W_C, site, noise, rule.uav_radius_m);
  rec["footprint_plane"] = footprintCheckToJson(fc);
  rec["footprint_plane_truth"] = footprintCheckToJson(footprintAt(view.img.depth_m, f.camera, f.T_W_C, site, DepthNoise{}, rule.uav_radius_m));
  // The footprint confirms, at any stage, only where the rig resolves it (the target within the margin of
  // confirmationHeight, FootprintCheck::confirms); above that a flat footprint with no candidate near is followed
  // down as the site itself.
  // A terrain map's resolved-safe site confirms as the map's verdict (the footprint check beside it is the second
  // opinion, recorded in footprint_plane).
  std::optional<Eigen::Vector3d>& best = near.best;
  bool confirmed = rule.need_resolved && best;
  rec["confirmed_by"] = confirmed ? ojson(near.best_state == SiteState::kResolvedSafe ? "map" : "detector") : ojson(nullptr);
  if (confirmed && near.best_state == SiteState::kResolvedSafe) rec["second_opinion_flat"] = fc.flat();
  if (!best && rule.footprint_check && (rule.need_resolved ? fc.confirms() : fc.flat())) {
    best = site + Eigen::Vector3d(0, 0, fc.offset_m);
    confirmed = fc.confirms();
    rec["confirmed_by"] = confirmed ? ojson("footprint") : ojson(nullptr);
    if (!confirmed) rec["followed"] = "footprint";
  }
  rec["from_W"] = io::vec3ToJson(view.from_W);
  rec["height_m"] = view.from_W.z() - site.z();
  rec["depth_m"] = depth_at_site;
  rec["sigma_z_m"] = noise.sigmaAt(depth_at_site);
  rec["candidates"] = view.out.candidates.size();
  rec["resolved"] = near.resolved;
  rec["near_site"] = near.near;
  rec["outcome"] = best ? (confirmed ? "confirmed" : "followed") : "not confirmed";
  if (best) rec["confirmed_W"] = io::vec3ToJson(*best);
  return {best, confirmed};
}

namespace {

// The evaluation's ground-truth judgement of a touchdown at p on the scene's exact geometry (a 6 m square around it);
// reason, when given and p is not safe: why (eval::unlandableName of the cell's rule, or "off the surface" where the
// cell is landable but p's height is not its surface's).
eval::SiteTruth judgeInTruth(const World& w, const Eigen::Vector3d& p, std::string* reason = nullptr) {
  const eval::TruthParams truth;
  const double half = 3.0;
  const eval::LandabilityMap lm = eval::computeLandability(
      eval::sceneProbe(*w.renderer, w.scene),
      cv::Rect2d(p.x() - half, p.y() - half, 2 * half, 2 * half), truth);
  const eval::SiteTruth t = eval::judgeSite(lm, p);
  if (reason && !t.safe) {
    const eval::Unlandable u = eval::unlandableAt(lm, p.x(), p.y());
    *reason = u == eval::Unlandable::kNone ? "off the surface" : eval::unlandableName(u);
  }
  return t;
}

// Flies to a look point at the site for height h. First heading toward the site from where the UAV is: the look
// point then lies near the line of sight along which the UAV's tilted camera saw the site, space the map knows to be
// free; then its own heading, then the first's quarter, three-quarter and half turns. The height halves (not below
// h_min) while no look point can be planned to. Turning costs its time at the yaw-rate limit. Returns the height
// reached; throws the last PlanningError.
double flyToLook(Flight& flight, const MissionJob& job, const Eigen::Vector3d& site, double h, double h_min, const plan::PlannerParams& pp) {
  const Eigen::Vector2d to_site = (site - flight.position()).head<2>();
  const double toward = to_site.norm() > 0.1 ? std::atan2(to_site.y(), to_site.x()) : flight.yaw();
  const double tilt = flight.sensors().cam.tilt_rad;
  for (;;) {
    std::optional<plan::PlanningError> last;
    for (const double heading : {toward, flight.yaw(), toward + 0.5 * kPi, toward - 0.5 * kPi, toward + kPi}) {
      const double yaw = plan::wrapAngle(heading);
      try {
        const plan::PlanResult pr = plan::planFlight(flight.map(), flight.position(), lookPoint(site, h, yaw, tilt), pp);
        const auto states = plan::sample(pr.trajectory, 1.0 / job.rate_hz);
        flight.flyStates(states, states.size() - 1, site);
        flight.standTurned(lookPoint(site, h, yaw, tilt), yaw);
        return h;
      } catch (const plan::PlanningError& e) {
        last = e;
      }
    }
    if (h <= h_min + 1e-9) throw *last;
    h = std::max(h_min, 0.5 * h);
  }
}

// Descends over the site in stages, halving the height down to where the rig resolves its footprint; at each stage
// looks again and follows the best site near the target (within 2 m), at the last requires a resolved one within
// confirm_radius_m or, without one, the target's footprint flat within the noise. True when confirmed, site then the
// confirmed site; false with site the target of the stage that was not. Each stage's view goes into confirmations.
bool descendAndConfirm(Flight& flight, const World& w, const MissionJob& job, const plan::PlannerParams& pp, Eigen::Vector3d& site,
                       ojson& confirmations) {
  const double h_final = flight.sensors().confirmHeight();
  double h = std::max(h_final, flight.position().z() - site.z());
  std::optional<Eigen::Vector3d> confirmed = site;
  while (confirmed) {
    h = std::max(h_final, 0.5 * h);
    // Lower when no look point at the height asked for can be planned to (not below the lower of the confirmation
    // height and the landing's approach height).
    h = flyToLook(flight, job, site, h, std::min(h_final, pp.approach_height_m), pp);
    const bool last = h <= h_final + 1e-9;
    ojson c = {{"site_W", io::vec3ToJson(site)}, {"at_s", flight.time()}, {"stage", last ? "confirm" : "descend"}};
    c["target_safe_in_truth"] = judgeInTruth(w, site).safe;  // for judging the confirmation; no decision reads it
    ConfirmRule rule;
    rule.radius_m = last ? job.confirm_radius_m : 2.0;
    rule.need_resolved = last;
    rule.uav_radius_m = job.planner.uav_radius_m;
    // At the confirmation height, confirm_looks looks while hovering until one confirms: the detector's (a terrain
    // map's resolved-safe site) on every look, the footprint check, the second opinion, on the last only.
    const int looks = last ? job.confirm_looks : 1;
    rule.footprint_check = job.footprint_check && looks == 1;
    Look look = confirmOnView(flight.viewSite(), site, rule, flight.sensors().noise, c);
    for (int k = 1; !look.confirmed && k < looks; ++k) {
      confirmations.push_back(c);
      flight.hover(1.0 / job.rate_hz);
      rule.footprint_check = job.footprint_check && k + 1 == looks;
      c = {{"site_W", io::vec3ToJson(site)}, {"at_s", flight.time()}, {"stage", "confirm"}, {"look", k + 1}};
      c["target_safe_in_truth"] = judgeInTruth(w, site).safe;
      look = confirmOnView(flight.viewSite(), site, rule, flight.sensors().noise, c);
    }
    confirmed = look.site;
    confirmations.push_back(c);
    if (!confirmed || last || look.confirmed) break;
    site = *confirmed;
  }
  if (!confirmed) return false;
  site = *confirmed;
  return true;
}

// Plans the landing onto the site and flies it; r's landing result; mission.json's record of the landing.
ojson touchDown(Flight& flight, const World& w, const MissionJob& job, const plan::PlannerParams& pp, const Eigen::Vector3d& site,
                const std::string& why, FlownStrategy& r) {
  const plan::PlanResult pr = plan::planLanding(flight.map(), flight.position(), site, pp);
  const auto states = plan::sample(pr.trajectory, 1.0 / job.rate_hz);
  double len = 0;
  for (std::size_t i = 1; i < states.size(); ++i) len += (states[i].p - states[i - 1].p).norm();
  flight.flyTouchdown(states, pr.trajectory.duration(), site);
  r.landing_states = states.size();
  std::string reason;
  const eval::SiteTruth st = judgeInTruth(w, site, &reason);
  StrategyResult& res = r.result;
  res.landed = true;
  res.safe = st.safe;
  res.touchdown = site;
  res.flight_s = flight.time() + pr.trajectory.duration();
  res.path_m = flight.pathLength() + len;
  res.landing_note = why;
  return {{"site_W", io::vec3ToJson(site)}, {"why", why}, {"from_W", io::vec3ToJson(flight.position())}, {"at_s", flight.time()},
          {"trajectory_s", pr.trajectory.duration()}, {"length_m", len}, {"waypoints", pr.waypoints.size()},
          {"repairs", pr.repairs}, {"stop_and_go", pr.stop_and_go},
          {"judgement", {{"safe", st.safe}, {"on_surface", st.on_surface}, {"debris", st.debris}, {"z_error_m", numberOrNull(st.z_error_m)},
                         {"unsafe_because", st.safe ? ojson(nullptr) : ojson(reason)}}}};
}

}  // namespace

bool safeInTruth(const World& w, const Eigen::Vector3d& p_W) { return judgeInTruth(w, p_W).safe; }

plan::PlannerParams landingPlanner(const MissionJob& job) {
  plan::PlannerParams pp = job.planner;
  pp.v_max_mps = job.v_max_mps;
  pp.a_max_mps2 = job.a_max_mps2;
  pp.seed = static_cast<int>(job.seed % 2147483647);
  return pp;
}

bool tryLanding(Flight& flight, const World& w, const MissionJob& job, const LandingTarget& target, LandingLog& log, FlownStrategy& r) {
  if (log.began_s < 0.0) log.began_s = flight.time();
  const plan::PlannerParams pp = landingPlanner(job);
  Eigen::Vector3d site = target.site_W;
  ojson tr = {{"site_W", io::vec3ToJson(site)}, {"why", target.why}};
  try {
    plan::requireOpenSky(flight.map(), site, pp);  // before flying to look at a site under a crown or eaves
    if (job.confirm) {
      if (!descendAndConfirm(flight, w, job, pp, site, log.confirmations)) {
        tr["outcome"] = "not confirmed at " + oneDecimal(flight.position().z() - site.z()) + " m above the site";
        log.tries.push_back(tr);
        return false;
      }
      tr["confirmed_W"] = io::vec3ToJson(site);
    }
    log.touchdown = touchDown(flight, w, job, pp, site, target.why, r);
    tr["outcome"] = "landed";
    log.tries.push_back(tr);
    return true;
  } catch (const plan::PlanningError& e) {
    tr["outcome"] = std::string("no plan: ") + e.what();
    tr["refused"] = plan::planningErrorKindName(e.kind());
    log.tries.push_back(tr);
    return false;
  }
}

ojson landFlight(Flight& flight, const World& w, const MissionJob& job, const io::SitesDocument& doc, const std::vector<Site>& sites,
                 FlownStrategy& r, LandingLog& log) {
  const std::vector<LandingTarget> order = landingOrder(doc, sites, job.situation, job.min_cluster_sites);
  // Judged against the truth: every cluster (for the page) and the touchdown.
  for (std::size_t i = 0; i < doc.clusters.size() && i < 20; ++i) {
    r.clusters.push_back(clusterTarget(doc.clusters[i], sites));
    r.cluster_safe.push_back(judgeInTruth(w, r.clusters.back()).safe);
  }
  const std::size_t tried_before = log.tries.size();  // the landing objective's tries during the exploration
  int flown = 0;
  double try_began_s = -1.0;
  for (const LandingTarget& target : order) {
    if (r.result.landed) break;
    if (try_began_s >= 0.0 && flight.time() > try_began_s) ++flown;  // the try before this one moved the UAV
    if (flown >= kMaxFlownTries || static_cast<int>(log.tries.size() - tried_before) >= kMaxTries) break;
    try_began_s = flight.time();
    // Another try only on the charge it is expected to cost (the first is what the exploration kept its reserve for).
    if (log.tries.size() > tried_before && flight.battery().charge() <= flight.battery().costFor(flight.position(), target.site_W)) {
      log.tries.push_back({{"site_W", io::vec3ToJson(target.site_W)}, {"why", target.why},
                           {"outcome", "battery: " + oneDecimal(100.0 * flight.battery().left()) + " % left, less than trying this cluster costs"}});
      break;
    }
    tryLanding(flight, w, job, target, log, r);
  }
  StrategyResult& res = r.result;
  if (!res.landed) {
    res.flight_s = flight.time();
    res.path_m = flight.pathLength();
    const ojson& tries = log.tries;
    const bool out_of_charge = !tries.empty() && tries.back().value("outcome", std::string()).rfind("battery: ", 0) == 0;
    res.landing_note = order.empty() && tries.empty() ? "no cluster was found to land on"
                       : out_of_charge                 ? "the battery was down to its reserve before another cluster could be tried"
                       : log.confirmations.empty()     ? "no cluster could be reached"
                                                       : "no cluster was confirmed from where the rig resolves its footprint";
  }
  ojson landing = log.touchdown;
  landing["tries"] = log.tries;
  landing["began_s"] = log.began_s >= 0.0 ? log.began_s : flight.time();
  landing["confirm"] = job.confirm;
  landing["footprint_check"] = job.confirm && job.footprint_check;
  landing["confirmations"] = log.confirmations;
  landing["battery_left"] = flight.battery().left();
  return landing;
}

}  // namespace autoland::mission
