// The run's identity (identity.hpp).
#include "identity.hpp"

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/io/hash.hpp>
#include <autoland/io/json_codecs.hpp>
#include <autoland/json/json_file.hpp>

#include <set>
#include <stdexcept>
#include <system_error>

namespace autoland::eval {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

std::string absoluteOrEmpty(const fs::path& p) { return p.empty() ? std::string() : fs::absolute(p).lexically_normal().string(); }

// The ground-truth parameters and the surface tolerance of truthToJson, into the job.
void truthFromJson(json t, const std::string& where, EvalJob& job) {
  job.surface_tolerance_m = t.at("surface_tolerance_m").get<double>();
  t.erase("surface_tolerance_m");
  for (const auto& f : TruthParams::table()) {
    if (!t.contains(f.name)) throw IoError(where + ": the truth parameters lack " + f.name);
  }
  paramsFromJson(job.truth, TruthParams::table(), t, where);
}

}  // namespace

std::vector<Entry> makeEntries(const EvalJob& job) {
  std::vector<Entry> entries;
  for (std::size_t si = 0; si < job.sources.size(); ++si) {
    const std::string cond = conditionLabel(job.sources[si]);
    for (const std::string& m : job.methods) {
      Entry e;
      e.entry = m;
      e.detector = entryMethod(m);
      const auto cfg = job.configs.find(m);
      e.preset = cfg != job.configs.end() && !cfg->second.preset.empty() ? cfg->second.preset
                 : m.find(':') != std::string::npos                     ? m.substr(m.find(':') + 1)
                                                                        : std::string();
      e.label = m + (cond.empty() ? "" : "@" + cond);
      e.source = si;
      entries.push_back(e);
    }
  }
  return entries;
}

std::vector<std::unique_ptr<Detector>> makeDetectors(const EvalJob& job, std::vector<Entry>& entries) {
  std::vector<std::unique_ptr<Detector>> detectors;
  for (Entry& e : entries) {
    const auto it = job.configs.find(e.entry);
    DetectorConfig cfg = it == job.configs.end() ? DetectorConfig() : it->second;
    cfg.preset = e.preset;
    detectors.push_back(detectors::registry().create(e.detector, cfg));
    e.sequential = detectors.back()->keepsSequenceState();
  }
  return detectors;
}

fs::path truthCacheOf(const EvalJob& job) { return job.truth_cache.empty() ? job.out / "truth-cache" : job.truth_cache; }

void removeSummaries(const fs::path& out) {
  ensureWritableDirectory(out);
  for (const char* f : {"report.html", "metrics.json", "metrics.csv", "frames.csv"}) {
    std::error_code ec;
    fs::remove(out / f, ec);
    if (ec) throw IoError((out / f).string() + ": cannot remove the earlier run's file (" + ec.message() + ")");
  }
}

ojson truthToJson(const EvalJob& job) {
  ojson t = paramsToJson(job.truth, TruthParams::table());
  t["surface_tolerance_m"] = job.surface_tolerance_m;
  return t;
}

ojson bootstrapToJson(const EvalJob& job) { return {{"resamples", job.resamples}, {"seed", job.seed}, {"level", job.level}}; }

json detectorConfigToJson(const DetectorConfig& c) {
  json o = json::object();
  for (const auto& [k, v] : c.overrides) o[k] = v;
  json f = json::object();
  for (const auto& [k, v] : c.files) f[k] = absoluteOrEmpty(v);
  return {{"preset", c.preset}, {"overrides", o}, {"files", f}};
}

DetectorConfig detectorConfigFromJson(const json& j) {
  DetectorConfig c;
  c.preset = j.at("preset").get<std::string>();
  c.overrides = j.at("overrides").get<std::map<std::string, double>>();
  c.files = j.at("files").get<std::map<std::string, std::string>>();
  return c;
}

json evaluationToJson(const EvalJob& job, const std::string& dataset_sha256, const std::vector<SceneWork>& scenes) {
  json configs = json::object();
  for (const std::string& m : job.methods) {
    const auto it = job.configs.find(m);
    configs[m] = detectorConfigToJson(it == job.configs.end() ? DetectorConfig() : it->second);
  }
  json sources = json::array();
  for (const io::FrameSource& s : job.sources) {
    sources.push_back({s.depthName(), s.poseName()});
    if (s.sigma_d_px > 0.0) sources.back().push_back(s.sigma_d_px);  // --sigma-d: part of what the records depend on
  }
  json sj = json::array();
  for (const SceneWork& s : scenes) {
    sj.push_back({{"scene", s.scene}, {"frames", s.count}, {"truth_key", s.truth_key}, {"preset", s.preset}});
  }
  return {{"dataset", fs::absolute(job.dataset).lexically_normal().string()},
          {"dataset_sha256", dataset_sha256},
          {"methods", job.methods},
          {"configs", configs},
          {"sources", sources},
          {"truth", json(truthToJson(job))},
          {"max_frames", job.max_frames},
          {"examples", job.examples},
          {"scenes", sj}};
}

std::vector<SceneWork> scenesFromJson(const json& evaluation) {
  std::vector<SceneWork> scenes;
  std::size_t total = 0;
  for (const json& sj : evaluation.at("scenes")) {
    SceneWork w;
    w.scene = sj.at("scene").get<std::string>();
    w.preset = sj.at("preset").get<std::string>();
    w.truth_key = sj.at("truth_key").get<std::string>();
    w.count = sj.at("frames").get<std::size_t>();
    w.first = total;
    total += w.count;
    scenes.push_back(std::move(w));
  }
  return scenes;
}

ojson shardManifestToJson(const EvalJob& job, const json& evaluation, const PinholeCamera& camera, double baseline_m, bool complete) {
  ojson m;
  m["format"] = kShardFormat;
  m["version"] = kShardVersion;
  m["shard"] = {{"k", job.shard.k}, {"n", job.shard.n}};
  m["complete"] = complete;
  m["evaluation"] = evaluation;
  m["bootstrap"] = bootstrapToJson(job);
  // Through json: the camera's keys sorted, as shard.json has always held them.
  m["camera"] = json(io::cameraToJson(camera));
  m["baseline_m"] = baseline_m;
  m["truth_cache"] = fs::absolute(truthCacheOf(job)).lexically_normal().string();
  m["scenes_dir"] = absoluteOrEmpty(job.scenes_dir);
  return m;
}

EvalJob evalJobFromJson(const json& m, const fs::path& out, const std::string& where) {
  EvalJob job;
  try {
    const json& e = m.at("evaluation");
    job.dataset = e.at("dataset").get<std::string>();
    job.out = out;
    job.scenes_dir = m.at("scenes_dir").get<std::string>();
    job.methods = e.at("methods").get<std::vector<std::string>>();
    for (auto it = e.at("configs").begin(); it != e.at("configs").end(); ++it) job.configs[it.key()] = detectorConfigFromJson(*it);
    job.sources.clear();
    for (const json& s : e.at("sources")) {
      job.sources.push_back(io::FrameSource::parse(s.at(0).get<std::string>(), s.at(1).get<std::string>()));
      if (s.size() > 2) job.sources.back().sigma_d_px = s.at(2).get<double>();
    }
    truthFromJson(e.at("truth"), where, job);
    job.max_frames = e.at("max_frames").get<int>();
    job.examples = e.at("examples").get<int>();
    const json& b = m.at("bootstrap");
    job.resamples = b.at("resamples").get<int>();
    job.seed = b.at("seed").get<std::uint64_t>();
    job.level = b.at("level").get<double>();
    job.truth_cache = m.at("truth_cache").get<std::string>();
  } catch (const json::exception& x) {
    throw IoError(where + ": a malformed shard description (" + x.what() + ")");
  } catch (const std::invalid_argument& x) {
    throw IoError(where + ": " + x.what());
  }
  return job;
}

std::string differingKeys(const json& a, const json& b) {
  std::string out;
  std::set<std::string> keys;
  for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
  for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
  for (const std::string& k : keys) {
    if (!a.contains(k) || !b.contains(k) || a.at(k) != b.at(k)) out += (out.empty() ? "" : ", ") + k;
  }
  return out;
}

std::string datasetSha256(const io::DatasetReader& reader, const std::vector<std::string>& scenes) {
  std::string text = readTextFile(reader.info().root / "dataset.json");
  for (const std::string& s : scenes) {
    const fs::path f = reader.sceneDir(s) / "frames.jsonl";
    text += io::sha256OfFile(f);
  }
  return io::sha256Hex(text.data(), text.size());
}

}  // namespace autoland::eval
