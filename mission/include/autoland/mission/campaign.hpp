// `autoland campaign` (docs/mission.md, "Campaigns"): a grid of seeded missions, run in shards and merged, with the
// landing rate, the safe share of the landings and the share of missions that end in a safe touchdown per condition,
// and every mission that does not end in one sorted into a named cause.
// Mission i of the grid (presets x seeds x strategies, in that order) belongs to shard i mod N + 1. A shard writes
// OUT/shards/shard-K-of-N/shard.json (the campaign it belongs to) and appends a line to its records.jsonl when a
// mission has finished; OUT/missions/<id>/ holds each mission's own files, OUT/scenes/<preset>-<seed>/ the scenes the
// campaign generates from their seeds. A rerun of a shard skips the missions it has recorded and redoes the others
// (a torn last line is cut); a shard of another campaign is refused in one line naming what differs. The merge reads
// every shard and writes campaign.json, missions.csv and report.html; it equals a one-process run (shard 1/1).
#pragma once

#include <autoland/io/shard.hpp>

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace autoland::mission {

struct CampaignSpec {
  // Scene presets, generated from each seed: the two of the paper's dataset and its four comparison sites.
  std::vector<std::string> presets = {"rubble-field", "city-block", "open-area", "road-rubble", "pancake-street", "partial-house"};
  // Scene seeds; each mission flies with its scene's seed. The default grid keeps clear of the seeds 1 to 3 that the
  // tests, the tuning and docs/results.md use.
  std::vector<std::uint64_t> seeds = seedRange(101, 150);
  std::vector<std::string> strategies = {"lawnmower"};
  std::string objective = "volume";     // MissionJob::objective: volume, or landing (stop at the first reachable safe site)
  std::string depth = "stereo";         // truth or stereo
  double duration_s = 60.0;             // the exploration budget
  double altitude_m = 6.0;              // the survey above the terrain (raised to clear the box's geometry)
  double detect_hz = 0.0;               // the detectors' rate (MissionJob::detect_hz; 0: every frame of the camera's 2 Hz)
  int map_view_scale = 1;               // MissionJob::map_view_scale
  double descent_view_hz = 0.0;         // MissionJob::descent_view_hz (0: every state of the landing's flights)
  double shadow_map_cell_m = 0.0;       // MissionJob::shadow_map_cell_m (0: shadows traced)
  std::vector<std::string> methods = {"mittal+map"};  // the first lands
  std::string preset;                   // the landing method's preset ("": its own)
  bool confirm = true;                  // descend and confirm
  int confirm_looks = 8;
  double city_size_m = 70.0;            // the side of city-block scenes

  static std::vector<std::uint64_t> seedRange(std::uint64_t first, std::uint64_t last);
  // "A-B" (A <= B) or "A,B,C"; std::invalid_argument naming the text.
  static std::vector<std::uint64_t> parseSeeds(const std::string& text);
  // std::invalid_argument with one line: an empty grid, an unknown preset, strategy or depth, a duration of zero.
  void validate() const;
  nlohmann::json toJson() const;
  // The spec of a campaign file or a shard.json (keys as toJson writes them; missing keys keep their defaults);
  // std::invalid_argument naming an unknown key or a value of the wrong type, with `where`.
  static CampaignSpec fromJson(const nlohmann::json& j, const std::string& where);
  // A campaign file: IoError when it cannot be read or is not JSON, else as fromJson.
  static CampaignSpec fromFile(const std::filesystem::path& path);
};

struct CampaignMission {
  std::size_t index = 0;
  std::string preset, strategy;
  std::uint64_t seed = 0;
  std::string id() const;  // "<preset>-s<seed>-<strategy>"
};
std::vector<CampaignMission> campaignGrid(const CampaignSpec& spec);

// A finished mission as records.jsonl and campaign.json keep it.
struct MissionRecord {
  std::size_t index = 0;
  std::string id, preset, strategy, depth;
  std::uint64_t seed = 0;
  bool landed = false, safe = false;
  // "safe touchdown", or why not: "no proposal", "no plan to a look point", "no confirmation", "battery",
  // "collision", "unsafe touchdown" (off the surface, on debris), "error" (the mission threw; note has the message).
  std::string cause;
  std::string note;                        // the mission's own words
  std::optional<std::array<double, 3>> p_W;  // the touchdown (world frame, as mission.json)
  double touchdown_s = -1.0;               // from the start of the landing to touchdown; -1 without one
  double flight_s = 0.0, path_m = 0.0, battery_left = 0.0, wall_s = 0.0;
  // The landing's tries that found no plan, by the kind of the planner's refusal (each try's `refused`, the name of
  // plan::PlanningError's kind: "goal near an obstacle", "goal in unknown space", "approach point blocked", "site covered", "RRT*
  // budget", ...; "other" for a try without one).
  std::vector<std::pair<std::string, int>> plan_failures;
  bool safeTouchdown() const { return cause == "safe touchdown"; }
};
// The record of a mission from its mission.json (a parsed document).
MissionRecord missionRecord(const CampaignMission& m, const std::string& depth, const nlohmann::json& mission, double wall_s);
nlohmann::json recordToJson(const MissionRecord& r);
MissionRecord recordFromJson(const nlohmann::json& j, const std::string& where);

struct CampaignShardJob {
  CampaignSpec spec;
  std::filesystem::path out;
  io::ShardSpec shard;
  std::function<void(const std::string&)> progress;  // a line per mission
};
struct CampaignShardSummary {
  int missions = 0;  // the shard's
  int skipped = 0;   // recorded by an earlier run
  int run = 0, failed = 0;  // flown now; of them, threw
};
// IoError / std::invalid_argument with one line where the campaign cannot go on (another campaign's shard in OUT, a
// full disk); a mission that throws is recorded with cause "error" and the campaign goes on.
CampaignShardSummary runCampaignShard(const CampaignShardJob& job);

// Per condition (preset, strategy, depth) and over all: the counts and their Wilson intervals (95 %).
struct CampaignCondition {
  std::string preset, strategy, depth;  // "all" in each for the whole campaign
  int missions = 0, landed = 0, landed_safe = 0;
  std::vector<std::pair<std::string, int>> causes;  // of the missions that did not end in a safe touchdown
  std::vector<std::pair<std::string, int>> plan_failures;  // the landing tries refused by the planner, by kind
  // Of the missions that touched down, by index: the landing's time (from its start to touchdown), the whole
  // flight's, and the share of the battery used.
  std::vector<double> touchdown_s, flight_s, battery_used;
};
// A distribution's summary (campaign.json): n, min, p10, median, p90, max (linear between order statistics); only n
// when empty.
nlohmann::ordered_json distributionJson(std::vector<double> values);
struct CampaignResult {
  CampaignSpec spec;
  std::vector<MissionRecord> records;  // by index
  std::vector<CampaignCondition> conditions;
};
// Joins the shards in OUT/shards into OUT/campaign.json, missions.csv and report.html. IoError naming what is wrong:
// no shard, shards of other campaigns or counts, a shard or a mission missing, a mission recorded twice.
CampaignResult mergeCampaign(const std::filesystem::path& out);

}  // namespace autoland::mission
