// The run's identity on hand-made jobs: the entries and their labels, who records what, the job that a
// shard.json describes read back to the same evaluation, and the keys named when two differ.
#include "identity.hpp"

#include <autoland/base/errors.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace autoland::eval {
namespace {

using json = nlohmann::json;

EvalJob handMadeJob() {
  EvalJob job;
  job.dataset = "/data/set";
  job.out = "/out";
  job.scenes_dir = "/scenes";
  job.methods = {"mittal", "mittal:real", "hinzmann"};
  job.configs["mittal"].overrides = {{"w_flat", 0.4}};
  job.configs["hinzmann"].files = {{"model", "/models/h.yml"}};
  job.sources = {io::FrameSource{}, io::FrameSource::parse("stereo", "estimated")};
  job.truth.roughness_m = 0.07;
  job.surface_tolerance_m = 0.2;
  job.max_frames = 5;
  job.examples = 2;
  job.resamples = 300;
  job.seed = 9;
  job.level = 0.9;
  job.truth_cache = "/cache";
  job.shard = io::ShardSpec{2, 3};
  return job;
}

std::vector<SceneWork> handMadeScenes() {
  SceneWork a, b;
  a.scene = "a";
  a.preset = "city-block";
  a.truth_key = "k1";
  a.count = 4;
  b.scene = "b";
  b.truth_key = "k2";
  b.count = 3;
  b.first = 4;
  return {a, b};
}

TEST(Identity, EntriesAreEveryMethodUnderEverySourceLabelledByCondition) {
  const std::vector<Entry> entries = makeEntries(handMadeJob());
  ASSERT_EQ(entries.size(), 6u);
  EXPECT_EQ(entries[0].label, "mittal");
  EXPECT_EQ(entries[1].label, "mittal:real");
  EXPECT_EQ(entries[1].detector, "mittal");
  EXPECT_EQ(entries[1].preset, "real") << "the preset of METHOD:PRESET";
  EXPECT_EQ(entries[3].label, "mittal@stereo+est");
  EXPECT_EQ(entries[4].label, "mittal:real@stereo+est");
  EXPECT_EQ(entries[4].source, 1u);
  EXPECT_TRUE(entries[5].preset.empty());

  // Shard 2 of 3 owns frames 1, 4, 7, ...; a sequential entry owns every frame of scene 1.
  Entry stateless, sequential;
  sequential.sequential = true;
  const Ownership own{io::ShardSpec{2, 3}};
  EXPECT_TRUE(own.frame(4));
  EXPECT_FALSE(own.frame(5));
  EXPECT_FALSE(own.entry(stateless, 1, 5));
  EXPECT_TRUE(own.entry(sequential, 1, 5));
  EXPECT_EQ(own.lines({stateless, sequential}, 1, 4), 3u) << "the frame line and both entries";
  EXPECT_EQ(own.lines({stateless, sequential}, 0, 5), 0u);
}

TEST(Identity, AShardDescriptionReadsBackToTheSameEvaluation) {
  const EvalJob job = handMadeJob();
  const std::vector<SceneWork> scenes = handMadeScenes();
  const json evaluation = evaluationToJson(job, "sha", scenes);
  PinholeCamera camera;
  camera.fx = 400;
  // Through text, as shard.json holds it.
  const json manifest = json::parse(shardManifestToJson(job, evaluation, camera, 0.12, true).dump(1));
  EXPECT_EQ(manifest.at("shard").at("k").get<int>(), 2);
  EXPECT_TRUE(manifest.at("complete").get<bool>());
  for (const char* key : kAgreedManifestKeys) EXPECT_TRUE(manifest.contains(key)) << key;
  const EvalJob back = evalJobFromJson(manifest, "/elsewhere", "shard.json");
  EXPECT_EQ(back.out.string(), "/elsewhere");
  EXPECT_EQ(back.truth_cache.string(), "/cache");
  EXPECT_EQ(back.scenes_dir.string(), "/scenes");
  EXPECT_EQ(back.resamples, 300);
  EXPECT_EQ(back.seed, 9u);
  EXPECT_EQ(back.level, 0.9);
  EXPECT_EQ(back.truth.roughness_m, 0.07);
  EXPECT_EQ(back.surface_tolerance_m, 0.2);
  EXPECT_EQ(back.configs.at("mittal").overrides, job.configs.at("mittal").overrides);
  EXPECT_EQ(evaluationToJson(back, "sha", scenes), evaluation) << "the merge's job is the shards' evaluation";
  const std::vector<SceneWork> read = scenesFromJson(manifest.at("evaluation"));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[1].scene, "b");
  EXPECT_EQ(read[1].first, 4u) << "global indices follow the scenes' frame counts";
  EXPECT_EQ(read[1].count, 3u);
  EXPECT_EQ(read[0].preset, "city-block");

  json lacking = manifest;
  lacking["evaluation"]["truth"].erase("ring_m");
  EXPECT_THROW(evalJobFromJson(lacking, "/out", "shard.json"), IoError);
  json malformed = manifest;
  malformed["bootstrap"]["seed"] = "nine";
  EXPECT_THROW(evalJobFromJson(malformed, "/out", "shard.json"), IoError);
}

TEST(Identity, DifferingKeysNamesEachKeyThatDiffersOrIsOnOneSideOnly) {
  const EvalJob job = handMadeJob();
  const json a = evaluationToJson(job, "sha", handMadeScenes());
  EXPECT_EQ(differingKeys(a, a), "");
  EvalJob other = job;
  other.methods = {"mittal"};
  other.truth.cell_m = 0.1;
  EXPECT_EQ(differingKeys(a, evaluationToJson(other, "sha", handMadeScenes())), "configs, methods, truth");
  EXPECT_EQ(differingKeys(json{{"x", 1}, {"y", 2}}, json{{"y", 2}, {"z", 3}}), "x, z");
}

}  // namespace
}  // namespace autoland::eval
