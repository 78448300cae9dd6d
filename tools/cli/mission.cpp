// autoland mission
#include "cli.hpp"

#include <autoland/mission/mission.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace autoland::cli {

namespace {

struct MissionOptions {
  mission::MissionJob job;
  std::vector<double> start;
  std::string methods = "mittal";
  std::vector<std::string> frontier_params;  // NAME=VALUE
};

int runMission(MissionOptions& o) {
  if (o.start.size() == 3) o.job.start_W = vec3(o.start);
  o.job.methods = splitList(o.methods);
  for (const std::string& kv : o.frontier_params) {
    const auto [name, value] = splitPair(kv, "--frontier-param", "NAME=VALUE");
    setParamText(o.job.frontier, plan::FrontierParams::table(), name, value, "--frontier-param");
  }
  o.job.progress = [](const std::string& line) { showProgress("%s", line.c_str()); };
  const mission::MissionSummary s = mission::runMission(o.job);
  endProgress();
  for (const auto& r : s.results) {
    std::printf("mission %s: %d frames, %.1f s, %.1f m, u %.3f, t50 %s, t10 %s, %s%s; mesh accuracy %.3f / completeness %.3f (0.1 m); "
                "%.1f s wall -> %s\n",
                r.strategy.c_str(), r.frames, r.flight_s, r.path_m, r.series.empty() ? 1.0 : r.series.back().u,
                r.t50_s >= 0 ? (std::to_string(static_cast<int>(r.t50_s)) + " s").c_str() : "not reached",
                r.t10_s >= 0 ? (std::to_string(static_cast<int>(r.t10_s)) + " s").c_str() : "not reached",
                r.landed ? "landed " : "did not land: ", r.landed ? (r.safe ? "safe" : "UNSAFE") : r.landing_note.c_str(), r.accuracy_10,
                r.completeness_10, r.wall_s, r.dir.string().c_str());
  }
  return 0;
}

}  // namespace

void addMission(CLI::App& app, Commands& out) {
  auto o = std::make_shared<MissionOptions>();
  mission::MissionJob& j = o->job;
  CLI::App* m = app.add_subcommand("mission", "Fly a whole mission over a scene: explore, map, mesh, detect, land (docs/mission.md)");
  m->add_option("--scene", j.scene_dir, "Scene directory (scene.ply and scene.json of autoland scene generate)")->required();
  m->add_option("--strategy", j.strategy,
                "nbv (next-best-view), lawnmower, frontier (frontier tiles, a tour, flown without stopping), both (OUT/nbv, "
                "OUT/lawnmower, one page) or all (the three)")
      ->capture_default_str();
  m->add_option("--out", j.out, "Output directory (mission.json, mission.html, path.png, mesh.ply, mesh.glb, sites.json)")->required();
  m->add_option("--duration-s", j.duration_s, "Exploration budget in simulated seconds")->capture_default_str();
  m->add_option("--objective", j.objective,
                "volume (explore until the budget ends), or landing (land at the first site resolved safe; frontier also "
                "flies down to look at the most promising unresolved sites)")
      ->capture_default_str();
  m->add_option("--depth", j.depth, "truth, or stereo (SGBM on the rendered pair)")->capture_default_str();
  m->add_option("--seed", j.seed, "Seed of the exploration tree and the stereo noise")->capture_default_str();
  m->add_option("--situation", j.situation, "planned, low-battery or lost-link")->capture_default_str();
  m->add_option("--start", o->start, "X,Y,Z of the take-off point (default: inside the box's corner at the flight altitude)")
      ->delimiter(',')->expected(3);
  m->add_option("--rate-hz", j.rate_hz, "Camera frames per simulated second")->capture_default_str();
  m->add_option("--detect-hz", j.detect_hz, "Frames per simulated second the detectors see (0: every frame; the others map only)")
      ->capture_default_str();
  m->add_option("--descent-view-hz", j.descent_view_hz, "Views per simulated second on the landing's flights, into the map only (0: every state, at the camera's 2)")
      ->capture_default_str();
  m->add_option("--shadow-map-cell-m", j.shadow_map_cell_m, "The camera's shadows from a map along the sun with cells of this size, not traced (0: traced)")
      ->capture_default_str();
  m->add_option("--map-view-scale", j.map_view_scale, "Stereo: render and match the map-only views at 1/SCALE resolution (1 or 2)")
      ->capture_default_str();
  m->add_option("--v-max", j.v_max_mps, "Velocity limit (m/s)")->capture_default_str();
  m->add_option("--a-max", j.a_max_mps2, "Acceleration limit (m/s^2)")->capture_default_str();
  m->add_option("--yaw-rate", j.yaw_rate_max_rps, "Yaw rate limit (rad/s; Bircher et al.'s 0.5)")->capture_default_str();
  m->add_option("--altitude-m", j.altitude_m, "Flight altitude above the terrain at the start (raised to clear the box)")
      ->capture_default_str();
  m->add_option("--mount-tilt-deg", j.mount_tilt_deg, "Camera tilt from nadir toward body forward")->capture_default_str();
  m->add_option("--overlap", j.overlap, "Lawn-mower: overlap of neighbouring footprints")->capture_default_str();
  m->add_option("--frontier-param", o->frontier_params,
                "Frontier: NAME=VALUE (tile_m, min_cluster_cells, replan_s, exact_tour_max, reached_m, site_min_value, site_looks, "
                "site_seen_m; docs/mission.md)");
  m->add_option("--margin-m", j.margin_m, "The box stays this far inside the scene's terrain")->capture_default_str();
  m->add_option("--max-range", j.max_range_m, "Mapping range (m)")->capture_default_str();
  m->add_option("--battery-s", j.battery_s, "Battery in hover-seconds (0: 1.2 x duration, low-battery 0.5 x, plus the reserve to land from the far corner)")->capture_default_str();
  m->add_option("--methods", o->methods, "Detectors on every frame, comma-separated; the first one lands")->capture_default_str();
  m->add_option("--min-cluster-sites", j.min_cluster_sites, "A cluster is landed on only with this many sites")->capture_default_str();
  m->add_option("--preset", j.preset, "Preset of the landing method (default: its own; e.g. mittal's stereo)");
  m->add_flag("!--no-confirm", j.confirm, "Land on the chosen cluster without descending to confirm it first");
  m->add_option("--confirm-radius", j.confirm_radius_m, "A confirmation must find a resolved site this close (m)")
      ->check(CLI::Range(0.05, 10.0))->capture_default_str();
  m->add_option("--confirm-looks", j.confirm_looks, "Looks at the confirmation height, while hovering, until one confirms")
      ->check(CLI::Range(1, 100))->capture_default_str();
  m->add_flag("!--no-footprint-check", j.footprint_check,
              "Confirm only on a resolved detection, never on the footprint's plane alone");
  m->add_flag("!--no-mesh", j.mesh, "Skip the TSDF mesh");
  m->add_flag("--save-frames", j.save_frames, "Write the frames as a dataset in OUT[/strategy]/frames");
  out.push_back({m, "mission", [o] { return runMission(*o); }});
}

}  // namespace autoland::cli
