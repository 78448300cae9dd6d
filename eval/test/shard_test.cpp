// Sharded evaluation: shards merged equal the one-process evaluation of the same frames (metrics, the
// bootstrap, sites.json), a killed shard resumes to the same records, the ground truth is computed once per
// scene, and merging what is not one evaluation is refused with the reason.
#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/datasets/render_job.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/eval/merge.hpp>
#include <autoland/eval/shard.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/scenes/scene.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

namespace autoland::eval {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Two scenes (the flat roof twice, at other positions), so that a sequential detector's scenes land on
// different shards.
fs::path renderTwoScenes(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("autoland_shard_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  scenes::writeScene(scenes::generateScene(scenes::SceneParams::forPreset("test-flat")), dir / "scenes" / "flat");
  for (const auto& [id, seed] : {std::pair<std::string, int>{"a", 1}, {"b", 2}}) {
    datasets::RenderJob rj;
    rj.scene_dir = dir / "scenes" / "flat";
    rj.out = dir / "data";
    rj.scene_id = id;
    rj.seed = static_cast<std::uint64_t>(seed);
    rj.positions = 1;
    datasets::runRenderJob(rj);
  }
  return dir;
}

EvalJob baseJob(const fs::path& dir, const std::string& out) {
  EvalJob job;
  job.dataset = dir / "data";
  job.out = dir / out;
  job.methods = {"mittal", "mittal:real", "park", "forster", "hinzmann", "px4slp", "mittal+map"};
  job.sources = {io::FrameSource{}, io::FrameSource::parse("stereo", "truth")};
  job.resamples = 200;
  job.seed = 7;
  job.examples = 2;
  return job;
}

// metrics.json without what is measured, not computed: the run times.
json withoutRuntimes(const fs::path& metrics) {
  json j = json::parse(readTextFile(metrics));
  for (auto& [name, m] : j.at("results").items()) m.erase("runtime");
  return j;
}

// A records file with the measured times taken out of every line.
std::vector<json> recordsWithoutTimes(const fs::path& records) {
  std::vector<json> out;
  std::ifstream in(records);
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    j.erase("ms");
    j.erase("stages");
    out.push_back(j);
  }
  return out;
}

void expectSameSites(const fs::path& a, const fs::path& b) {
  for (const auto& e : fs::recursive_directory_iterator(a / "sites")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_EQ(readTextFile(e.path()), readTextFile(b / rel)) << rel << " differs";
  }
}

TEST(ShardedEval, ShardsMergedEqualTheOneProcessEvaluationAndAKilledShardResumes) {
  const fs::path dir = renderTwoScenes("equal");
  const EvalResult one = runEval(baseJob(dir, "one"));
  ASSERT_EQ(one.frames.size(), 16u * 14u);  // 2 scenes x 8 views, 7 methods x 2 sources
  // The detectors on stereo depth are given its sigma (their candidates carry it), those on exact depth none.
  int with_sigma = 0;
  for (const json& r : recordsWithoutTimes(dir / "one" / "shards" / "shard-1-of-1" / "records.jsonl")) {
    const std::string entry = r.value("entry", std::string());
    if (entry.empty() || entry.rfind("mittal+map", 0) == 0) continue;
    for (const json& c : r.at("candidates")) {
      const bool stereo = entry.find("@stereo") != std::string::npos;
      EXPECT_EQ(c.size(), stereo ? 10u : 6u) << entry;
      with_sigma += c.size() == 10u ? 1 : 0;
    }
  }
  EXPECT_GT(with_sigma, 0);
  EXPECT_FALSE(one.states.empty()) << "the terrain map's sites are counted by state";

  EvalJob job = baseJob(dir, "sharded");
  job.truth_cache = dir / "cache";
  int computed = 0;
  for (int k = 1; k <= 3; ++k) {
    job.shard = io::ShardSpec{k, 3};
    const ShardSummary s = runEvalShard(job);
    computed += s.truth_computed;
    EXPECT_EQ(s.skipped, 0u);
  }
  // Once per mesh, not once per shard: both scenes are views of one mesh, so one map serves them.
  EXPECT_EQ(computed, 1) << "the ground truth is computed once, not once per shard";
  // Forster keeps a map over the sequence: all of a scene's forster records are on the scene's shard.
  for (int k = 1; k <= 3; ++k) {
    int forster = 0;
    for (const json& r : recordsWithoutTimes(dir / "sharded" / "shards" / io::ShardSpec{k, 3}.tag() / "records.jsonl")) {
      if (r.value("entry", std::string()).rfind("forster", 0) == 0) ++forster;
    }
    EXPECT_EQ(forster, k == 3 ? 0 : 2 * 8) << "shard " << k;
  }
  const EvalResult merged = mergeEval(dir / "sharded");
  EXPECT_EQ(withoutRuntimes(dir / "one" / "metrics.json"), withoutRuntimes(dir / "sharded" / "metrics.json"));
  expectSameSites(dir / "one", dir / "sharded");
  ASSERT_EQ(merged.frames.size(), one.frames.size());
  for (std::size_t i = 0; i < one.frames.size(); ++i) {
    EXPECT_EQ(merged.frames[i].method, one.frames[i].method);
    EXPECT_EQ(merged.frames[i].frame_id, one.frames[i].frame_id);
  }
  ASSERT_EQ(merged.examples.size(), one.examples.size());
  for (std::size_t i = 0; i < one.examples.size(); ++i) {
    EXPECT_EQ(merged.examples[i].marked, one.examples[i].marked) << "example " << i;
    EXPECT_EQ(merged.examples[i].maps.size(), one.examples[i].maps.size());
  }
  EXPECT_TRUE(merged.has_stereo_error);
  EXPECT_EQ(merged.stereo_error.frames, one.stereo_error.frames);

  // Kill shard 1 half-way: its records cut in the middle of a line, its description not complete.
  const fs::path shard1 = dir / "sharded" / "shards" / "shard-1-of-3";
  const std::vector<json> before = recordsWithoutTimes(shard1 / "records.jsonl");
  fs::resize_file(shard1 / "records.jsonl", fs::file_size(shard1 / "records.jsonl") / 2);
  {
    json m = json::parse(readTextFile(shard1 / "shard.json"));
    m["complete"] = false;
    writeFileAtomic(shard1 / "shard.json", m.dump());
  }
  try {
    mergeEval(dir / "sharded");
    ADD_FAILURE() << "an incomplete shard was merged";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("not complete"), std::string::npos) << e.what();
  }
  job.shard = io::ShardSpec{1, 3};
  const ShardSummary resumed = runEvalShard(job);
  EXPECT_GT(resumed.skipped, 0u);
  EXPECT_LT(resumed.skipped, resumed.frames);
  EXPECT_EQ(resumed.truth_computed, 0);
  EXPECT_EQ(recordsWithoutTimes(shard1 / "records.jsonl"), before) << "the resumed shard's records are not the killed one's";
  mergeEval(dir / "sharded");
  EXPECT_EQ(withoutRuntimes(dir / "one" / "metrics.json"), withoutRuntimes(dir / "sharded" / "metrics.json"));
  expectSameSites(dir / "one", dir / "sharded");

  // A frame whose lines were cut between two of them is redone, not taken as complete.
  {
    const std::string text = readTextFile(shard1 / "records.jsonl");
    std::size_t cut = text.size() - 1;
    cut = text.rfind('\n', cut - 1);  // drop the last line only: its frame is now short of one record
    writeFileAtomic(shard1 / "records.jsonl", text.substr(0, cut + 1));
    const ShardSummary again = runEvalShard(job);
    EXPECT_EQ(again.skipped + 1, again.frames);
    EXPECT_EQ(recordsWithoutTimes(shard1 / "records.jsonl"), before);
  }
  fs::remove_all(dir);
}

TEST(ShardedEval, MergeRefusesWhatIsNotOneEvaluation) {
  const fs::path dir = renderTwoScenes("refusals");
  EvalJob job = baseJob(dir, "out");
  job.methods = {"mittal", "park"};
  job.sources = {io::FrameSource{}};
  job.resamples = 50;
  for (int k = 1; k <= 2; ++k) {
    job.shard = io::ShardSpec{k, 2};
    runEvalShard(job);
  }
  ASSERT_NO_THROW(mergeEval(dir / "out"));
  const fs::path shards = dir / "out" / "shards";
  const auto refused = [&](const std::string& why, const std::string& needle) {
    try {
      mergeEval(dir / "out");
      ADD_FAILURE() << why << ": merged";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << why << ": " << e.what();
    }
  };
  // A record in two shards.
  const std::string r2 = readTextFile(shards / "shard-2-of-2" / "records.jsonl");
  {
    const std::string r1 = readTextFile(shards / "shard-1-of-2" / "records.jsonl");
    const std::string first_line = r1.substr(0, r1.find('\n') + 1);
    writeFileAtomic(shards / "shard-2-of-2" / "records.jsonl", first_line + r2);
    refused("a record in two shards", "in two shards");
    writeFileAtomic(shards / "shard-2-of-2" / "records.jsonl", r2);
  }
  // A record missing.
  writeFileAtomic(shards / "shard-2-of-2" / "records.jsonl", r2.substr(0, r2.rfind('\n', r2.size() - 2) + 1));
  refused("a record missing", "no shard recorded");
  writeFileAtomic(shards / "shard-2-of-2" / "records.jsonl", r2);
  // A torn line (the merge does not repair; the shard's resume does).
  writeFileAtomic(shards / "shard-2-of-2" / "records.jsonl", r2 + "{\"i\": 3, \"sce");
  refused("a torn line", "not a record");
  writeFileAtomic(shards / "shard-2-of-2" / "records.jsonl", r2);
  // Shards of other evaluations: other methods, other truth parameters, another shard count.
  const std::string m2 = readTextFile(shards / "shard-2-of-2" / "shard.json");
  {
    EvalJob other = job;
    other.methods = {"mittal"};
    other.out = dir / "other";
    other.shard = io::ShardSpec{2, 2};
    runEvalShard(other);
    writeFileAtomic(shards / "shard-2-of-2" / "shard.json", readTextFile(dir / "other" / "shards" / "shard-2-of-2" / "shard.json"));
    refused("other methods", "methods");
    other.methods = job.methods;
    other.truth.roughness_m = 0.07;
    other.restart = true;
    runEvalShard(other);
    writeFileAtomic(shards / "shard-2-of-2" / "shard.json", readTextFile(dir / "other" / "shards" / "shard-2-of-2" / "shard.json"));
    refused("other truth parameters", "truth");
    writeFileAtomic(shards / "shard-2-of-2" / "shard.json", m2);
  }
  fs::create_directories(shards / "shard-1-of-3");
  fs::copy_file(shards / "shard-1-of-2" / "shard.json", shards / "shard-1-of-3" / "shard.json");
  {
    json m = json::parse(readTextFile(shards / "shard-1-of-3" / "shard.json"));
    m["shard"]["n"] = 3;
    writeFileAtomic(shards / "shard-1-of-3" / "shard.json", m.dump());
  }
  refused("another shard count", "shards of different evaluations");
  fs::remove_all(shards / "shard-1-of-3");
  // A missing shard.
  fs::rename(shards / "shard-2-of-2", dir / "away");
  refused("a missing shard", "shard 2 of 2 is missing");
  fs::rename(dir / "away", shards / "shard-2-of-2");
  // Resuming a shard with another evaluation's settings is refused, naming the setting.
  job.shard = io::ShardSpec{1, 2};
  job.surface_tolerance_m = 0.2;
  try {
    runEvalShard(job);
    ADD_FAILURE() << "a shard resumed under other settings";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("truth"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(mergeEval(dir / "out"));  // nothing above changed the shards for good
  // Records without their description (a restart killed while removing them) are not trusted.
  job.surface_tolerance_m = 0.10;
  fs::remove(shards / "shard-1-of-2" / "shard.json");
  const ShardSummary fresh = runEvalShard(job);
  EXPECT_EQ(fresh.skipped, 0u);
  EXPECT_GT(fresh.records, 0u);
  EXPECT_NO_THROW(mergeEval(dir / "out"));
  fs::remove_all(dir);
}

// Shards that start together: one computes each scene's truth, the others wait for it and read it; the
// cache never holds half a map.
TEST(ShardedEval, TruthCacheComputesOnceUnderConcurrentStarts) {
  const fs::path dir = fs::temp_directory_path() / ("autoland_truth_cache_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  scenes::writeScene(scenes::generateScene(scenes::SceneParams::forPreset("test-flat")), dir / "scene");
  TruthParams p;
  std::atomic<int> computed{0};
  std::vector<LandabilityMap> maps(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      const CachedTruth c = cachedLandability(dir / "scene" / "scene.ply", p, dir / "cache");
      computed += c.computed ? 1 : 0;
      maps[t] = c.map;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(computed.load(), 1);
  const LandabilityMap direct = computeLandability(scenes::readScenePly(dir / "scene" / "scene.ply"), p);
  for (const LandabilityMap& m : maps) {
    ASSERT_EQ(m.landable.size(), direct.landable.size());
    EXPECT_EQ(cv::countNonZero(m.landable != direct.landable), 0);
    EXPECT_EQ(cv::countNonZero(m.mission != direct.mission), 0);
    EXPECT_EQ(m.x0, direct.x0);
    EXPECT_EQ(m.y0, direct.y0);
    // Heights read back bit for bit (NaN where nothing is hit).
    for (int r = 0; r < m.height.rows; ++r) {
      for (int c = 0; c < m.height.cols; ++c) {
        const float a = m.height.at<float>(r, c), b = direct.height.at<float>(r, c);
        ASSERT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << r << "," << c;
      }
    }
  }
  // Other parameters are another entry; a killed computation's leftovers are not taken for a map.
  p.roughness_m = 0.08;
  EXPECT_NE(truthCacheKey(dir / "scene" / "scene.ply", p), truthCacheKey(dir / "scene" / "scene.ply", TruthParams()));
  const std::string key = truthCacheKey(dir / "scene" / "scene.ply", p);
  fs::create_directories(dir / "cache" / ("." + key + ".partial"));
  writeFileAtomic(dir / "cache" / ("." + key + ".partial") / "landable.png", std::string("half"));
  EXPECT_TRUE(cachedLandability(dir / "scene" / "scene.ply", p, dir / "cache").computed);
  EXPECT_FALSE(fs::exists(dir / "cache" / ("." + key + ".partial")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace autoland::eval
