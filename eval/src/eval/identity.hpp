// What makes a run the run it is, shared by the shards (shard.cpp) and the merge (merge.cpp): its entries
// and who records what, the description every shard writes into its shard.json (the evaluation: every
// input of a record), the keys in which two descriptions differ, and the dataset's hash. Internal to
// autoland::eval; the file formats are in docs/conventions.md, "Sharded evaluation".
#pragma once

#include <autoland/core/detector.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/io/dataset.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace autoland::eval {

inline constexpr const char* kShardFormat = "autoland-eval-shard";
inline constexpr int kShardVersion = 1;

// One entry under one source: what its records are labelled ("mittal:real@stereo") and what runs it.
struct Entry {
  std::string label, entry, detector, preset;
  std::size_t source = 0;
  bool sequential = false;  // the detector keeps sequence state: its scenes stay whole
};

// A scene of the evaluation: its frames are global indices first .. first + count - 1.
struct SceneWork {
  std::string scene, preset, truth_key;
  std::filesystem::path mesh;
  std::vector<io::FrameRecord> frames;  // empty in the merge (it reads the records)
  std::size_t count = 0;                // frames evaluated
  std::size_t first = 0;                // global index of its first frame
};

// Every method under every source, sources outermost (the order of the result's methods).
std::vector<Entry> makeEntries(const EvalJob& job);
// One detector per entry; sets each entry's `sequential`.
std::vector<std::unique_ptr<Detector>> makeDetectors(const EvalJob& job, std::vector<Entry>& entries);

// Who records what: frame i (global) is shard i mod N + 1's, and so is every stateless entry on it; a
// sequential entry's frames are the shard's of its scene (scene s mod N + 1).
struct Ownership {
  io::ShardSpec shard;
  bool frame(std::size_t i) const { return shard.owns(i); }
  bool entry(const Entry& e, std::size_t scene_index, std::size_t i) const {
    return e.sequential ? shard.owns(scene_index) : shard.owns(i);
  }
  // The record lines the shard owes frame i: its frame line, and one per entry it owns there.
  std::size_t lines(const std::vector<Entry>& entries, std::size_t scene_index, std::size_t i) const {
    std::size_t n = frame(i) ? 1 : 0;
    for (const Entry& e : entries) n += entry(e, scene_index, i) ? 1 : 0;
    return n;
  }
};

// The ground-truth cache: job.truth_cache, or <out>/truth-cache.
std::filesystem::path truthCacheOf(const EvalJob& job);

// A run into a directory of an earlier one: its summaries go first, so that a run that fails half-way
// leaves no report that speaks for sites it did not write.
void removeSummaries(const std::filesystem::path& out);

// The ground-truth parameters in TruthParams::table() order, then surface_tolerance_m (metrics.json and
// shard.json).
nlohmann::ordered_json truthToJson(const EvalJob& job);
// {"resamples", "seed", "level"} (metrics.json and shard.json).
nlohmann::ordered_json bootstrapToJson(const EvalJob& job);

// {"preset", "overrides", "files"}, the files as absolute paths.
nlohmann::json detectorConfigToJson(const DetectorConfig& config);
DetectorConfig detectorConfigFromJson(const nlohmann::json& j);

// What makes two shards parts of one evaluation, and a resume the same run: every input of a record.
nlohmann::json evaluationToJson(const EvalJob& job, const std::string& dataset_sha256, const std::vector<SceneWork>& scenes);
// The scenes of an evaluation as the merge needs them (no frames, no mesh), with their global indices.
std::vector<SceneWork> scenesFromJson(const nlohmann::json& evaluation);

// shard.json: the evaluation, the bootstrap, the camera and what the shard reads (the truth cache, the
// meshes), and whether every frame of the shard is recorded.
nlohmann::ordered_json shardManifestToJson(const EvalJob& job, const nlohmann::json& evaluation, const PinholeCamera& camera,
                                           double baseline_m, bool complete);
// The members of shard.json on which shards of one evaluation agree.
inline constexpr const char* kAgreedManifestKeys[] = {"evaluation", "bootstrap", "camera", "baseline_m", "truth_cache", "scenes_dir"};
// The job a shard.json describes, writing into `out`; IoError naming `where` when it is malformed.
EvalJob evalJobFromJson(const nlohmann::json& manifest, const std::filesystem::path& out, const std::string& where);

// The keys of two objects whose values differ, comma-separated.
std::string differingKeys(const nlohmann::json& a, const nlohmann::json& b);

// The dataset as the records saw it: dataset.json and every evaluated scene's frame list.
std::string datasetSha256(const io::DatasetReader& reader, const std::vector<std::string>& scenes);

}  // namespace autoland::eval
