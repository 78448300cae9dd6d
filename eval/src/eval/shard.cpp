// One shard's detection pass (eval/shard.hpp). A one-process evaluation is shard 1/1 merged (merge.cpp):
// one code path, so that a sharded evaluation and a one-process one of the same frames cannot differ.
//
// <out>/shards/shard-K-of-N/
//   shard.json      the evaluation (what must agree between shards and between a run and its resume),
//                   the bootstrap, the camera, and "complete" once every frame of the shard is recorded
//   records.jsonl   per frame in order: one line per entry the shard owns on it ("entry"), and one line
//                   for the frame itself when the shard owns the frame ("frame_line"); a frame's lines
//                   are appended together and flushed (records.hpp)
//   examples/       pictures of the report's example frames, written before the records that name them
//                   (examples.hpp)
//   stereo.json     the stereo statistics of the frames the shard owns, once complete
#include <autoland/eval/shard.hpp>

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/scenes/scene.hpp>

#include "examples.hpp"
#include "identity.hpp"
#include "judge.hpp"
#include "records.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <system_error>

namespace autoland::eval {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The preset of a scene's recipe; "" when there is none (a foreign or missing scene.json).
std::string scenePreset(const fs::path& scene_json) {
  if (!fs::exists(scene_json)) return "";
  try {
    return scenes::readSceneRecipe(scene_json).params.preset;
  } catch (const IoError&) {
    return "";
  }
}

// Every scene of the dataset with its frames (the first max_frames), mesh, preset and ground-truth key;
// IoError when a scene's mesh is missing.
std::vector<SceneWork> planScenes(const EvalJob& job, const io::DatasetReader& reader) {
  if (reader.info().scenes.empty()) throw IoError((job.dataset / "dataset.json").string() + ": the dataset has no scenes");
  std::vector<SceneWork> scenes;
  std::size_t total = 0;
  for (const std::string& scene : reader.info().scenes) {
    SceneWork w;
    w.scene = scene;
    w.mesh = (job.scenes_dir.empty() ? reader.sceneDir(scene) : job.scenes_dir / scene) / "scene.ply";
    if (!fs::exists(w.mesh)) {
      throw IoError(w.mesh.string() + ": no such file (the scene's mesh is needed for its ground truth; give --scenes DIR)");
    }
    w.frames = reader.frames(scene);
    if (job.max_frames > 0 && static_cast<int>(w.frames.size()) > job.max_frames) w.frames.resize(job.max_frames);
    w.count = w.frames.size();
    w.first = total;
    total += w.count;
    w.preset = scenePreset(reader.sceneDir(scene) / "scene.json");
    if (w.preset.empty()) w.preset = scenePreset(w.mesh.parent_path() / "scene.json");
    w.truth_key = truthCacheKey(w.mesh, job.truth);
    scenes.push_back(std::move(w));
  }
  return scenes;
}

// The shard's directory made ready for this run: its earlier records kept only when shard.json says they
// are of this evaluation. shard.json is the authority on what the records are of: a restart removes it
// first, so that a run killed while removing the rest leaves records without a description, and those are
// never trusted.
void prepareShardDir(const EvalJob& job, const json& evaluation, const fs::path& dir) {
  const fs::path manifest_path = dir / "shard.json";
  if (job.restart) {
    std::error_code ec;
    fs::remove(manifest_path, ec);
    if (ec) throw IoError(manifest_path.string() + ": cannot remove the earlier shard's description (" + ec.message() + ")");
  }
  if (fs::exists(manifest_path)) {
    const json old = readJsonFile(manifest_path);
    checkFormat(old, manifest_path.string(), kShardFormat, kShardVersion);
    const json& was = jsonKey(old, "evaluation", manifest_path.string());
    if (was != evaluation) {
      throw IoError(manifest_path.string() + ": the shard holds records of another evaluation (differs in " + differingKeys(was, evaluation) +
                    "); --restart starts it over");
    }
  } else if (fs::exists(dir)) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    if (ec) throw IoError(dir.string() + ": cannot remove the earlier records (" + ec.message() + ")");
  }
  if (job.shard.whole()) removeSummaries(job.out);  // the one-process run: its merge follows
  ensureWritableDirectory(dir);
}

// What the detectors see of one frame: the exact frame (what the truth is judged on) and, per source, the
// frame with that source's depth and pose.
struct FrameInputs {
  DetectorFrame exact;
  std::vector<DetectorFrame> seen;
  cv::Mat stereo_depth;  // read once, whichever sources use it; empty when none does
};

// The ground truth of one frame: its landable mask and the pixels the truth judges (frameMask).
struct FrameTruth {
  cv::Mat mask, judged;
  int judged_px = 0;
};

// What a scene holds for this run: frames it owes records, ones with a sequential entry among them, and
// frames recorded before a resume that still give their share of the stereo statistics.
struct SceneDue {
  bool work = false, sequential_work = false, stats_due = false;
};

// The pass over the scenes, once the shard's directory is ready and its complete frames are known.
struct ShardRun {
  ShardRun(const EvalJob& job, const EvalProgress& progress, const io::DatasetReader& reader, const std::vector<Entry>& entries,
           const std::vector<std::unique_ptr<Detector>>& detectors, const std::vector<SceneWork>& scenes)
      : job(job), progress(progress), reader(reader), entries(entries), detectors(detectors), scenes(scenes), camera(reader.info().camera),
        rig{reader.info().sensor.baseline_m()}, own{job.shard} {
    for (const io::FrameSource& src : job.sources) stereo_source |= src.depth == io::FrameSource::Depth::kStereo;
    summary.dir = job.out / "shards" / job.shard.tag();
    records = summary.dir / "records.jsonl";
  }

  const EvalJob& job;
  const EvalProgress& progress;
  const io::DatasetReader& reader;
  const std::vector<Entry>& entries;
  const std::vector<std::unique_ptr<Detector>>& detectors;
  const std::vector<SceneWork>& scenes;
  const PinholeCamera& camera;
  sensor::StereoRig rig;
  bool stereo_source = false;
  Ownership own;
  fs::path records;
  std::set<std::size_t> done;
  std::set<std::pair<std::string, std::string>> examples;
  sensor::StereoErrorStats stats;
  ShardSummary summary;

  SceneDue survey(std::size_t s);
  void runScene(std::size_t s);
  FrameInputs loadInputs(const SceneWork& w, const io::FrameRecord& rec) const;
  void recordFrame(std::size_t s, std::size_t f, const FrameInputs& in, const LandabilityMap& truth);
  json entryRecord(std::size_t d, std::size_t s, std::size_t f, const DetectorFrame& input, const LandabilityMap& truth,
                   const FrameTruth& ft, const fs::path* example_dir);
};

SceneDue ShardRun::survey(std::size_t s) {
  const SceneWork& w = scenes[s];
  SceneDue due;
  for (std::size_t f = 0; f < w.count; ++f) {
    const std::size_t i = w.first + f;
    if (own.lines(entries, s, i) == 0) continue;
    ++summary.frames;
    if (done.count(i)) {
      ++summary.skipped;
      continue;
    }
    due.work = true;
    for (const Entry& e : entries) due.sequential_work |= e.sequential && own.entry(e, s, i);
  }
  if (stereo_source) {
    for (std::size_t f = 0; f < w.count && !due.stats_due; ++f) due.stats_due = own.frame(w.first + f) && done.count(w.first + f);
  }
  return due;
}

void ShardRun::runScene(std::size_t s) {
  const SceneWork& w = scenes[s];
  const SceneDue due = survey(s);
  if (!due.work && !due.stats_due) return;
  LandabilityMap truth;
  if (due.work) {
    if (progress) progress("truth " + w.scene, 0, 1);
    CachedTruth ct = cachedLandability(w.mesh, job.truth, truthCacheOf(job), w.truth_key);
    summary.truth_computed += ct.computed ? 1 : 0;
    truth = std::move(ct.map);
  }
  for (auto& d : detectors) d->reset();
  for (std::size_t f = 0; f < w.count; ++f) {
    const std::size_t i = w.first + f;
    const io::FrameRecord& rec = w.frames[f];
    const bool is_done = done.count(i) > 0;
    // A sequential detector replays the recorded frames before the first one it still owes.
    bool replay = false;
    if (is_done && due.sequential_work) {
      for (const Entry& e : entries) replay |= e.sequential && own.entry(e, s, i);
    }
    const bool stats_now = stereo_source && own.frame(i);
    if (own.lines(entries, s, i) == 0 || (is_done && !replay && !stats_now)) continue;
    if (progress) progress("detect " + w.scene, static_cast<int>(f), static_cast<int>(w.count));
    const FrameInputs in = loadInputs(w, rec);
    if (stats_now) stats.add(in.exact.depth_m, in.stereo_depth, reader.loadSemantic(w.scene, rec), in.exact.rgb, rig, camera);
    if (!is_done) {
      recordFrame(s, f, in, truth);
    } else if (replay) {
      for (std::size_t d = 0; d < detectors.size(); ++d) {
        if (entries[d].sequential && own.entry(entries[d], s, i)) detectors[d]->process(in.seen[entries[d].source]);
      }
    }
  }
}

FrameInputs ShardRun::loadInputs(const SceneWork& w, const io::FrameRecord& rec) const {
  FrameInputs in;
  in.exact = reader.loadFrame(w.scene, rec);
  in.seen.resize(job.sources.size());
  for (std::size_t si = 0; si < job.sources.size(); ++si) {
    const io::FrameSource& src = job.sources[si];
    in.seen[si] = in.exact;
    if (src.depth == io::FrameSource::Depth::kStereo) {
      if (in.stereo_depth.empty()) in.stereo_depth = reader.loadStereoDepth(w.scene, rec);
      in.seen[si].depth_m = in.stereo_depth;
    }
    reader.describeDepth(in.seen[si], src);  // the stereo depth's sigma, not the exact depth's
    in.seen[si].T_W_C = reader.pose(w.scene, rec, src);
  }
  return in;
}

// Frame f of scene s: its frame line (with its example pictures) when the shard owns the frame, a line per
// entry it owns there, appended together.
void ShardRun::recordFrame(std::size_t s, std::size_t f, const FrameInputs& in, const LandabilityMap& truth) {
  const SceneWork& w = scenes[s];
  const io::FrameRecord& rec = w.frames[f];
  const std::size_t i = w.first + f;
  // The truth is judged on exact depth in the true frame, whatever the detectors see.
  FrameTruth ft;
  ft.mask = frameMask(truth, in.exact.depth_m, camera, rec.T_W_C, job.surface_tolerance_m, &ft.judged);
  ft.judged_px = cv::countNonZero(ft.judged);
  const bool is_example = examples.count({w.scene, rec.frame_id}) > 0;
  const fs::path ex_dir = exampleDir(summary.dir, w.scene, rec.frame_id);
  if (is_example) ensureWritableDirectory(ex_dir);
  std::vector<std::string> lines;
  if (own.frame(i)) {
    FrameLine fl;
    fl.i = i;
    fl.scene = w.scene;
    fl.frame_id = rec.frame_id;
    if (is_example) {
      writeExampleFrame(ex_dir, in.exact, ft.mask, ft.judged);
      fl.example = true;
      fl.height_m = rec.height_m;
      fl.tilt_deg = rec.tilt_deg;
      fl.T_W_C = rec.T_W_C;
    }
    lines.push_back(frameLineToJson(fl).dump());
  }
  for (std::size_t d = 0; d < detectors.size(); ++d) {
    if (!own.entry(entries[d], s, i)) continue;
    lines.push_back(entryRecord(d, s, f, in.seen[entries[d].source], truth, ft, is_example ? &ex_dir : nullptr).dump());
  }
  std::string group;
  for (const std::string& l : lines) group += (group.empty() ? "" : "\n") + l;
  appendLineDurable(records, group);  // the frame counts once all of its lines are on disk
  summary.records += lines.size();
}

// Entry d on frame f of scene s: the detector run on what it sees, its sites judged, its decision map
// scored, and its maps written when the frame is an example.
json ShardRun::entryRecord(std::size_t d, std::size_t s, std::size_t f, const DetectorFrame& input, const LandabilityMap& truth,
                           const FrameTruth& ft, const fs::path* example_dir) {
  const SceneWork& w = scenes[s];
  const io::FrameRecord& rec = w.frames[f];
  const Entry& e = entries[d];
  const auto t0 = std::chrono::steady_clock::now();
  DetectorOutput out = detectors[d]->process(input);
  const auto t1 = std::chrono::steady_clock::now();
  FrameMetrics fm;
  fm.condition = conditionLabel(job.sources[e.source]);
  fm.scene = w.scene;
  fm.preset = w.preset;
  fm.frame_id = rec.frame_id;
  fm.method = e.label;
  fm.height_m = rec.height_m;
  fm.tilt_deg = rec.tilt_deg;
  fm.pan_deg = rec.pan_deg;
  fm.ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  fm.stage_ms = out.stage_ms;
  fm.candidates = static_cast<int>(out.candidates.size());
  fm.truth_share = ft.judged_px > 0 ? static_cast<double>(cv::countNonZero(ft.mask)) / ft.judged_px : kNaN;
  const RankedJudgement r = judgeRanked(truth, out.candidates, surfaceTolerance(job, e.source));
  fm.top1 = r.top1;
  fm.top5 = r.top5;
  fm.top10 = r.top10;
  if (!r.sites.empty()) {
    const SiteTruth& best = r.sites[0];
    fm.top1_debris = best.debris ? 1.0 : 0.0;
    fm.top1_safe_debris = best.debris && best.safe ? 1.0 : 0.0;
    fm.top1_z_error_m = std::fabs(best.z_error_m);
    fm.top1_distance_m = (out.candidates.front().p_W - rec.T_W_C.translation()).norm();
  }
  if (out.decision_map >= 0 && out.decision_map < static_cast<int>(out.maps.size())) {
    fm.has_map = true;
    fm.histogram.add(out.maps[out.decision_map].map, ft.mask, ft.judged);
    fm.ap = averagePrecision(fm.histogram);
  }
  json line = entryLineToJson(w.first + f, fm, out.candidates, out.refused);
  // The parameters as they stand after the sequence (a detector may report state), for sites.json.
  if (f + 1 == w.count) line["params"] = reportedParamsToJson(detectors[d]->params());
  if (example_dir) line["maps"] = writeExampleMaps(*example_dir, d, out, input.depth_m);
  return line;
}

}  // namespace

ShardSummary runEvalShard(const EvalJob& job, const EvalProgress& progress) {
  job.validate();
  const io::DatasetReader reader(job.dataset);
  // Everything that can be refused is checked before anything is written.
  for (const io::FrameSource& src : job.sources) reader.checkSource(src);
  std::vector<Entry> entries = makeEntries(job);
  const std::vector<std::unique_ptr<Detector>> detectors = makeDetectors(job, entries);
  const std::vector<SceneWork> scenes = planScenes(job, reader);
  const json evaluation = evaluationToJson(job, datasetSha256(reader, reader.info().scenes), scenes);

  ShardRun run(job, progress, reader, entries, detectors, scenes);
  prepareShardDir(job, evaluation, run.summary.dir);
  const fs::path manifest_path = run.summary.dir / "shard.json";
  const auto writeManifest = [&](bool complete) {
    writeFileAtomic(manifest_path, shardManifestToJson(job, evaluation, run.camera, run.rig.baseline_m, complete).dump(1) + "\n");
  };
  writeManifest(false);

  std::vector<std::size_t> scene_of;
  for (std::size_t s = 0; s < scenes.size(); ++s) scene_of.insert(scene_of.end(), scenes[s].count, s);
  run.done = repairRecords(run.records, [&](std::size_t i) { return i < scene_of.size() ? run.own.lines(entries, scene_of[i], i) : 0; });
  std::vector<std::pair<std::string, std::vector<io::FrameRecord>>> scene_frames;
  for (const SceneWork& w : scenes) scene_frames.emplace_back(w.scene, w.frames);
  run.examples = chooseExamples(scene_frames, job.examples);

  for (std::size_t s = 0; s < scenes.size(); ++s) run.runScene(s);
  if (run.stereo_source) writeFileAtomic(run.summary.dir / "stereo.json", stereoStatsToJson(run.stats).dump() + "\n");
  writeManifest(true);
  return run.summary;
}

}  // namespace autoland::eval
