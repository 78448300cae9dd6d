// Campaigns (mission/campaign.hpp) on what shows each rule without flying: the grid and its bad input, the cause of
// each kind of mission.json, and the merge of shards written by hand (docs/conventions.md, "Campaigns").
#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/mission/campaign.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

namespace autoland::mission {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TEST(MissionCampaign, TheGridIsPresetsBySeedsByStrategiesAndItsBadInputIsOneLine) {
  CampaignSpec s;
  s.presets = {"rubble-field", "city-block"};
  s.seeds = CampaignSpec::parseSeeds("7-9");
  s.strategies = {"lawnmower", "nbv"};
  const std::vector<CampaignMission> grid = campaignGrid(s);
  ASSERT_EQ(grid.size(), 12u);
  EXPECT_EQ(grid[0].id(), "rubble-field-s7-lawnmower");
  EXPECT_EQ(grid[1].id(), "rubble-field-s7-nbv");
  EXPECT_EQ(grid[6].id(), "city-block-s7-lawnmower");
  EXPECT_EQ(grid[11].index, 11u);
  EXPECT_EQ(CampaignSpec::parseSeeds("5,3"), (std::vector<std::uint64_t>{5, 3}));
  EXPECT_THROW(CampaignSpec::parseSeeds("9-7"), std::invalid_argument);  // backwards
  EXPECT_THROW(CampaignSpec::parseSeeds("x"), std::invalid_argument);
  const auto refused = [&](auto change, const char* what) {
    CampaignSpec bad = s;
    change(bad);
    try {
      bad.validate();
      ADD_FAILURE() << what << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  refused([](CampaignSpec& c) { c.seeds.clear(); }, "an empty grid");
  refused([](CampaignSpec& c) { c.presets = {"moon"}; }, "an unknown preset");
  refused([](CampaignSpec& c) { c.strategies = {"spiral"}; }, "an unknown strategy");
  refused([](CampaignSpec& c) { c.duration_s = 0.0; }, "a duration of zero");
  refused([](CampaignSpec& c) { c.objective = "speed"; }, "an unknown objective");
  refused([](CampaignSpec& c) { c.descent_view_hz = 3.0; }, "a descent view rate above the camera's");
  refused([](CampaignSpec& c) { c.descent_view_hz = -1.0; }, "a negative descent view rate");
  refused([](CampaignSpec& c) { c.shadow_map_cell_m = 0.001; }, "a shadow map's cell below 5 mm");
  EXPECT_THROW(CampaignSpec::fromJson(json{{"seedz", {1}}}, "c.json"), std::invalid_argument);
  EXPECT_THROW(CampaignSpec::fromJson(json{{"seeds", "1-3"}}, "c.json"), std::invalid_argument);
  s.objective = "landing";
  s.descent_view_hz = 1.0;
  s.shadow_map_cell_m = 0.02;
  const CampaignSpec back = CampaignSpec::fromJson(s.toJson(), "c.json");
  EXPECT_EQ(back.toJson(), s.toJson());
  EXPECT_EQ(back.objective, "landing");
  EXPECT_EQ(back.descent_view_hz, 1.0);
  EXPECT_EQ(back.shadow_map_cell_m, 0.02);
  // A shard.json written before the objective was a key is the paper's objective.
  json before = s.toJson();
  before.erase("objective");
  EXPECT_EQ(CampaignSpec::fromJson(before, "shard.json").objective, "volume");
}

json missionJson(bool landed, bool safe, const std::string& note, double battery_left = 0.3, int collisions = 0) {
  json landing = {{"landed", landed}, {"safe", safe}, {"note", note}, {"battery_left", battery_left}, {"began_s", 30.0}};
  if (landed) {
    landing["site_W"] = {1.0, 2.0, 0.5};
    landing["judgement"] = {{"safe", safe}, {"on_surface", true}, {"unsafe_because", safe ? json(nullptr) : json("step")}};
  }
  return {{"landing", landing}, {"flight", {{"flight_s", 52.5}, {"path_m", 140.0}}}, {"timing", {{"collisions", collisions}}}};
}

TEST(MissionCampaign, EveryMissionThatDoesNotEndInASafeTouchdownHasANamedCause) {
  const CampaignMission m{3, "rubble-field", "lawnmower", 7};
  const auto cause = [&](const json& j) { return missionRecord(m, "stereo", j, 1.0).cause; };
  EXPECT_EQ(cause(missionJson(true, true, "cluster ranked 1 (5 sites)")), "safe touchdown");
  EXPECT_EQ(cause(missionJson(true, false, "cluster ranked 1")), "unsafe touchdown (step)");  // the truth's reason
  EXPECT_EQ(cause(missionJson(true, true, "cluster ranked 1", -0.2)), "battery");
  EXPECT_EQ(cause(missionJson(true, true, "cluster ranked 1", 0.3, 2)), "collision");
  EXPECT_EQ(cause(missionJson(false, false, "no cluster was found to land on")), "no proposal");
  EXPECT_EQ(cause(missionJson(false, false, "no cluster could be reached")), "no plan to a look point");
  EXPECT_EQ(cause(missionJson(false, false, "no cluster was confirmed from where the rig resolves its footprint")), "no confirmation");
  json tried = missionJson(true, true, "cluster ranked 2");
  tried["landing"]["tries"] = {{{"outcome", "no plan: the goal is 1.12 m from an obstacle (the UAV needs 1.33 m)"}, {"refused", "goal near an obstacle"}},
                               {{"outcome", "no plan: the goal is in or within 1.33 m of unknown space"}, {"refused", "goal in unknown space"}},
                               {{"outcome", "no plan: the goal is 0.39 m from an obstacle (the UAV needs 1.33 m)"}, {"refused", "goal near an obstacle"}},
                               {{"outcome", "no plan: a try of an older mission.json"}},
                               {{"outcome", "landed"}}};
  const MissionRecord with_tries = missionRecord(m, "stereo", tried, 1.0);
  EXPECT_EQ(with_tries.plan_failures,
            (std::vector<std::pair<std::string, int>>{{"goal in unknown space", 1}, {"goal near an obstacle", 2}, {"other", 1}}));
  EXPECT_EQ(recordFromJson(json::parse(recordToJson(with_tries).dump()), "r").plan_failures, with_tries.plan_failures);
  const MissionRecord r = missionRecord(m, "stereo", missionJson(true, true, "cluster ranked 1"), 1.0);
  ASSERT_TRUE(r.p_W.has_value());
  EXPECT_EQ((*r.p_W)[1], 2.0);
  EXPECT_DOUBLE_EQ(r.touchdown_s, 22.5);
  const MissionRecord back = recordFromJson(json::parse(recordToJson(r).dump()), "records.jsonl");
  EXPECT_EQ(recordToJson(back), recordToJson(r));
}

// A campaign directory with shards written by hand: the spec, and the records of the missions listed.
fs::path handMadeCampaign(const std::string& name, const CampaignSpec& spec, int n, const std::vector<std::size_t>& recorded) {
  const fs::path dir = fs::temp_directory_path() / ("autoland_campaign_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::vector<CampaignMission> grid = campaignGrid(spec);
  for (int k = 1; k <= n; ++k) {
    const io::ShardSpec shard{k, n};
    const fs::path sd = dir / "shards" / shard.tag();
    fs::create_directories(sd);
    writeFileAtomic(sd / "shard.json", json{{"format", "autoland-campaign-shard"}, {"version", 1}, {"shard", {{"k", k}, {"n", n}}},
                                            {"campaign", spec.toJson()}, {"missions", grid.size()}}.dump());
    for (std::size_t i : recorded) {
      if (!shard.owns(i)) continue;
      const bool safe = i % 3 != 0;
      const MissionRecord r = missionRecord(grid[i], spec.depth, missionJson(i % 4 != 1, safe, i % 4 == 1 ? "no cluster could be reached" : "x"), 2.0);
      appendLineDurable(sd / "records.jsonl", recordToJson(r).dump());
    }
  }
  return dir;
}

TEST(MissionCampaign, ADistributionIsSummedUpByItsOrderStatistics) {
  const auto d = distributionJson({4.0, 1.0, 3.0, 2.0, 5.0});
  EXPECT_EQ(d.at("n"), 5);
  EXPECT_DOUBLE_EQ(d.at("min").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(d.at("p10").get<double>(), 1.4);  // between the first two
  EXPECT_DOUBLE_EQ(d.at("median").get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(d.at("p90").get<double>(), 4.6);
  EXPECT_DOUBLE_EQ(d.at("max").get<double>(), 5.0);
  EXPECT_EQ(distributionJson({}).size(), 1u);  // n only
}

TEST(MissionCampaign, MergeCountsEachConditionAndRefusesWhatIsNotOneCampaign) {
  CampaignSpec s;
  s.presets = {"rubble-field"};
  s.seeds = {1, 2, 3, 4, 5, 6};
  const fs::path dir = handMadeCampaign("merge", s, 2, {0, 1, 2, 3, 4, 5});
  const CampaignResult r = mergeCampaign(dir);
  ASSERT_EQ(r.records.size(), 6u);
  ASSERT_EQ(r.conditions.size(), 2u);  // rubble-field/lawnmower/stereo and all
  const CampaignCondition& c = r.conditions.front();
  EXPECT_EQ(c.missions, 6);
  EXPECT_EQ(c.landed, 4);       // missions 1 and 5 found no plan
  EXPECT_EQ(c.landed_safe, 2);  // 2 and 4 (0 and 3 unsafe)
  EXPECT_EQ(r.conditions.back().preset, "all");
  const json j = readJsonFile(dir / "campaign.json");
  EXPECT_EQ(j.at("conditions").at(0).at("causes").at("unsafe touchdown (step)"), 2);
  // The distributions of the 4 touchdowns: each landed 22.5 s after its landing began, on a 52.5 s flight, using 0.7.
  const json& td = j.at("conditions").at(0).at("touchdown_s");
  EXPECT_EQ(td.at("n"), 4);
  EXPECT_DOUBLE_EQ(td.at("median").get<double>(), 22.5);
  EXPECT_NEAR(j.at("conditions").at(0).at("battery_used").at("p90").get<double>(), 0.7, 1e-12);
  EXPECT_EQ(j.at("conditions").at(0).at("causes").at("no plan to a look point"), 2);
  EXPECT_TRUE(fs::exists(dir / "missions.csv") && fs::exists(dir / "report.html"));
  // One shard split the same grid in one process: the same campaign.json.
  const fs::path one = handMadeCampaign("merge_one", s, 1, {0, 1, 2, 3, 4, 5});
  mergeCampaign(one);
  EXPECT_EQ(readJsonFile(one / "campaign.json"), j);

  const auto refusedWith = [](const fs::path& d, const std::string& needle) {
    try {
      mergeCampaign(d);
      ADD_FAILURE() << "merged: " << needle;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refusedWith(handMadeCampaign("short", s, 2, {0, 1, 2, 3, 4}), "not recorded yet");
  const fs::path other = handMadeCampaign("other", s, 2, {0, 1, 2, 3, 4, 5});
  CampaignSpec longer = s;
  longer.duration_s = 90.0;
  writeFileAtomic(other / "shards" / "shard-2-of-2" / "shard.json",
                  json{{"format", "autoland-campaign-shard"}, {"version", 1}, {"shard", {{"k", 2}, {"n", 2}}}, {"campaign", longer.toJson()}}.dump());
  refusedWith(other, "duration_s differs");
  const fs::path missing = handMadeCampaign("missing", s, 2, {0, 1, 2, 3, 4, 5});
  fs::remove_all(missing / "shards" / "shard-2-of-2");
  refusedWith(missing, "shard 2 of 2 is missing");
  const fs::path twice = handMadeCampaign("twice", s, 2, {0, 1, 2, 3, 4, 5});
  const fs::path first = twice / "shards" / "shard-1-of-2" / "records.jsonl";
  const std::string lines = readTextFile(first);
  appendLineDurable(first, lines.substr(0, lines.find('\n')));
  refusedWith(twice, "recorded twice");
}

TEST(MissionCampaign, AShardCutsATornLastRecordAndRefusesAnotherCampaignsDirectory) {
  CampaignSpec s;
  s.presets = {"rubble-field"};
  s.seeds = {1};
  const fs::path dir = handMadeCampaign("torn", s, 1, {0});
  const fs::path records = dir / "shards" / "shard-1-of-1" / "records.jsonl";
  const std::string whole = readTextFile(records);
  writeFileAtomic(records, whole + "{\"index\": 1, \"id\"");  // a kill in the middle of the next line
  CampaignShardJob job;
  job.spec = s;
  job.out = dir;
  const CampaignShardSummary sum = runCampaignShard(job);  // the one mission is recorded: nothing is flown
  EXPECT_EQ(sum.skipped, 1);
  EXPECT_EQ(sum.run, 0);
  EXPECT_EQ(readTextFile(records), whole);
  job.spec.duration_s = 30.0;
  EXPECT_THROW(runCampaignShard(job), IoError);
}

}  // namespace
}  // namespace autoland::mission
