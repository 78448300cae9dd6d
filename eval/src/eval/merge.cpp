// The merge of an evaluation's shards into its result and files, and the one-process evaluation
// (eval/merge.hpp). The merge reads the shards' records as streams, frame by frame in index order, and
// builds each scene's site list and clusters as one process would.
#include <autoland/eval/merge.hpp>

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/eval/report.hpp>
#include <autoland/eval/shard.hpp>
#include <autoland/io/json_codecs.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/json/json_file.hpp>

#include "examples.hpp"
#include "identity.hpp"
#include "judge.hpp"
#include "records.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

namespace autoland::eval {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// One shard as the merge reads it: its description, and its records as a stream with the next one at hand.
struct ShardInput {
  fs::path dir;
  json manifest;
  int k = 0, n = 0;
  std::ifstream in;
  json head;  // the next record, null at the end
  std::size_t line = 0;

  std::string tag() const { return dir.filename().string(); }
  std::string records() const { return (dir / "records.jsonl").string(); }
  std::string where() const { return records() + " line " + std::to_string(line); }
  void next() {
    std::string text;
    head = nullptr;
    while (std::getline(in, text)) {
      ++line;
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        head = json::parse(text);
      } catch (const json::exception&) {
        throw IoError(where() + ": not a record (a torn line? resume the shard)");
      }
      if (!hasFrameIndex(head)) throw IoError(where() + ": a record without its frame index");
      return;
    }
  }
  std::size_t index() const { return head.at("i").get<std::size_t>(); }
};

using Shards = std::vector<std::unique_ptr<ShardInput>>;

// The shard directories to merge: the ones listed, or every shard-* directory under <out>/shards.
std::vector<fs::path> shardDirs(const fs::path& out, const MergeOptions& options) {
  std::vector<fs::path> dirs = options.shards;
  if (!dirs.empty()) return dirs;
  const fs::path root = out / "shards";
  if (!fs::is_directory(root)) throw IoError(root.string() + ": no shards to merge (run autoland eval --shard K/N --out " + out.string() + ")");
  for (const auto& d : fs::directory_iterator(root)) {
    if (d.is_directory() && d.path().filename().string().rfind("shard-", 0) == 0) dirs.push_back(d.path());
  }
  std::sort(dirs.begin(), dirs.end());
  if (dirs.empty()) throw IoError(root.string() + ": no shards to merge");
  return dirs;
}

// Each shard's description, in shard order.
Shards openShards(const std::vector<fs::path>& dirs) {
  Shards shards;
  for (const fs::path& d : dirs) {
    auto s = std::make_unique<ShardInput>();
    s->dir = d;
    const fs::path mp = d / "shard.json";
    if (!fs::exists(mp)) throw IoError(mp.string() + ": no such file (not a shard of an evaluation)");
    s->manifest = readJsonFile(mp);
    checkFormat(s->manifest, mp.string(), kShardFormat, kShardVersion);
    const json& sh = jsonKey(s->manifest, "shard", mp.string());
    s->k = jsonInt(sh, "k", mp.string());
    s->n = jsonInt(sh, "n", mp.string());
    shards.push_back(std::move(s));
  }
  std::sort(shards.begin(), shards.end(), [](const auto& a, const auto& b) { return a->k < b->k; });
  return shards;
}

// Shards 1 to N of one N, each once.
void checkShardCount(const Shards& shards, const fs::path& out) {
  const ShardInput& first = *shards.front();
  const int n = first.n;
  for (const auto& s : shards) {
    if (s->n != n) {
      throw IoError("shards of different evaluations: " + s->tag() + " is one of " + std::to_string(s->n) + ", " + first.tag() + " one of " +
                    std::to_string(n));
    }
  }
  for (std::size_t a = 1; a < shards.size(); ++a) {
    if (shards[a]->k == shards[a - 1]->k) throw IoError("shard " + std::to_string(shards[a]->k) + " of " + std::to_string(n) + " is given twice");
  }
  for (int k = 1, at = 0; k <= n; ++k) {
    if (at < static_cast<int>(shards.size()) && shards[at]->k == k) {
      ++at;
      continue;
    }
    const io::ShardSpec missing{k, n};
    throw IoError((out / "shards" / missing.tag()).string() + ": shard " + std::to_string(k) + " of " + std::to_string(n) +
                  " is missing (run it with --shard " + std::to_string(k) + "/" + std::to_string(n) + ")");
  }
}

// Every shard of the same evaluation as the first, and complete.
void checkAgreement(const Shards& shards) {
  const ShardInput& first = *shards.front();
  for (const auto& s : shards) {
    const std::string where = (s->dir / "shard.json").string();
    for (const char* key : kAgreedManifestKeys) {
      const json& a = jsonKey(first.manifest, key, (first.dir / "shard.json").string());
      const json& b = jsonKey(s->manifest, key, where);
      if (a == b) continue;
      const std::string what = a.is_object() && b.is_object() ? std::string(key) + " (" + differingKeys(a, b) + ")" : std::string(key);
      throw IoError("shards of different evaluations: " + s->tag() + " and " + first.tag() + " differ in " + what);
    }
    if (!s->manifest.value("complete", false)) {
      throw IoError(where + ": shard " + std::to_string(s->k) + " of " + std::to_string(first.n) + " is not complete (run it again to resume)");
    }
  }
}

// Every line of one frame, from whichever shard holds it.
struct FrameRecords {
  std::string frame_id;
  json frame_line;
  const ShardInput* frame_from = nullptr;
  std::vector<json> lines;  // per entry
  std::vector<const ShardInput*> from;
};

// The merge of the shards' records, scene by scene, into the result.
struct MergeRun {
  MergeRun(const fs::path& out, const EvalJob& job, const EvalProgress& progress, Shards& shards)
      : out(out), job(job), progress(progress), shards(shards) {}

  const fs::path& out;
  const EvalJob& job;
  const EvalProgress& progress;
  Shards& shards;
  std::vector<Entry> entries;
  std::vector<std::unique_ptr<Detector>> detectors;
  std::map<std::string, std::size_t> entry_index;  // label -> entry
  EvalResult result;
  // Per entry, the current scene's sites that carry a state, at their place to the centimetre: the latest state, the
  // point and the height group of the frame that gave it.
  struct StatedSite {
    SiteState state;
    Eigen::Vector3d p_W;
    std::string group;
  };
  std::vector<std::map<std::pair<long, long>, StatedSite>> stated;
  std::map<std::tuple<std::string, std::string, std::string>, std::pair<int, int>> state_tally;  // (label, group, state) -> n, safe
  void noteStates(std::size_t d, const std::vector<Candidate>& sites, double height_m);
  void judgeStates(const LandabilityMap& truth);

  void start(const json& manifest, const std::string& where);
  void mergeScene(const SceneWork& w);
  FrameRecords gatherFrame(const SceneWork& w, std::size_t i);
  void takeHead(ShardInput& s, const SceneWork& w, std::size_t i, FrameRecords& fr);
  void mergeFrame(const SceneWork& w, std::size_t i, FrameRecords& fr, std::vector<io::SequenceSites>& sequences);
  SequenceMetrics sequenceMetrics(const SceneWork& w, std::size_t d, io::SequenceSites& sequence, const LandabilityMap& truth) const;
  void checkNothingBeyond(std::size_t total) const;
  void completeSummaries();
};

// The entries, their detectors (for their colours, radii and thresholds: they never run) and what the
// result takes from the first shard's description.
void MergeRun::start(const json& manifest, const std::string& where) {
  entries = makeEntries(job);
  detectors = makeDetectors(job, entries);
  for (std::size_t d = 0; d < entries.size(); ++d) entry_index[entries[d].label] = d;
  for (const Entry& e : entries) result.methods.push_back(e.label);
  stated.resize(entries.size());
  result.camera = io::cameraFromJson(manifest.at("camera"), where + " camera");
  result.rig.baseline_m = manifest.at("baseline_m").get<double>();
  for (const io::FrameSource& src : job.sources) result.has_stereo_error |= src.depth == io::FrameSource::Depth::kStereo;
}

void MergeRun::mergeScene(const SceneWork& w) {
  if (progress) progress("merge " + w.scene, 0, static_cast<int>(w.count));
  const LandabilityMap truth = readLandability(job.truth_cache / w.truth_key);
  writeLandability(truth, out / "truth" / w.scene);
  std::vector<io::SequenceSites> sequences;
  for (std::size_t d = 0; d < detectors.size(); ++d) {
    const io::FrameSource& src = job.sources[entries[d].source];
    sequences.emplace_back(*detectors[d], entries[d].preset, w.scene, src.depthName(), src.poseName());
  }
  for (std::size_t f = 0; f < w.count; ++f) {
    const std::size_t i = w.first + f;
    if (progress && f % 64 == 0) progress("merge " + w.scene, static_cast<int>(f), static_cast<int>(w.count));
    FrameRecords fr = gatherFrame(w, i);
    mergeFrame(w, i, fr, sequences);
  }
  for (std::size_t d = 0; d < detectors.size(); ++d) result.sequences.push_back(sequenceMetrics(w, d, sequences[d], truth));
  judgeStates(truth);
}

void MergeRun::noteStates(std::size_t d, const std::vector<Candidate>& sites, double height_m) {
  const std::string group = heightGroup(height_m);
  for (const Candidate& c : sites) {
    if (c.state == SiteState::kFrame || !c.p_W.allFinite()) continue;
    stated[d][siteLatticeKey(c.p_W)] = {c.state, c.p_W, group};
  }
}

void MergeRun::judgeStates(const LandabilityMap& truth) {
  for (std::size_t d = 0; d < stated.size(); ++d) {
    const double tolerance = surfaceTolerance(job, entries[d].source);
    for (const auto& [key, s] : stated[d]) {
      const bool safe = judgeSite(truth, s.p_W, tolerance).safe;
      for (const std::string& g : {std::string("all"), s.group}) {
        auto& t = state_tally[{entries[d].label, g, siteStateName(s.state)}];
        ++t.first;
        t.second += safe ? 1 : 0;
      }
    }
    stated[d].clear();
  }
}

FrameRecords MergeRun::gatherFrame(const SceneWork& w, std::size_t i) {
  FrameRecords fr;
  fr.lines.resize(entries.size());
  fr.from.assign(entries.size(), nullptr);
  for (auto& s : shards) {
    while (!s->head.is_null() && s->index() <= i) {
      takeHead(*s, w, i, fr);
      s->next();
    }
  }
  const std::string what = "frame index " + std::to_string(i) + " (scene " + w.scene + (fr.frame_id.empty() ? "" : ", frame " + fr.frame_id) + ")";
  if (!fr.frame_from) throw IoError("no shard recorded " + what + " (a shard that is not the evaluation's?)");
  for (std::size_t d = 0; d < entries.size(); ++d) {
    if (!fr.from[d]) throw IoError("no shard recorded " + entries[d].label + " on " + what);
  }
  return fr;
}

// The shard's next record, one of frame i's: the frame line or an entry's line, each from one shard only.
void MergeRun::takeHead(ShardInput& s, const SceneWork& w, std::size_t i, FrameRecords& fr) {
  const std::string where = s.where();
  if (s.index() < i) throw IoError(where + ": a record out of order or repeated (frame index " + std::to_string(s.index()) + ")");
  const std::string scene = s.head.value("scene", std::string()), id = s.head.value("frame", std::string());
  if (scene != w.scene) throw IoError(where + ": frame index " + std::to_string(i) + " is of scene '" + scene + "', not '" + w.scene + "'");
  if (fr.frame_id.empty()) fr.frame_id = id;
  if (id != fr.frame_id) throw IoError(where + ": frame index " + std::to_string(i) + " is frame " + id + " there and " + fr.frame_id + " elsewhere");
  if (isFrameLine(s.head)) {
    if (fr.frame_from) throw IoError("frame " + id + " of scene " + w.scene + " is recorded in two shards: " + fr.frame_from->tag() + " and " + s.tag());
    fr.frame_from = &s;
    fr.frame_line = std::move(s.head);
    return;
  }
  const std::string label = s.head.value("entry", std::string());
  const auto it = entry_index.find(label);
  if (it == entry_index.end()) throw IoError(where + ": a record of '" + label + "', which the evaluation does not list");
  if (fr.from[it->second]) {
    throw IoError("the record of " + label + " on frame " + id + " of scene " + w.scene + " is in two shards: " + fr.from[it->second]->tag() + " and " +
                  s.tag());
  }
  fr.from[it->second] = &s;
  fr.lines[it->second] = std::move(s.head);
}

// One frame's rows of metrics and candidates; on an example frame, its pictures with each method's best
// site marked.
void MergeRun::mergeFrame(const SceneWork& w, std::size_t i, FrameRecords& fr, std::vector<io::SequenceSites>& sequences) {
  const FrameLine frame = frameLineFromJson(fr.frame_line, fr.frame_from->records() + " (frame index " + std::to_string(i) + ")");
  ExampleFrame example;
  cv::Mat marked;
  if (frame.example) {
    const fs::path dir = exampleDir(fr.frame_from->dir, w.scene, fr.frame_id);
    example.scene = w.scene;
    example.frame_id = fr.frame_id;
    example.height_m = frame.height_m;
    example.tilt_deg = frame.tilt_deg;
    example.truth = readPictureBytes(dir / "truth.jpg");
    marked = readExampleBase(dir);
  }
  for (std::size_t d = 0; d < entries.size(); ++d) {
    const json& line = fr.lines[d];
    const std::string where = fr.from[d]->records();
    FrameMetrics fm = entryLineFromJson(line, where);
    fm.condition = conditionLabel(job.sources[entries[d].source]);
    fm.preset = w.preset;
    std::vector<Candidate> cands = candidatesFromJson(line.at("candidates"), where);
    fm.candidates = static_cast<int>(cands.size());
    if (line.contains("params")) sequences[d].setReportedParams(reportedParamsFromJson(line.at("params")));
    if (frame.example) {
      if (!cands.empty()) markSite(marked, cands.front(), frame.T_W_C, result.camera, detectors[d]->uavRadius(), fm.method);
      const fs::path dir = exampleDir(fr.from[d]->dir, w.scene, fr.frame_id);
      const json& names = line.at("maps");
      for (std::size_t k = 0; k < names.size(); ++k) {
        example.maps.push_back({fm.method + " " + names[k].get<std::string>(), readPictureBytes(exampleMapPath(dir, d, k))});
      }
    }
    std::vector<Candidate> refused;
    if (line.contains("refused")) refused = candidatesFromJson(line.at("refused"), where);
    noteStates(d, cands, fm.height_m);
    noteStates(d, refused, fm.height_m);
    sequences[d].add(fr.frame_id, std::move(cands), refused);
    result.frames.push_back(std::move(fm));
  }
  if (frame.example) {
    example.marked = encodeJpeg(marked, 480);
    result.examples.push_back(std::move(example));
  }
}

// Entry d's clusters over the scene judged, and its sites.json written.
SequenceMetrics MergeRun::sequenceMetrics(const SceneWork& w, std::size_t d, io::SequenceSites& sequence, const LandabilityMap& truth) const {
  SequenceMetrics q;
  q.scene = w.scene;
  q.method = entries[d].label;
  const io::SitesDocument& doc = sequence.finish();
  const RankedJudgement r = judgeRanked(truth, doc.clusters, surfaceTolerance(job, entries[d].source));
  q.clusters = static_cast<int>(doc.clusters.size());
  q.top1 = r.top1;
  q.top5 = r.top5;
  q.top10 = r.top10;
  if (!r.sites.empty()) q.top1_debris = r.sites[0].debris ? 1.0 : 0.0;
  q.sites_json = out / "sites" / q.method / w.scene / "sites.json";
  ensureWritableDirectory(q.sites_json.parent_path());
  writeFileAtomic(q.sites_json, io::sitesToJson(doc));
  return q;
}

void MergeRun::checkNothingBeyond(std::size_t total) const {
  for (const auto& s : shards) {
    if (!s->head.is_null()) throw IoError(s->where() + ": a record beyond the evaluation's " + std::to_string(total) + " frames");
  }
}

// What the summaries take from the entries and their detectors: the method, preset and condition, and
// the decision map's operating point at the method's own threshold.
void MergeRun::completeSummaries() {
  for (std::size_t d = 0; d < detectors.size(); ++d) {
    MethodSummary& s = result.summaries[d];
    s.detector = entries[d].detector;
    s.preset = entries[d].preset;
    s.depth = job.sources[entries[d].source].depthName();
    s.pose = job.sources[entries[d].source].poseName();
    s.threshold = detectors[d]->minSafeScore();
    // The curve runs from the highest threshold down: the last point at or above the method's threshold.
    for (const PrPoint& p : s.pr) {
      if (p.threshold + 1e-9 < s.threshold) break;
      s.precision_at_threshold = p.precision;
      s.recall_at_threshold = p.recall;
    }
  }
}

}  // namespace

EvalResult mergeEval(const fs::path& out, const MergeOptions& options, const EvalProgress& progress) {
  Shards shards = openShards(shardDirs(out, options));
  checkShardCount(shards, out);
  checkAgreement(shards);
  const ShardInput& first = *shards.front();
  const std::string first_where = (first.dir / "shard.json").string();
  const EvalJob job = evalJobFromJson(first.manifest, out, first_where);
  job.validate();
  MergeRun run(out, job, progress, shards);
  run.start(first.manifest, first_where);
  EvalResult& result = run.result;
  const std::vector<SceneWork> scenes = scenesFromJson(first.manifest.at("evaluation"));
  for (const SceneWork& w : scenes) {
    result.scenes.push_back(w.scene);
    result.scene_presets[w.scene] = w.preset;
  }
  const std::size_t total = scenes.empty() ? 0 : scenes.back().first + scenes.back().count;
  if (result.has_stereo_error) {
    for (const auto& s : shards) result.stereo_error += stereoStatsFromJson(readJsonFile(s->dir / "stereo.json"), (s->dir / "stereo.json").string());
  }
  removeSummaries(out);
  result.frames.reserve(total * run.entries.size());  // one row per frame and entry, held for the bootstrap
  for (auto& s : shards) {
    s->in.open(s->dir / "records.jsonl");
    if (!s->in) throw IoError(s->records() + ": cannot read the shard's records");
    s->next();
  }
  for (const SceneWork& w : scenes) run.mergeScene(w);
  run.checkNothingBeyond(total);
  result.summaries = summarize(result.methods, result.frames, result.sequences, job.resamples, job.seed, job.level);
  run.completeSummaries();
  for (const auto& [key, t] : run.state_tally) {
    run.result.states.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), t.first, t.second});
  }
  if (progress) progress("writing metrics and report", 0, 1);
  writeMetrics(result, job, out);
  result.report = out / "report.html";
  writeReport(result, job, result.report);
  return std::move(run.result);
}

EvalResult runEval(const EvalJob& job, const EvalProgress& progress) {
  if (!job.shard.whole()) throw std::invalid_argument("shard: runEval is the one-process evaluation (runEvalShard runs a shard)");
  const ShardSummary s = runEvalShard(job, progress);
  MergeOptions m;
  m.shards = {s.dir};
  return mergeEval(job.out, m, progress);
}

}  // namespace autoland::eval
