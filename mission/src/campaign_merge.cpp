// The campaign's merge (campaign.hpp): every shard's records joined, checked against the grid, counted per condition,
// and written as campaign.json, missions.csv and report.html.
#include <autoland/mission/campaign.hpp>

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/eval/page.hpp>
#include <autoland/json/json_file.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

namespace autoland::mission {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

struct ShardFiles {
  io::ShardSpec spec;
  fs::path dir;
  json campaign;
};

std::vector<ShardFiles> readShards(const fs::path& out) {
  const fs::path root = out / "shards";
  if (!fs::is_directory(root)) throw IoError(root.string() + ": no shards (run autoland campaign --out " + out.string() + " first)");
  std::vector<ShardFiles> shards;
  for (const auto& e : fs::directory_iterator(root)) {
    if (!e.is_directory() || !fs::exists(e.path() / "shard.json")) continue;
    const json d = readJsonFile(e.path() / "shard.json");
    if (d.value("format", std::string()) != "autoland-campaign-shard") throw IoError((e.path() / "shard.json").string() + ": not a campaign shard");
    ShardFiles s;
    s.spec.k = d.at("shard").at("k").get<int>();
    s.spec.n = d.at("shard").at("n").get<int>();
    s.dir = e.path();
    s.campaign = d.at("campaign");
    shards.push_back(std::move(s));
  }
  if (shards.empty()) throw IoError(root.string() + ": no shards");
  std::sort(shards.begin(), shards.end(), [](const ShardFiles& a, const ShardFiles& b) { return a.spec.k < b.spec.k; });
  const ShardFiles& first = shards.front();
  for (const ShardFiles& s : shards) {
    if (s.spec.n != first.spec.n) throw IoError(s.dir.string() + ": shards of different counts (" + first.spec.tag() + " and " + s.spec.tag() + ")");
    for (auto it = first.campaign.begin(); it != first.campaign.end(); ++it) {
      if (s.campaign.value(it.key(), json()) != it.value()) {
        throw IoError(s.dir.string() + ": a shard of another campaign (its " + it.key() + " differs from " + first.dir.filename().string() + "'s)");
      }
    }
  }
  for (int k = 1; k <= first.spec.n; ++k) {
    if (std::none_of(shards.begin(), shards.end(), [k](const ShardFiles& s) { return s.spec.k == k; })) {
      throw IoError(root.string() + ": shard " + std::to_string(k) + " of " + std::to_string(first.spec.n) + " is missing");
    }
  }
  return shards;
}

std::vector<CampaignCondition> conditionsOf(const std::vector<MissionRecord>& records) {
  std::map<std::tuple<std::string, std::string, std::string>, CampaignCondition> by;
  std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, int>> causes, failures;
  for (const MissionRecord& r : records) {
    for (const auto& key : {std::make_tuple(r.preset, r.strategy, r.depth), std::make_tuple(std::string("all"), std::string("all"), std::string("all"))}) {
      CampaignCondition& c = by[key];
      std::tie(c.preset, c.strategy, c.depth) = key;
      ++c.missions;
      c.landed += r.landed ? 1 : 0;
      c.landed_safe += r.safeTouchdown() ? 1 : 0;
      if (!r.safeTouchdown()) ++causes[key][r.cause];
      for (const auto& [kind, n] : r.plan_failures) failures[key][kind] += n;
      if (r.landed) {
        c.touchdown_s.push_back(r.touchdown_s);
        c.flight_s.push_back(r.flight_s);
        c.battery_used.push_back(1.0 - r.battery_left);
      }
    }
  }
  std::vector<CampaignCondition> out;
  for (auto& [key, c] : by) {
    for (const auto& [cause, n] : causes[key]) c.causes.emplace_back(cause, n);
    for (const auto& [kind, n] : failures[key]) c.plan_failures.emplace_back(kind, n);
    std::sort(c.causes.begin(), c.causes.end(), [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
    out.push_back(c);
  }
  // The whole campaign last.
  std::stable_partition(out.begin(), out.end(), [](const CampaignCondition& c) { return c.preset != "all"; });
  return out;
}

ojson intervalJson(int k, int n) {
  const eval::Interval i = eval::wilsonInterval(k, n);
  const auto num = [](double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); };
  return {{"k", k}, {"n", n}, {"share", num(i.value)}, {"lo", num(i.lo)}, {"hi", num(i.hi)}};
}

double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(at));
  const double f = at - static_cast<double>(i);
  return i + 1 < sorted.size() ? sorted[i] * (1.0 - f) + sorted[i + 1] * f : sorted[i];
}

}  // namespace

ojson distributionJson(std::vector<double> v) {
  ojson j = {{"n", v.size()}};
  if (v.empty()) return j;
  std::sort(v.begin(), v.end());
  j["min"] = v.front();
  j["p10"] = quantile(v, 0.1);
  j["median"] = quantile(v, 0.5);
  j["p90"] = quantile(v, 0.9);
  j["max"] = v.back();
  return j;
}

namespace {

ojson conditionJson(const CampaignCondition& c) {
  ojson causes = ojson::object();
  for (const auto& [cause, n] : c.causes) causes[cause] = n;
  return {{"preset", c.preset}, {"strategy", c.strategy}, {"depth", c.depth}, {"missions", c.missions}, {"landed", c.landed},
          {"landed_safe", c.landed_safe}, {"landing_rate", intervalJson(c.landed, c.missions)},
          // A touchdown that is not safe for any reason (the truth's judgement, a spent battery, a collision) counts
          // against the safe share.
          {"safe_share_of_landings", intervalJson(c.landed_safe, c.landed)},
          {"safe_touchdown_rate", intervalJson(c.landed_safe, c.missions)}, {"causes", causes},
          {"touchdown_s", distributionJson(c.touchdown_s)}, {"flight_s", distributionJson(c.flight_s)},
          {"battery_used", distributionJson(c.battery_used)}, {"plan_failures", [&c] {
             ojson f = ojson::object();
             for (const auto& [kind, n] : c.plan_failures) f[kind] = n;
             return f;
           }()}};
}

std::string csvText(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

void writeCsv(const std::vector<MissionRecord>& records, const fs::path& path) {
  std::ostringstream o;
  o << "index,id,preset,seed,strategy,depth,landed,safe,cause,touchdown_s,flight_s,path_m,battery_left,wall_s,x,y,z,note\n";
  for (const MissionRecord& r : records) {
    o << r.index << "," << r.id << "," << r.preset << "," << r.seed << "," << r.strategy << "," << r.depth << "," << (r.landed ? 1 : 0) << ","
      << (r.safe ? 1 : 0) << "," << csvText(r.cause) << "," << r.touchdown_s << "," << r.flight_s << "," << r.path_m << "," << r.battery_left
      << "," << r.wall_s << ",";
    if (r.p_W) {
      o << (*r.p_W)[0] << "," << (*r.p_W)[1] << "," << (*r.p_W)[2];
    } else {
      o << ",,";
    }
    o << "," << csvText(r.note) << "\n";
  }
  writeFileAtomic(path, o.str());
}

std::string cell(int k, int n) {
  const eval::Interval i = eval::wilsonInterval(k, n);
  if (n == 0) return "<td>&ndash;</td>";
  return "<td>" + std::to_string(k) + " / " + std::to_string(n) + " = " + eval::formatFixed(i.value, 3) + " <span class=ci>[" +
         eval::formatFixed(i.lo, 3) + ", " + eval::formatFixed(i.hi, 3) + "]</span></td>";
}

void writeReport(const CampaignResult& r, const fs::path& out) {
  using eval::htmlEscape;
  std::ostringstream h;
  h << "<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>autoland campaign</title><style>" << eval::pageStyle()
    << "</style><script>" << eval::pageSelfCheckScript() << "</script></head><body data-status=loading><h1>Campaign: " << r.records.size() << " missions</h1><p>"
    << htmlEscape(std::to_string(r.spec.presets.size()) + " scene presets x " + std::to_string(r.spec.seeds.size()) + " seeds x " +
                  std::to_string(r.spec.strategies.size()) + " strategies, depth " + r.spec.depth + ", " +
                  eval::formatFixed(r.spec.duration_s, 0) + " s of exploration" +
                  (r.spec.objective == "landing" ? " (until the first reachable site resolved safe)" : "") + " at " + eval::formatFixed(r.spec.altitude_m, 1) +
                  " m, landing by " + r.spec.methods.front() + (r.spec.confirm ? ", descend and confirm" : ""))
    << ". Each touchdown judged against the scene's exact geometry; Wilson 95 % intervals.</p>"
    << "<table data-table=conditions><tr><th>preset</th><th>strategy</th><th>depth</th><th>landed</th><th>safe share of "
       "landings</th><th>safe touchdowns</th><th>why not</th></tr>";
  for (const CampaignCondition& c : r.conditions) {
    std::string why;
    for (const auto& [cause, n] : c.causes) why += (why.empty() ? "" : "; ") + cause + " " + std::to_string(n);
    h << "<tr><td>" << htmlEscape(c.preset) << "</td><td>" << htmlEscape(c.strategy) << "</td><td>" << htmlEscape(c.depth) << "</td>"
      << cell(c.landed, c.missions) << cell(c.landed_safe, c.landed) << cell(c.landed_safe, c.missions) << "<td>" << htmlEscape(why)
      << "</td></tr>";
  }
  h << "</table><h2>Time and energy of the touchdowns</h2><p>Of the missions that touched down: the landing from its start "
       "to touchdown, the whole flight, the share of the battery used; median [10th, 90th percentile] (min to max).</p>"
       "<table data-table=distributions><tr><th>preset</th><th>strategy</th><th>depth</th><th>touchdowns</th><th>landing</th>"
       "<th>flight</th><th>battery used</th></tr>";
  const auto dist = [](const std::vector<double>& v, const std::string& unit, int digits) {
    const ojson d = distributionJson(v);
    if (v.empty()) return std::string("<td>&ndash;</td>");
    const auto f = [&](const char* k) { return eval::formatFixed(d.at(k).get<double>(), digits); };
    return "<td>" + f("median") + unit + " [" + f("p10") + ", " + f("p90") + "] <span class=ci>(" + f("min") + " to " + f("max") + ")</span></td>";
  };
  for (const CampaignCondition& c : r.conditions) {
    h << "<tr><td>" << htmlEscape(c.preset) << "</td><td>" << htmlEscape(c.strategy) << "</td><td>" << htmlEscape(c.depth) << "</td><td>"
      << c.touchdown_s.size() << "</td>" << dist(c.touchdown_s, " s", 1) << dist(c.flight_s, " s", 1) << dist(c.battery_used, "", 2) << "</tr>";
  }
  h << "</table><h2>Why the planner refused a landing's try</h2><p>Every try of a landing that ended in \"no plan\" (a "
       "mission may have several), by the planner's reason: the look point within the UAV's inflation of an occupied "
       "cell or of unknown space, the approach point above the site blocked, RRT* without a path within its budget."
       "</p><table data-table=plan_failures><tr><th>preset</th><th>strategy</th><th>depth</th><th>refusals</th></tr>";
  for (const CampaignCondition& c : r.conditions) {
    std::string kinds;
    for (const auto& [kind, n] : c.plan_failures) kinds += (kinds.empty() ? "" : "; ") + kind + " " + std::to_string(n);
    h << "<tr><td>" << htmlEscape(c.preset) << "</td><td>" << htmlEscape(c.strategy) << "</td><td>" << htmlEscape(c.depth) << "</td><td>"
      << (kinds.empty() ? std::string("none") : htmlEscape(kinds)) << "</td></tr>";
  }
  h << "</table><h2>Missions</h2><table data-table=missions><tr><th>mission</th><th>outcome</th><th>touchdown after</th>"
       "<th>path</th><th>battery left</th><th>its words</th></tr>";
  for (const MissionRecord& m : r.records) {
    const std::string page = "missions/" + m.id + "/mission.html";
    const std::string path_png = "missions/" + m.id + "/path.png";
    h << "<tr><td><a href=\"" << htmlEscape(page) << "\">" << htmlEscape(m.id) << "</a></td><td>" << htmlEscape(m.cause) << "</td><td>"
      << (m.touchdown_s >= 0 ? eval::formatFixed(m.touchdown_s, 1) + " s" : std::string("&ndash;")) << "</td><td><a href=\""
      << htmlEscape(path_png) << "\">" << eval::formatFixed(m.path_m, 0) << " m</a></td><td>" << eval::formatFixed(m.battery_left, 2) << "</td><td>" << htmlEscape(m.note)
      << "</td></tr>";
  }
  h << "</table><p>Files beside this page: <code>campaign.json</code>, <code>missions.csv</code>, "
       "<code>missions/&lt;id&gt;/</code> (each mission's page, path over the class map and mission.json).</p></body></html>\n";
  writeFileAtomic(out / "report.html", h.str());
}

}  // namespace

CampaignResult mergeCampaign(const fs::path& out) {
  const std::vector<ShardFiles> shards = readShards(out);
  CampaignResult r;
  r.spec = CampaignSpec::fromJson(shards.front().campaign, (shards.front().dir / "shard.json").string());
  const std::vector<CampaignMission> grid = campaignGrid(r.spec);
  std::vector<std::optional<MissionRecord>> by_index(grid.size());
  std::vector<std::string> from(grid.size());
  for (const ShardFiles& s : shards) {
    const fs::path records = s.dir / "records.jsonl";
    if (!fs::exists(records)) continue;
    std::istringstream in(readTextFile(records));
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const json j = json::parse(line, nullptr, false);
      if (j.is_discarded()) throw IoError(records.string() + ": a torn or damaged line (rerun the shard to repair it)");
      MissionRecord m = recordFromJson(j, records.string());
      if (m.index >= grid.size() || m.id != grid[m.index].id()) throw IoError(records.string() + ": a mission the campaign's grid does not have (" + m.id + ")");
      if (by_index[m.index]) throw IoError("mission " + m.id + " is recorded twice: in " + from[m.index] + " and " + s.spec.tag());
      from[m.index] = s.spec.tag();
      by_index[m.index] = std::move(m);
    }
  }
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!by_index[i]) {
      throw IoError("mission " + grid[i].id() + " (shard " + std::to_string(i % shards.front().spec.n + 1) + ") is not recorded yet: rerun its shard");
    }
    r.records.push_back(*by_index[i]);
  }
  r.conditions = conditionsOf(r.records);
  ojson j;
  j["format"] = "autoland-campaign";
  j["version"] = 1;
  j["campaign"] = ojson::parse(r.spec.toJson().dump());
  ojson conds = ojson::array();
  for (const CampaignCondition& c : r.conditions) conds.push_back(conditionJson(c));
  j["conditions"] = conds;
  ojson missions = ojson::array();
  for (const MissionRecord& m : r.records) {
    json mj = recordToJson(m);
    mj.erase("wall_s");  // what is measured, not computed, stays in the shards' records and missions.csv
    missions.push_back(ojson::parse(mj.dump()));
  }
  j["missions"] = missions;
  writeFileAtomic(out / "campaign.json", j.dump(1) + "\n");
  writeCsv(r.records, out / "missions.csv");
  writeReport(r, out);
  return r;
}

}  // namespace autoland::mission
