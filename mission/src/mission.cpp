// runMission: the job's checks, the world, each strategy's flight, and the files beside them (mission.json,
// exploration.png, mission.html).
#include "flight.hpp"
#include "mission_json.hpp"
#include "page.hpp"
#include "world.hpp"

#include <autoland/base/check.hpp>
#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/io/pictures.hpp>

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace autoland::mission {

namespace fs = std::filesystem;

namespace {

void validate(const MissionJob& j) {
  if (j.confirm_looks < 1 || j.confirm_looks > 100) {
    throw std::invalid_argument("--confirm-looks must be 1 to 100, got " + std::to_string(j.confirm_looks));
  }
  const std::string who = "mission";
  checkPositive(who, "--duration-s", j.duration_s);
  checkRange(who, "--duration-s", j.duration_s, 1e-3, 86400);
  if (j.strategy != "nbv" && j.strategy != "lawnmower" && j.strategy != "frontier" && j.strategy != "both" && j.strategy != "all") {
    throw std::invalid_argument("--strategy must be nbv, lawnmower, frontier, both or all, got '" + j.strategy + "'");
  }
  if (j.objective != "volume" && j.objective != "landing") {
    throw std::invalid_argument("--objective must be volume or landing, got '" + j.objective + "'");
  }
  if (j.depth != "truth" && j.depth != "stereo") throw std::invalid_argument("--depth must be truth or stereo, got '" + j.depth + "'");
  if (j.situation != "planned" && j.situation != "low-battery" && j.situation != "lost-link") {
    throw std::invalid_argument("--situation must be planned, low-battery or lost-link, got '" + j.situation + "'");
  }
  checkRange(who, "--rate-hz", j.rate_hz, 0.1, 30);
  if (j.detect_hz != 0.0) checkRange(who, "--detect-hz", j.detect_hz, 0.01, j.rate_hz);
  if (j.descent_view_hz != 0.0) checkRange(who, "--descent-view-hz", j.descent_view_hz, 0.01, j.rate_hz);
  if (j.shadow_map_cell_m != 0.0) checkRange(who, "--shadow-map-cell-m", j.shadow_map_cell_m, 0.005, 0.5);
  checkRange(who, "--v-max", j.v_max_mps, 0.1, 30);
  checkRange(who, "--a-max", j.a_max_mps2, 0.1, 30);
  checkRange(who, "--yaw-rate", j.yaw_rate_max_rps, 0.01, 10);
  checkRange(who, "--altitude-m", j.altitude_m, 2, 200);
  checkRange(who, "--mount-tilt-deg", j.mount_tilt_deg, 0, 60);
  checkRange(who, "--overlap", j.overlap, 0, 0.9);
  checkRange(who, "--margin-m", j.margin_m, 0, 1000);
  checkRange(who, "--max-range", j.max_range_m, 1, 200);
  checkRange(who, "--clear-radius", j.clear_radius_m, 0, 20);
  checkRange(who, "--battery-s", j.battery_s, 0, 1e6);
  if (j.min_cluster_sites < 1 || j.min_cluster_sites > 1000000) throw std::invalid_argument("--min-cluster-sites must be 1 to 1e6");
  if (j.map_view_scale != 1 && j.map_view_scale != 2) throw std::invalid_argument("--map-view-scale must be 1 or 2");
  if (j.map_stride < 1 || j.map_stride > 64) throw std::invalid_argument("the mapping stride must be 1 to 64");
  if (j.methods.empty()) throw std::invalid_argument("--methods needs at least one method");
  if (j.start_W && !j.start_W->allFinite()) throw std::invalid_argument("--start must be finite");
  j.nbv.validate();
  j.frontier.validate();
  j.planner.validate();
}

}  // namespace

MissionSummary runMission(const MissionJob& job) {
  validate(job);
  if (!fs::exists(job.scene_dir / "scene.ply") || !fs::exists(job.scene_dir / "scene.json")) {
    throw IoError(job.scene_dir.string() + " is not a scene directory (scene.ply and scene.json are needed)");
  }
  // A re-run into the same directory first removes what claimed a finished mission, before anything else.
  const bool several = job.strategy == "both" || job.strategy == "all";
  std::vector<std::string> strategies = job.strategy == "both"  ? std::vector<std::string>{"nbv", "lawnmower"}
                                        : job.strategy == "all" ? std::vector<std::string>{"nbv", "lawnmower", "frontier"}
                                                                : std::vector<std::string>{job.strategy};
  std::error_code ec;
  for (const char* f : {"mission.json", "mission.html", "exploration.png"}) fs::remove(job.out / f, ec);
  for (const std::string& s : strategies) {
    for (const char* f : {"mission.json", "path.png"}) fs::remove(job.out / s / f, ec);
  }
  plan::restartPlannerRandomness();  // the mission plans as in a fresh process, whatever flew before
  const World w = loadWorld(job);
  {  // A battery that cannot take off and land again where it started is refused before flying.
    const Battery battery(job, w.box);
    const double reserve = battery.reserveFor(w.start, Eigen::Vector3d(w.start.x(), w.start.y(), w.ground_z));
    if (battery.charge() <= reserve) {
      throw std::invalid_argument("--battery-s " + oneDecimal(battery.charge()) + " is no more than the reserve to land from the start (" +
                                  oneDecimal(reserve) + " hover-seconds): the UAV could not take off");
    }
  }
  ensureWritableDirectory(job.out);
  const TopView view = topView(w);
  MissionSummary summary;
  std::vector<FlownStrategy> flown;
  std::vector<nlohmann::ordered_json> docs;
  for (const std::string& s : strategies) {
    const fs::path dir = several ? job.out / s : job.out;
    ensureWritableDirectory(dir);
    Flight flight(w, job, s, dir);
    FlownStrategy f = flight.run();
    io::writePng(dir / "path.png", pathPicture(view, f));
    docs.push_back(strategyToJson(f, flight, w, job));
    if (several) writeFileAtomic(dir / "mission.json", docs.back().dump(1) + "\n");
    summary.results.push_back(f.result);
    flown.push_back(std::move(f));
  }
  io::writePng(job.out / "exploration.png", explorationPlot(flown));
  // mission.json first (it is complete when written), the page that presents it after it.
  const nlohmann::ordered_json mission = several ? comparisonToJson(strategies) : docs.front();
  writeFileAtomic(job.out / "mission.json", mission.dump(1) + "\n");
  writeMissionPage(flown, view, w.box, job, w.scene_id, job.out / "mission.html");
  return summary;
}

}  // namespace autoland::mission
