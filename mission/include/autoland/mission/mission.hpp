// `autoland mission`: a whole flight over a scene (docs/mission.md). The UAV (a point mass with yaw)
// explores the mission box by next-best-view or lawn-mower, its downward camera is rendered by Embree
// along the flown path, every frame goes into an OctoMap (0.5 m, for planning) and a TSDF (0.1 m, the
// mesh for the ground station), the paper's detector runs on every frame into the global site list, and
// at the end of the budget (or when the battery or the link says so) the landing planner flies to the
// chosen cluster and the touchdown is judged against the scene's exact geometry.
#pragma once

#include <autoland/plan/exploration.hpp>
#include <autoland/plan/frontier.hpp>
#include <autoland/plan/planner.hpp>
#include <autoland/sensor/stereo.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace autoland::mission {

struct MissionJob {
  std::filesystem::path scene_dir;
  std::filesystem::path out;
  std::string strategy = "nbv";        // nbv, lawnmower, frontier, both (OUT/nbv, OUT/lawnmower and a comparison) or all
  double duration_s = 120.0;           // the exploration budget (simulated seconds)
  // What the exploration is for: volume (map the box until the budget or the battery ends it) or landing (it ends
  // as soon as the landing method holds a site it resolves safe, and the landing starts there; frontier exploration
  // also flies down to look at the most promising unresolved sites: FrontierParams::site_*). docs/mission.md.
  std::string objective = "volume";
  std::string depth = "truth";         // truth or stereo (OpenCV's SGBM on the rendered pair)
  std::uint64_t seed = 1;              // the planner's random tree and the stereo noise
  std::string situation = "planned";   // planned, low-battery or lost-link
  std::optional<Eigen::Vector3d> start_W;  // default: inside the box's corner at the flight altitude
  double rate_hz = 2.0;                // camera frames per simulated second
  // The detectors' rate: every round(rate_hz / detect_hz)-th frame is sensed in full and detected on; the frames
  // between go into the occupancy map only, sensed as the descent's views are (Sensors::senseForMap). 0: every frame.
  double detect_hz = 0.0;
  double v_max_mps = 3.0;
  double a_max_mps2 = 2.0;
  double yaw_rate_max_rps = 0.5;
  double altitude_m = 15.0;            // above the terrain at the start; raised to clear the box's tallest geometry
  double mount_tilt_deg = 30.0;        // from nadir toward body forward (conventions)
  double overlap = 0.3;                // lawn-mower: overlap of neighbouring footprints
  double margin_m = 10.0;              // the box stays this far inside the scene's terrain
  double max_range_m = 30.0;           // mapping range (rays beyond are free up to it)
  double clear_radius_m = 2.0;         // known free around every pose the UAV occupied
  int map_stride = 4;                  // every stride-th pixel per axis is a mapping ray
  // With stereo depth, the views only the occupancy map sees are rendered and matched at 1 / map_view_scale of the
  // camera's resolution per axis (1 or 2; docs/performance.md, "Mission campaigns", has what 2 saves and changes).
  int map_view_scale = 1;
  // The views of the landing's flights (to the look points, up and away), which only the occupancy map sees: one
  // every 1 / descent_view_hz simulated seconds and the flight's last state. 0: every state, at rate_hz.
  double descent_view_hz = 0.0;
  // > 0: the camera's shadows looked up in a map along the sun with cells of this size (m) instead of traced
  // (datasets::LightSettings::shadow_map_cell_m: the same images but within a cell of the shadows' edges). 0: traced.
  double shadow_map_cell_m = 0.0;
  bool mesh = true;                    // the TSDF mesh and its accuracy and completeness
  bool save_frames = false;            // the frames as a dataset in OUT/frames
  std::vector<std::string> methods = {"mittal"};  // the first lands; the others' sites are kept beside it
  int min_cluster_sites = 3;           // a cluster lands only with this many sites (seen more than once)
  std::string preset;                  // the landing method's preset ("": its default; low-battery: its emergency one)
  // Descend and confirm: before touchdown the UAV descends over the chosen site to the height where the rig
  // resolves its footprint (0.8 of resolvedRange along the optical axis, 1.5 to 8 m above the site) and detects
  // again; it lands only on a resolved candidate within confirm_radius_m of the site, or, without one and with
  // footprint_check, on the site itself when its footprint is one plane within the noise (core/footprint_check.hpp);
  // else it tries the next.
  bool confirm = true;
  double confirm_radius_m = 0.5;
  // Looks at the confirmation height, one a frame (1 / rate_hz apart) while hovering, until one confirms: each
  // sensed anew, so that a terrain map (mittal+map) fuses them and its error shrinks with every look.
  int confirm_looks = 1;
  bool footprint_check = true;
  double battery_s = 0.0;              // capacity in hover-seconds; 0: 1.2 x duration (low-battery: 0.5 x) + the landing reserve
  plan::NbvParams nbv;
  plan::FrontierParams frontier;
  plan::PlannerParams planner;
  std::function<void(const std::string&)> progress;  // one line now and then
};

struct SeriesPoint {
  double t_s = 0, unknown_m3 = 0, known_m3 = 0, u = 1, path_m = 0, battery = 1;
  int frames = 0, sites = 0, clusters = 0;
};

struct StrategyResult {
  std::string strategy;
  std::filesystem::path dir;
  std::vector<SeriesPoint> series;
  double t50_s = -1, t10_s = -1;       // first time u <= 0.5 and <= 0.1; -1 when not reached
  // The first time the landing method held a site it resolves safe (a terrain map's resolved-safe site; a per-frame
  // detector's cluster of min_cluster_sites resolved sites), in an exploration frame or a confirmation of the
  // landing; -1 when never. first_safe_in_truth: that site judged against the scene.
  double t_first_safe_s = -1;
  bool first_safe_in_truth = false;
  Eigen::Vector3d first_safe_W = Eigen::Vector3d::Zero();
  int site_looks = 0, site_looks_refused = 0;  // the landing objective's looks from low, and those the map refused
  double flight_s = 0, path_m = 0;
  int frames = 0;
  bool landed = false, safe = false;
  std::string landing_note;            // why it landed where it did, or why it could not
  Eigen::Vector3d touchdown = Eigen::Vector3d::Zero();
  double accuracy_10 = -1, accuracy_20 = -1, completeness_10 = -1, completeness_20 = -1;
  double wall_s = 0;
};

struct MissionSummary {
  std::vector<StrategyResult> results;
};

// Throws IoError (files), std::invalid_argument (flags, a start inside geometry) with one line.
MissionSummary runMission(const MissionJob& job);

}  // namespace autoland::mission
