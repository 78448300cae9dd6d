// The campaign's grid, its records and one shard's run (campaign.hpp); the merge and its files are in
// campaign_merge.cpp.
#include <autoland/mission/campaign.hpp>

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/mission/mission.hpp>
#include <autoland/scenes/scene.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace autoland::mission {

namespace fs = std::filesystem;
using json = nlohmann::json;

// ---------------------------------------------------------------- the grid

std::vector<std::uint64_t> CampaignSpec::seedRange(std::uint64_t first, std::uint64_t last) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t s = first; s <= last; ++s) out.push_back(s);
  return out;
}

std::vector<std::uint64_t> CampaignSpec::parseSeeds(const std::string& text) {
  const auto number = [&](const std::string& t) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 18) {
      throw std::invalid_argument("--seeds '" + text + "': seeds are A-B or A,B,C with whole numbers");
    }
    return static_cast<std::uint64_t>(std::stoull(t));
  };
  const auto dash = text.find('-');
  if (dash != std::string::npos) {
    const std::uint64_t a = number(text.substr(0, dash)), b = number(text.substr(dash + 1));
    if (b < a) throw std::invalid_argument("--seeds '" + text + "': the range runs backwards");
    if (b - a >= 1000000) throw std::invalid_argument("--seeds '" + text + "': more than a million seeds");
    return seedRange(a, b);
  }
  std::vector<std::uint64_t> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const auto comma = text.find(',', at);
    out.push_back(number(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at)));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

void CampaignSpec::validate() const {
  if (presets.empty() || seeds.empty() || strategies.empty()) {
    throw std::invalid_argument("campaign: the grid is empty (it needs presets, seeds and strategies)");
  }
  const std::vector<std::string> known = scenes::SceneParams::presets();
  for (const std::string& p : presets) {
    if (std::find(known.begin(), known.end(), p) == known.end()) throw std::invalid_argument("campaign: unknown scene preset '" + p + "'");
  }
  for (const std::string& s : strategies) {
    if (s != "nbv" && s != "lawnmower" && s != "frontier") {
      throw std::invalid_argument("campaign: unknown strategy '" + s + "' (nbv, lawnmower or frontier)");
    }
  }
  if (std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size()) throw std::invalid_argument("campaign: a seed is listed twice");
  if (objective != "volume" && objective != "landing") {
    throw std::invalid_argument("campaign: --objective must be volume or landing, got '" + objective + "'");
  }
  if (depth != "truth" && depth != "stereo") throw std::invalid_argument("campaign: --depth must be truth or stereo, got '" + depth + "'");
  if (!(duration_s > 0.0) || duration_s > 86400.0) throw std::invalid_argument("campaign: --duration-s must be in (0, 86400] s");
  if (!(altitude_m >= 2.0 && altitude_m <= 200.0)) throw std::invalid_argument("campaign: --altitude-m must be 2 to 200 m");
  if (methods.empty()) throw std::invalid_argument("campaign: --methods needs at least one method");
  if (confirm_looks < 1 || confirm_looks > 100) throw std::invalid_argument("campaign: --confirm-looks must be 1 to 100");
  if (!(detect_hz >= 0.0 && detect_hz <= 2.0)) throw std::invalid_argument("campaign: --detect-hz must be 0 (every frame) to 2 Hz");
  if (map_view_scale != 1 && map_view_scale != 2) throw std::invalid_argument("campaign: --map-view-scale must be 1 or 2");
  if (!(descent_view_hz >= 0.0 && descent_view_hz <= 2.0)) {
    throw std::invalid_argument("campaign: --descent-view-hz must be 0 (every state) to 2 Hz");
  }
  if (!(shadow_map_cell_m == 0.0 || (shadow_map_cell_m >= 0.005 && shadow_map_cell_m <= 0.5))) {
    throw std::invalid_argument("campaign: --shadow-map-cell-m must be 0 (shadows traced) or 0.005 to 0.5 m");
  }
  if (!(city_size_m >= 20.0 && city_size_m <= 1000.0)) throw std::invalid_argument("campaign: --city-size-m must be 20 to 1000 m");
}

json CampaignSpec::toJson() const {
  return {{"presets", presets}, {"seeds", seeds},          {"strategies", strategies},       {"objective", objective}, {"depth", depth},
          {"duration_s", duration_s}, {"altitude_m", altitude_m}, {"methods", methods},   {"preset", preset},
          {"confirm", confirm},   {"confirm_looks", confirm_looks}, {"city_size_m", city_size_m}, {"detect_hz", detect_hz},
          {"map_view_scale", map_view_scale}, {"descent_view_hz", descent_view_hz},
          {"shadow_map_cell_m", shadow_map_cell_m}};
}

CampaignSpec CampaignSpec::fromJson(const json& j, const std::string& where) {
  if (!j.is_object()) throw std::invalid_argument(where + ": a campaign is a JSON object");
  CampaignSpec s;
  const json known = s.toJson();
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!known.contains(it.key())) throw std::invalid_argument(where + ": unknown key '" + it.key() + "'");
    if (known.at(it.key()).type() != it.value().type() && !(known.at(it.key()).is_number() && it.value().is_number())) {
      throw std::invalid_argument(where + ": '" + it.key() + "' has the wrong type");
    }
  }
  try {
    if (j.contains("presets")) s.presets = j.at("presets").get<std::vector<std::string>>();
    if (j.contains("seeds")) s.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    if (j.contains("strategies")) s.strategies = j.at("strategies").get<std::vector<std::string>>();
    if (j.contains("objective")) s.objective = j.at("objective").get<std::string>();
    if (j.contains("depth")) s.depth = j.at("depth").get<std::string>();
    if (j.contains("duration_s")) s.duration_s = j.at("duration_s").get<double>();
    if (j.contains("altitude_m")) s.altitude_m = j.at("altitude_m").get<double>();
    if (j.contains("methods")) s.methods = j.at("methods").get<std::vector<std::string>>();
    if (j.contains("preset")) s.preset = j.at("preset").get<std::string>();
    if (j.contains("confirm")) s.confirm = j.at("confirm").get<bool>();
    if (j.contains("confirm_looks")) s.confirm_looks = j.at("confirm_looks").get<int>();
    if (j.contains("city_size_m")) s.city_size_m = j.at("city_size_m").get<double>();
    if (j.contains("detect_hz")) s.detect_hz = j.at("detect_hz").get<double>();
    if (j.contains("map_view_scale")) s.map_view_scale = j.at("map_view_scale").get<int>();
    if (j.contains("descent_view_hz")) s.descent_view_hz = j.at("descent_view_hz").get<double>();
    if (j.contains("shadow_map_cell_m")) s.shadow_map_cell_m = j.at("shadow_map_cell_m").get<double>();
  } catch (const json::exception& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  return s;
}

CampaignSpec CampaignSpec::fromFile(const fs::path& path) { return fromJson(readJsonFile(path), path.string()); }

std::string CampaignMission::id() const { return preset + "-s" + std::to_string(seed) + "-" + strategy; }

std::vector<CampaignMission> campaignGrid(const CampaignSpec& spec) {
  std::vector<CampaignMission> out;
  for (const std::string& p : spec.presets) {
    for (const std::uint64_t s : spec.seeds) {
      for (const std::string& st : spec.strategies) out.push_back({out.size(), p, st, s});
    }
  }
  return out;
}

// ---------------------------------------------------------------- records

namespace {

// The cause of a mission that did not end in a safe touchdown, from its mission.json (or "safe touchdown").
std::string causeOf(const json& m) {
  const json& landing = m.at("landing");
  const bool landed = landing.value("landed", false);
  const int collisions = m.contains("timing") ? m.at("timing").value("collisions", 0) : 0;
  if (collisions > 0) return "collision";
  if (landed) {
    if (landing.value("battery_left", 0.0) < 0.0) return "battery";  // touched down on a battery already spent
    if (landing.value("safe", false)) return "safe touchdown";
    const json& judged = landing.contains("judgement") ? landing.at("judgement") : json::object();
    const json because = judged.value("unsafe_because", json());
    return "unsafe touchdown (" + (because.is_string() ? because.get<std::string>() : std::string("not judged")) + ")";
  }
  const std::string note = landing.value("note", std::string());
  if (landing.value("battery_left", 0.0) < 0.0 || note.find("battery was down") != std::string::npos) return "battery";
  if (note.find("no cluster was found") != std::string::npos) return "no proposal";
  if (note.find("could be reached") != std::string::npos) return "no plan to a look point";
  if (note.find("confirmed") != std::string::npos) return "no confirmation";
  return note.empty() ? "no touchdown" : note;
}

}  // namespace

MissionRecord missionRecord(const CampaignMission& m, const std::string& depth, const json& mission, double wall_s) {
  MissionRecord r;
  r.index = m.index;
  r.id = m.id();
  r.preset = m.preset;
  r.strategy = m.strategy;
  r.seed = m.seed;
  r.depth = depth;
  r.wall_s = wall_s;
  const json& landing = mission.at("landing");
  r.landed = landing.value("landed", false);
  r.safe = landing.value("safe", false);
  r.note = landing.value("note", std::string());
  r.cause = causeOf(mission);
  std::map<std::string, int> failures;
  for (const json& t : landing.value("tries", json::array())) {
    if (t.value("outcome", std::string()).rfind("no plan: ", 0) == 0) ++failures[t.value("refused", std::string("other"))];
  }
  r.plan_failures.assign(failures.begin(), failures.end());
  r.battery_left = landing.value("battery_left", 0.0);
  if (mission.contains("flight")) {
    r.flight_s = mission.at("flight").value("flight_s", 0.0);
    r.path_m = mission.at("flight").value("path_m", 0.0);
  }
  if (r.landed && landing.contains("site_W")) {
    const json& p = landing.at("site_W");
    r.p_W = std::array<double, 3>{p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
    r.touchdown_s = r.flight_s - landing.value("began_s", 0.0);
  }
  return r;
}

json recordToJson(const MissionRecord& r) {
  json j = {{"index", r.index}, {"id", r.id},         {"preset", r.preset}, {"seed", r.seed},     {"strategy", r.strategy},
            {"depth", r.depth}, {"landed", r.landed}, {"safe", r.safe},     {"cause", r.cause},   {"note", r.note},
            {"touchdown_s", r.touchdown_s}, {"flight_s", r.flight_s}, {"path_m", r.path_m}, {"battery_left", r.battery_left},
            {"wall_s", r.wall_s}};
  j["p_W"] = r.p_W ? json(*r.p_W) : json(nullptr);
  json failures = json::object();
  for (const auto& [kind, n] : r.plan_failures) failures[kind] = n;
  j["plan_failures"] = failures;
  return j;
}

MissionRecord recordFromJson(const json& j, const std::string& where) {
  MissionRecord r;
  try {
    r.index = j.at("index").get<std::size_t>();
    r.id = j.at("id").get<std::string>();
    r.preset = j.at("preset").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.strategy = j.at("strategy").get<std::string>();
    r.depth = j.at("depth").get<std::string>();
    r.landed = j.at("landed").get<bool>();
    r.safe = j.at("safe").get<bool>();
    r.cause = j.at("cause").get<std::string>();
    r.note = j.at("note").get<std::string>();
    r.touchdown_s = j.at("touchdown_s").get<double>();
    r.flight_s = j.at("flight_s").get<double>();
    r.path_m = j.at("path_m").get<double>();
    r.battery_left = j.at("battery_left").get<double>();
    r.wall_s = j.at("wall_s").get<double>();
    if (!j.at("p_W").is_null()) r.p_W = j.at("p_W").get<std::array<double, 3>>();
    if (j.contains("plan_failures")) {  // records of the first campaigns have none
      for (auto it = j.at("plan_failures").begin(); it != j.at("plan_failures").end(); ++it) r.plan_failures.emplace_back(it.key(), it.value().get<int>());
    }
  } catch (const json::exception& e) {
    throw IoError(where + ": not a mission record (" + e.what() + ")");
  }
  return r;
}

// ---------------------------------------------------------------- a shard

namespace {

// The scene of a preset and seed, generated once into OUT/scenes (through a temporary directory and a rename, so
// that two shards needing it at once both end with the whole scene).
fs::path sceneFor(const CampaignSpec& spec, const fs::path& out, const CampaignMission& m) {
  const fs::path dir = out / "scenes" / (m.preset + "-" + std::to_string(m.seed));
  if (fs::exists(dir / "scene.json") && fs::exists(dir / "scene.ply")) return dir;
  scenes::SceneParams p = scenes::SceneParams::forPreset(m.preset);
  p.seed = m.seed;
  if (m.preset == "city-block") p.size_m = spec.city_size_m;
  const fs::path tmp = out / "scenes" / (".tmp-" + dir.filename().string() + "-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  scenes::writeScene(scenes::generateScene(p), tmp);
  fs::rename(tmp, dir, ec);
  if (ec) {
    fs::remove_all(tmp, ec);  // another shard made it first
    if (!fs::exists(dir / "scene.json")) throw IoError(dir.string() + ": the scene could not be written");
  }
  return dir;
}

MissionJob missionJobFor(const CampaignSpec& spec, const CampaignMission& m, const fs::path& scene, const fs::path& out) {
  MissionJob j;
  j.scene_dir = scene;
  j.out = out;
  j.strategy = m.strategy;
  j.objective = spec.objective;
  j.duration_s = spec.duration_s;
  j.depth = spec.depth;
  j.seed = m.seed;
  j.altitude_m = spec.altitude_m;
  j.methods = spec.methods;
  j.preset = spec.preset;
  j.confirm = spec.confirm;
  j.confirm_looks = spec.confirm_looks;
  j.detect_hz = spec.detect_hz;
  j.map_view_scale = spec.map_view_scale;
  j.descent_view_hz = spec.descent_view_hz;
  j.shadow_map_cell_m = spec.shadow_map_cell_m;
  j.mesh = false;  // mesh quality is measured on its own (docs/mission.md)
  return j;
}

// The missions a shard's records.jsonl holds; a torn last line is cut off the file.
std::set<std::size_t> recordedMissions(const fs::path& records) {
  std::set<std::size_t> done;
  if (!fs::exists(records)) return done;
  const std::string text = readTextFile(records);
  std::size_t at = 0, good_end = 0;
  while (at < text.size()) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;  // no newline: a torn write
    const json j = json::parse(text.substr(at, nl - at), nullptr, false);
    if (j.is_discarded()) {
      if (text.find('\n', nl + 1) != std::string::npos) throw IoError(records.string() + ": a damaged line before the last");
      break;
    }
    done.insert(recordFromJson(j, records.string()).index);
    at = good_end = nl + 1;
  }
  if (good_end < text.size()) fs::resize_file(records, good_end);
  return done;
}

}  // namespace

CampaignShardSummary runCampaignShard(const CampaignShardJob& job) {
  job.spec.validate();
  const std::vector<CampaignMission> grid = campaignGrid(job.spec);
  if (job.shard.k < 1 || job.shard.k > job.shard.n) throw std::invalid_argument("campaign: shard " + job.shard.tag() + " is outside its count");
  const fs::path dir = job.out / "shards" / job.shard.tag();
  ensureWritableDirectory(dir);
  const json description = {{"format", "autoland-campaign-shard"}, {"version", 1},
                            {"shard", {{"k", job.shard.k}, {"n", job.shard.n}}},
                            {"campaign", job.spec.toJson()}, {"missions", grid.size()}};
  const fs::path shard_json = dir / "shard.json";
  if (fs::exists(shard_json)) {
    const json before = readJsonFile(shard_json);
    const json& was = before.at("campaign");
    for (auto it = was.begin(); it != was.end(); ++it) {
      if (description.at("campaign").value(it.key(), json()) != it.value()) {
        throw IoError(shard_json.string() + ": a shard of another campaign (its " + it.key() + " differs); use another --out");
      }
    }
  } else {
    writeFileAtomic(shard_json, description.dump(1) + "\n");
  }
  const fs::path records = dir / "records.jsonl";
  const std::set<std::size_t> done = recordedMissions(records);
  CampaignShardSummary summary;
  for (const CampaignMission& m : grid) {
    if (!job.shard.owns(m.index)) continue;
    ++summary.missions;
    if (done.count(m.index)) {
      ++summary.skipped;
      continue;
    }
    const fs::path mission_dir = job.out / "missions" / m.id();
    const auto t0 = std::chrono::steady_clock::now();
    MissionRecord r;
    try {
      runMission(missionJobFor(job.spec, m, sceneFor(job.spec, job.out, m), mission_dir));
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r = missionRecord(m, job.spec.depth, readJsonFile(mission_dir / "mission.json"), wall_s);
    } catch (const IoError&) {
      throw;  // the disk, not the mission: the campaign cannot go on
    } catch (const std::exception& e) {
      r.index = m.index;
      r.id = m.id();
      r.preset = m.preset;
      r.strategy = m.strategy;
      r.seed = m.seed;
      r.depth = job.spec.depth;
      r.cause = "error";
      r.note = e.what();
      ++summary.failed;
    }
    appendLineDurable(records, recordToJson(r).dump());
    ++summary.run;
    if (job.progress) job.progress(m.id() + ": " + r.cause);
  }
  return summary;
}

}  // namespace autoland::mission
