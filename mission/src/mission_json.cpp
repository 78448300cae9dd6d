#include "mission_json.hpp"

#include "world.hpp"

#include <autoland/io/json_codecs.hpp>
#include <autoland/json/json_file.hpp>

#include <algorithm>

namespace autoland::mission {

using ojson = nlohmann::ordered_json;

ojson timingToJson(const FlightTimers& t, int frames, int descent_views, int collisions) {
  auto quantile = [](std::vector<double> v, double q) {
    if (v.empty()) return -1.0;
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  };
  const auto median = [&](const std::vector<double>& v) { return quantile(v, 0.5); };
  const double n = std::max(1, frames);
  return {{"render_ms_per_frame", t.render_ms / n}, {"map_ms_per_frame", t.map_ms / n}, {"detect_ms_per_frame", t.detect_ms / n},
          {"tsdf_ms_per_frame", t.tsdf_ms / n}, {"nbv_replans", t.nbv_ms.size()}, {"nbv_ms_per_replan_median", median(t.nbv_ms)},
          {"nbv_ms_per_replan_p95", quantile(t.nbv_ms, 0.95)}, {"nbv_ms_per_replan_max", quantile(t.nbv_ms, 1.0)},
          {"landing_planning_s", t.landing_planning_s}, {"descent_views", descent_views}, {"descent_views_s", 1e-3 * t.descent_views_ms},
          {"site_look_planning_s", t.site_look_planning_s},
          {"collisions", collisions}};
}

namespace {

ojson settingsToJson(const MissionJob& job) {
  ojson s = {{"duration_s", job.duration_s}, {"depth", job.depth}, {"seed", job.seed}, {"situation", job.situation},
             {"rate_hz", job.rate_hz}, {"detect_hz", job.detect_hz}, {"map_view_scale", job.map_view_scale}, {"descent_view_hz", job.descent_view_hz}, {"shadow_map_cell_m", job.shadow_map_cell_m}, {"v_max_mps", job.v_max_mps}, {"a_max_mps2", job.a_max_mps2},
             {"yaw_rate_max_rps", job.yaw_rate_max_rps}, {"mount_tilt_deg", job.mount_tilt_deg}, {"overlap", job.overlap},
             {"max_range_m", job.max_range_m}, {"clear_radius_m", job.clear_radius_m}, {"map_resolution_m", 0.5},
             {"methods", job.methods}, {"min_cluster_sites", job.min_cluster_sites}, {"objective", job.objective}};
  s["nbv"] = paramsToJson(job.nbv, plan::NbvParams::table());
  s["frontier"] = paramsToJson(job.frontier, plan::FrontierParams::table());
  return s;
}

ojson seriesToJson(const std::vector<SeriesPoint>& series) {
  ojson cols = ojson::array({"t_s", "unknown_m3", "known_m3", "u", "path_m", "frames", "sites", "clusters", "battery"});
  ojson rows = ojson::array();
  for (const SeriesPoint& s : series) {
    rows.push_back(ojson::array({s.t_s, s.unknown_m3, s.known_m3, s.u, s.path_m, s.frames, s.sites, s.clusters, s.battery}));
  }
  return {{"columns", cols}, {"rows", rows}};
}

}  // namespace

ojson strategyToJson(const FlownStrategy& f, const Flight& flight, const World& w, const MissionJob& job) {
  const StrategyResult& r = f.result;
  ojson j;
  j["format"] = "autoland-mission";
  j["version"] = 1;
  j["complete"] = true;
  j["strategy"] = r.strategy;
  j["scene"] = w.scene_id;
  j["scene_preset"] = w.recipe.params.preset;
  j["settings"] = settingsToJson(job);
  j["box"] = {{"min_W", io::vec3ToJson(w.box.min())}, {"max_W", io::vec3ToJson(w.box.max())}, {"flight_altitude_z", w.fly_z},
              {"tallest_surface_z", w.tallest_z}, {"measured_m3", r.series.empty() ? 0.0 : r.series.front().unknown_m3 + r.series.front().known_m3}};
  j["start_W"] = io::vec3ToJson(w.start);
  if (!flight.note().empty()) j["note"] = flight.note();
  j["exploration"] = {{"finished", flight.explorationFinished()}, {"stopped", flight.stopReason().empty() ? ojson(nullptr) : ojson(flight.stopReason())},
                      {"t50_s", r.t50_s >= 0 ? ojson(r.t50_s) : ojson(nullptr)}, {"t10_s", r.t10_s >= 0 ? ojson(r.t10_s) : ojson(nullptr)},
                      {"u_end", r.series.empty() ? 1.0 : r.series.back().u}};
  j["flight"] = {{"flight_s", r.flight_s}, {"path_m", r.path_m}, {"frames", r.frames}};
  const bool first = r.t_first_safe_s >= 0;
  j["objective"] = {{"name", job.objective},
                    {"t_first_safe_s", first ? ojson(r.t_first_safe_s) : ojson(nullptr)},
                    {"first_safe_W", first ? io::vec3ToJson(r.first_safe_W) : ojson(nullptr)},
                    {"first_safe_in_truth", first ? ojson(r.first_safe_in_truth) : ojson(nullptr)},
                    {"t_safe_touchdown_s", r.landed && r.safe ? ojson(r.flight_s) : ojson(nullptr)},
                    {"site_looks", r.site_looks}, {"site_looks_refused", r.site_looks_refused}};
  j["landing"] = flight.landingJson();
  j["landing"]["landed"] = r.landed;
  j["landing"]["safe"] = r.safe;
  j["landing"]["note"] = r.landing_note;
  ojson cl = ojson::array();
  for (std::size_t i = 0; i < f.clusters.size(); ++i) {
    cl.push_back({{"p_W", io::vec3ToJson(f.clusters[i])}, {"safe_in_truth", f.cluster_safe[i] ? true : false}});
  }
  j["clusters_best_first"] = cl;
  j["mesh"] = flight.meshJson();
  j["timing"] = timingToJson(flight.timers(), flight.frames(), flight.descentViews(), flight.collisions());
  j["timing"]["wall_s"] = r.wall_s;
  j["timing"]["simulated_s_per_wall_s"] = r.wall_s > 0 ? r.flight_s / r.wall_s : 0.0;
  j["series"] = seriesToJson(r.series);
  return j;
}

ojson comparisonToJson(const std::vector<std::string>& strategies) {
  ojson j;
  j["format"] = "autoland-mission-comparison";
  j["version"] = 1;
  j["complete"] = true;
  j["strategies"] = ojson::array();
  for (const std::string& s : strategies) j["strategies"].push_back({{"strategy", s}, {"mission", s + "/mission.json"}});
  return j;
}

}  // namespace autoland::mission
