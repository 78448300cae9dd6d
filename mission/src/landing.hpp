// The landing after the exploration (docs/mission.md): the targets and the order they are tried in (the situation's
// choice, then the clusters best first), the look points over a site, descend and confirm on the views from them,
// and the touchdown judged against the scene's exact geometry; every try and every confirmation view recorded for
// mission.json. Internal to autoland::mission. Not thread-safe.
#pragma once

#include "page.hpp"

#include <autoland/core/depth_noise.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/footprint_check.hpp>
#include <autoland/core/frame_images.hpp>
#include <autoland/core/site_list.hpp>
#include <autoland/mission/mission.hpp>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace autoland::io {
struct SitesDocument;
}

namespace autoland::mission {

class Flight;
struct World;

// A place to try landing on, and why it is tried (mission.json's "why").
struct LandingTarget {
  Eigen::Vector3d site_W = Eigen::Vector3d::Zero();
  std::string why;
};

// The point the UAV flies to for a cluster: its member site nearest the centroid (a point the detector found on the
// surface; the centroid of a large cluster need not be). sites: the list the members index.
Eigen::Vector3d clusterTarget(const Cluster& cluster, const std::vector<Site>& sites);

// The clusters to try, in order: the situation's choice first (low-battery: the best cluster of the emergency preset;
// lost-link: the safe cluster closest to the remote station), then the clusters best first; each only when it holds
// at least min_cluster_sites sites: a cluster of one site is one pixel of one frame, never confirmed by another view.
// landFlight tries them until kMaxFlownTries have flown (a try the planner refuses before the UAV moves costs no
// flight and does not count) or kMaxTries in all.
inline constexpr int kMaxFlownTries = 5;
inline constexpr int kMaxTries = 20;
std::vector<LandingTarget> landingOrder(const io::SitesDocument& doc, const std::vector<Site>& sites, const std::string& situation,
                                        int min_cluster_sites);

// The landing planner's parameters as the job flies it: the job's planner at its speed and acceleration limits, seeded
// by its seed.
plan::PlannerParams landingPlanner(const MissionJob& job);

// Whether a touchdown at p is safe on the scene's exact geometry (eval's truth): for the records, never a decision.
bool safeInTruth(const World& w, const Eigen::Vector3d& p_W);

// The point h above the site from which a camera tilted tilt_rad from nadir, at yaw, sees the site on its optical
// axis (the tilted camera looks ahead: the UAV stands back by h tan(tilt)).
Eigen::Vector3d lookPoint(const Eigen::Vector3d& site_W, double h_m, double yaw, double tilt_rad);

// One view from where the UAV stands over a site: its images (img.depth_m the rendered, exact depth), the detector
// frame of the sensed depth, and the landing method's output on it.
struct SiteView {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero();
  FrameImages img;
  DetectorFrame frame;
  DetectorOutput out;
};

// How one view is judged: a stage of the descent, or its last.
struct ConfirmRule {
  double radius_m = 0.5;        // a candidate counts this close to the site (horizontally)
  bool need_resolved = true;    // the last stage: only a resolved candidate, or a footprint the rig resolves
  bool footprint_check = true;  // without a candidate, the footprint's plane may stand for one (MissionJob)
  double uav_radius_m = 0.4;    // the footprint (the planner's UAV radius)
};

struct Look {
  std::optional<Eigen::Vector3d> site;  // the site confirmed or followed
  bool confirmed = false;               // the descent ends here
};

// The decision on one view of the site: the best candidate within rule.radius_m of the site (horizontally; in z
// 0.5 m, or 1 m plus 2 sigma while descending), resolved if rule.need_resolved; without one, the site itself at its
// plane's height when its footprint is flat (footprint_check, core/footprint_check.hpp) and, to confirm, resolved.
// noise: the sensed depth's. rec gets what was seen and the outcome: "confirmed" (at the last stage, or by a resolved
// flat footprint), "followed" or "not confirmed".
Look confirmOnView(const SiteView& view, const Eigen::Vector3d& site_W, const ConfirmRule& rule, const DepthNoise& noise,
                   nlohmann::ordered_json& rec);

nlohmann::ordered_json footprintCheckToJson(const FootprintCheck& check);

// What the landing's tries recorded, for mission.json's landing: the touchdown's record once landed, every try and every
// confirmation view, and when the first try began. A flight keeps one across the landing objective's tries during
// the exploration and the landing after it.
struct LandingLog {
  nlohmann::ordered_json touchdown = nlohmann::ordered_json::object();
  nlohmann::ordered_json tries = nlohmann::ordered_json::array(), confirmations = nlohmann::ordered_json::array();
  double began_s = -1.0;
};

// One try at target from where the flight is: descend and confirm (job.confirm), then plan and fly the touchdown
// (r's landing result). Its record goes to log.tries; true when it touched down.
bool tryLanding(Flight& flight, const World& w, const MissionJob& job, const LandingTarget& target, LandingLog& log, FlownStrategy& r);

// Lands the flight from where its exploration ended: the tries in landingOrder, each descending and confirming first
// (job.confirm), the first that is planned and confirmed touches down. Fills r's landing result, its clusters (the
// first 20, judged against the truth, for the page) and its landing states; returns mission.json's "landing".
// log holds the tries the flight made before (the landing objective's, during the exploration; a landed one leaves
// nothing to try) and gets this landing's.
nlohmann::ordered_json landFlight(Flight& flight, const World& w, const MissionJob& job, const io::SitesDocument& doc,
                                  const std::vector<Site>& sites, FlownStrategy& r, LandingLog& log);

}  // namespace autoland::mission
