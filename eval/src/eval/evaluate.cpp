// The evaluation's job and results, the summaries, and the metrics files with their reader (eval/evaluate.hpp).
#include <autoland/eval/evaluate.hpp>

#include <autoland/base/check.hpp>
#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/json/json_file.hpp>

#include "identity.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

namespace autoland::eval {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

std::string conditionLabel(const io::FrameSource& s) {
  const bool st = s.depth == io::FrameSource::Depth::kStereo, est = s.pose == io::FrameSource::Pose::kEstimated;
  return st && est ? "stereo+est" : st ? "stereo" : est ? "est" : "";
}

std::string entryMethod(const std::string& label) { return label.substr(0, label.find_first_of(":@")); }

void EvalJob::validate() const {
  if (methods.empty()) throw std::invalid_argument("methods: give at least one method");
  if (sources.empty()) throw std::invalid_argument("sources: give at least one depth and pose");
  for (std::size_t i = 0; i < sources.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (sources[i].depth == sources[k].depth && sources[i].pose == sources[k].pose) throw std::invalid_argument("sources: listed twice");
    }
  }
  std::set<std::string> seen;
  for (const auto& m : methods) {
    if (!seen.insert(m).second) throw std::invalid_argument("methods: '" + m + "' is listed twice");
  }
  truth.validate();
  checkRange("eval", "surface_tolerance_m", surface_tolerance_m, 1e-4, 10.0);
  checkRange("eval", "max_frames", max_frames, 0, 1e9);
  checkRange("eval", "resamples", resamples, 1, 1e6);
  checkRange("eval", "level", level, 0.5, 0.999);
  checkRange("eval", "examples", examples, 0, 20);
  if (shard.n < 1 || shard.k < 1 || shard.k > shard.n) throw std::invalid_argument("shard: wants K/N with 1 <= K <= N");
}

namespace {

// A method's registry entry, or an entry with the default (grey) colours for a name the registry lacks.
const DetectorInfo& infoOrDefault(const std::string& m) {
  static const DetectorInfo unknown;
  const std::string d = entryMethod(m);
  return detectors::registry().contains(d) ? detectors::registry().info(d) : unknown;
}

}  // namespace

cv::Scalar methodColour(const std::string& m) {
  const auto& c = infoOrDefault(m).colour_rgb;
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}
std::string methodColourHex(const std::string& m) { return infoOrDefault(m).colour_hex; }


std::pair<long, long> siteLatticeKey(const Eigen::Vector3d& p_W) {
  return {std::lround(p_W.x() * 100.0), std::lround(p_W.y() * 100.0)};
}

std::string heightGroup(double height_m) {
  char b[32];
  std::snprintf(b, sizeof b, "h%02.0f", height_m);
  return b;
}

std::vector<MethodSummary> summarize(const std::vector<std::string>& methods, const std::vector<FrameMetrics>& frames,
                                     const std::vector<SequenceMetrics>& sequences, int resamples, std::uint64_t seed,
                                     double level) {
  // Each method's summary stands on its own rows and seeds: the methods are summarised in parallel.
  std::vector<MethodSummary> out(methods.size());
  tbb::parallel_for(std::size_t(0), methods.size(), [&](std::size_t mi) {
    const std::string& m = methods[mi];
    MethodSummary s;
    s.method = m;
    std::vector<double> top1, top5, top10, debris, safe_debris, zerr, ms;
    double dist_sum = 0;
    int dist_n = 0;
    std::map<std::string, std::vector<double>> stage;
    std::vector<std::string> stage_order;
    std::map<double, std::vector<double>> tilt, height;
    std::map<std::string, std::vector<double>> preset, preset_debris;
    std::vector<const ScoreHistogram*> hists;
    for (const FrameMetrics& f : frames) {
      if (f.method != m) continue;
      ++s.frames;
      if (f.candidates == 0) ++s.frames_without_sites;
      top1.push_back(f.top1);
      top5.push_back(f.top5);
      top10.push_back(f.top10);
      debris.push_back(f.top1_debris);
      safe_debris.push_back(f.top1_safe_debris);
      zerr.push_back(f.top1_z_error_m);
      ms.push_back(f.ms);
      if (std::isfinite(f.top1_distance_m)) {
        dist_sum += f.top1_distance_m;
        ++dist_n;
      }
      for (const auto& [name, t] : f.stage_ms) {
        if (!stage.count(name)) stage_order.push_back(name);
        stage[name].push_back(t);
      }
      tilt[f.tilt_deg].push_back(f.top1);
      height[f.height_m].push_back(f.top1);
      const std::string pk = f.preset.empty() ? std::string("(none)") : f.preset;
      preset[pk].push_back(f.top1);
      preset_debris[pk].push_back(f.top1_debris);
      if (f.has_map) hists.push_back(&f.histogram);
    }
    // Every interval gets its own seed derived from the job's, so intervals do not share resamples.
    std::uint64_t k = seed * 1000003ULL;
    s.top1 = bootstrapMean(top1, resamples, ++k, level);
    s.top5 = bootstrapMean(top5, resamples, ++k, level);
    s.top10 = bootstrapMean(top10, resamples, ++k, level);
    s.debris = bootstrapMean(debris, resamples, ++k, level);
    s.safe_debris = bootstrapMean(safe_debris, resamples, ++k, level);
    std::vector<double> q1, q5, q10, qd;
    for (const SequenceMetrics& q : sequences) {
      if (q.method != m) continue;
      if (q.clusters == 0) ++s.sequences_without_sites;
      q1.push_back(q.top1);
      q5.push_back(q.top5);
      q10.push_back(q.top10);
      qd.push_back(q.top1_debris);
    }
    s.seq_top1 = bootstrapMean(q1, resamples, ++k, level);
    s.seq_top5 = bootstrapMean(q5, resamples, ++k, level);
    s.seq_top10 = bootstrapMean(q10, resamples, ++k, level);
    s.seq_debris = bootstrapMean(qd, resamples, ++k, level);
    if (!hists.empty()) {
      s.ap = bootstrapAp(hists, resamples, ++k, level);
      ScoreHistogram all;
      for (const auto* h : hists) all += *h;
      s.pr = prCurve(all);
    }
    if (dist_n > 0) s.distance_mean_m = dist_sum / dist_n;
    s.z_error_median_m = quantile(zerr, 0.5);
    s.z_error_p95_m = quantile(zerr, 0.95);
    s.ms_median = quantile(ms, 0.5);
    s.ms_p95 = quantile(ms, 0.95);
    for (const auto& name : stage_order) s.stages.push_back({name, {quantile(stage[name], 0.5), quantile(stage[name], 0.95)}});
    for (auto& [key, v] : tilt) s.by_tilt[key] = bootstrapMean(v, resamples, ++k, level);
    for (auto& [key, v] : height) s.by_height[key] = bootstrapMean(v, resamples, ++k, level);
    for (auto& [key, v] : preset) s.by_preset[key] = bootstrapMean(v, resamples, ++k, level);
    for (auto& [key, v] : preset_debris) s.debris_by_preset[key] = bootstrapMean(v, resamples, ++k, level);
    out[mi] = std::move(s);
  });
  return out;
}

// ---------------------------------------------------------------- metrics files
namespace {

ojson intervalToJson(const Interval& i) {
  return {{"value", numberOrNull(i.value)}, {"lo", numberOrNull(i.lo)}, {"hi", numberOrNull(i.hi)}, {"n", i.n}};
}

std::string csvNum(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A text field of RFC 4180 CSV: quoted when it holds a comma, a quote or a line break.
std::string csvText(const std::string& t) {
  if (t.find_first_of(",\"\r\n") == std::string::npos) return t;
  std::string q = "\"";
  for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string keyOf(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A method's summary in metrics.json: every metric with its interval, the curve, the run times and the
// breakdowns.
ojson methodSummaryToJson(const MethodSummary& s) {
  ojson m;
  m["detector"] = s.detector;
  m["preset"] = s.preset;
  m["condition"] = {{"depth", s.depth}, {"pose", s.pose}};
  m["top1_distance_mean_m"] = numberOrNull(s.distance_mean_m);
  m["frames"] = s.frames;
  m["frames_without_sites"] = s.frames_without_sites;
  m["sequences_without_sites"] = s.sequences_without_sites;
  m["frame_top1"] = intervalToJson(s.top1);
  m["frame_top5"] = intervalToJson(s.top5);
  m["frame_top10"] = intervalToJson(s.top10);
  m["sequence_top1"] = intervalToJson(s.seq_top1);
  m["sequence_top5"] = intervalToJson(s.seq_top5);
  m["sequence_top10"] = intervalToJson(s.seq_top10);
  m["top1_debris"] = intervalToJson(s.debris);
  m["top1_safe_debris"] = intervalToJson(s.safe_debris);
  m["sequence_top1_debris"] = intervalToJson(s.seq_debris);
  m["average_precision"] = intervalToJson(s.ap);
  ojson pr = ojson::array();
  for (const PrPoint& p : s.pr) pr.push_back({numberOrNull(p.threshold), numberOrNull(p.precision), numberOrNull(p.recall)});
  m["at_threshold"] = {{"threshold", s.threshold}, {"precision", numberOrNull(s.precision_at_threshold)},
                       {"recall", numberOrNull(s.recall_at_threshold)}};
  m["pr_curve"] = {{"columns", {"threshold", "precision", "recall"}}, {"points", pr}};
  m["z_error_m"] = {{"median", numberOrNull(s.z_error_median_m)}, {"p95", numberOrNull(s.z_error_p95_m)}};
  ojson rt = {{"median_ms", numberOrNull(s.ms_median)}, {"p95_ms", numberOrNull(s.ms_p95)}};
  ojson stages = ojson::array();
  for (const auto& [name, q] : s.stages) stages.push_back({{"stage", name}, {"median_ms", numberOrNull(q.first)}, {"p95_ms", numberOrNull(q.second)}});
  rt["stages"] = stages;
  m["runtime"] = rt;
  ojson bt = ojson::object(), bh = ojson::object(), bp = ojson::object();
  for (const auto& [k, v] : s.by_tilt) bt[keyOf(k)] = intervalToJson(v);
  for (const auto& [k, v] : s.by_height) bh[keyOf(k)] = intervalToJson(v);
  for (const auto& [k, v] : s.by_preset) bp[k] = intervalToJson(v);
  m["frame_top1_by"] = {{"tilt_deg", bt}, {"height_m", bh}, {"preset", bp}};
  ojson dp = ojson::object();
  for (const auto& [k, v] : s.debris_by_preset) dp[k] = intervalToJson(v);
  m["top1_debris_by"] = {{"preset", dp}};
  return m;
}

// The stereo depth error against range of metrics.json: the range bins with exact depth in them.
ojson stereoErrorToJson(const EvalResult& r) {
  const sensor::StereoErrorStats& st = r.stereo_error;
  ojson bins = ojson::array();
  for (const sensor::RangeBin& b : st.bins) {
    if (b.truth == 0) continue;
    bins.push_back({{"lo_m", b.lo_m}, {"hi_m", numberOrNull(b.hi_m)}, {"truth_px", b.truth}, {"measured_px", b.measured},
                    {"median_abs_dz_m", numberOrNull(b.abs_dz.quantile(0.5))}, {"p90_abs_dz_m", numberOrNull(b.abs_dz.quantile(0.9))},
                    {"sigma_d_px", numberOrNull(b.dd.robustSigma())}});
  }
  return {{"baseline_m", r.rig.baseline_m}, {"fb_px_m", r.rig.fb(r.camera)}, {"frames", st.frames},
          {"sigma_d_px", numberOrNull(st.dd_all.robustSigma())}, {"range_bins", bins}};
}

ojson metricsToJson(const EvalResult& r, const EvalJob& job, const fs::path& dir) {
  ojson j;
  j["format"] = "autoland-eval";
  j["version"] = 1;
  j["dataset"] = fs::absolute(job.dataset).lexically_normal().string();
  j["methods"] = r.methods;
  ojson scenes = ojson::array();
  for (const auto& s : r.scenes) scenes.push_back({{"scene", s}, {"preset", r.scene_presets.at(s)}});
  j["scenes"] = scenes;
  j["truth"] = truthToJson(job);
  j["bootstrap"] = bootstrapToJson(job);
  ojson methods = ojson::object();
  for (const MethodSummary& s : r.summaries) methods[s.method] = methodSummaryToJson(s);
  j["results"] = methods;
  ojson seqs = ojson::array();
  for (const SequenceMetrics& q : r.sequences) {
    seqs.push_back({{"scene", q.scene}, {"method", q.method}, {"clusters", q.clusters}, {"top1", numberOrNull(q.top1)},
                    {"top5", numberOrNull(q.top5)}, {"top10", numberOrNull(q.top10)}, {"top1_debris", numberOrNull(q.top1_debris)},
                    {"sites", fs::relative(q.sites_json, dir).string()}});
  }
  j["sequences"] = seqs;
  if (!r.states.empty()) {
    ojson states = ojson::array();
    for (const StateCount& s : r.states) {
      const Interval i = wilsonInterval(s.safe, s.n, job.level);
      states.push_back({{"method", s.method}, {"group", s.group}, {"state", s.state}, {"n", s.n}, {"safe", s.safe},
                        {"share", numberOrNull(i.value)}, {"lo", numberOrNull(i.lo)}, {"hi", numberOrNull(i.hi)}});
    }
    j["site_states"] = states;
  }
  if (r.has_stereo_error) j["stereo_error"] = stereoErrorToJson(r);
  return j;
}

// metrics.csv: method,metric,group,value,lo,hi,n.
std::string metricsCsv(const EvalResult& r) {
  std::ostringstream csv;
  csv << "method,metric,group,value,lo,hi,n\n";
  const auto row = [&](const std::string& m, const std::string& metric, const std::string& group, const Interval& i) {
    csv << csvText(m) << "," << csvText(metric) << "," << csvText(group) << "," << csvNum(i.value) << "," << csvNum(i.lo) << "," << csvNum(i.hi) << ","
        << i.n << "\n";
  };
  const auto point = [&](const std::string& m, const std::string& metric, double v, int n) {
    Interval i;
    i.value = v;
    i.n = n;
    row(m, metric, "all", i);
  };
  for (const MethodSummary& s : r.summaries) {
    row(s.method, "frame_top1", "all", s.top1);
    row(s.method, "frame_top5", "all", s.top5);
    row(s.method, "frame_top10", "all", s.top10);
    row(s.method, "sequence_top1", "all", s.seq_top1);
    row(s.method, "sequence_top5", "all", s.seq_top5);
    row(s.method, "sequence_top10", "all", s.seq_top10);
    row(s.method, "top1_debris", "all", s.debris);
    row(s.method, "top1_safe_debris", "all", s.safe_debris);
    row(s.method, "sequence_top1_debris", "all", s.seq_debris);
    row(s.method, "average_precision", "all", s.ap);
    point(s.method, "frames_without_sites", s.frames_without_sites, s.frames);
    point(s.method, "sequences_without_sites", s.sequences_without_sites, s.seq_top1.n + s.sequences_without_sites);
    point(s.method, "precision_at_threshold", s.precision_at_threshold, s.frames);
    point(s.method, "recall_at_threshold", s.recall_at_threshold, s.frames);
    point(s.method, "z_error_median_m", s.z_error_median_m, s.frames);
    point(s.method, "z_error_p95_m", s.z_error_p95_m, s.frames);
    point(s.method, "runtime_median_ms", s.ms_median, s.frames);
    point(s.method, "runtime_p95_ms", s.ms_p95, s.frames);
    for (const auto& [name, q] : s.stages) {
      point(s.method, "stage_median_ms:" + name, q.first, s.frames);
      point(s.method, "stage_p95_ms:" + name, q.second, s.frames);
    }
    for (const auto& [k, v] : s.by_tilt) row(s.method, "frame_top1", "tilt_deg=" + keyOf(k), v);
    for (const auto& [k, v] : s.by_height) row(s.method, "frame_top1", "height_m=" + keyOf(k), v);
    for (const auto& [k, v] : s.by_preset) row(s.method, "frame_top1", "preset=" + k, v);
    for (const auto& [k, v] : s.debris_by_preset) row(s.method, "top1_debris", "preset=" + k, v);
  }
  return csv.str();
}

// frames.csv: one row per frame and entry.
std::string framesCsv(const EvalResult& r) {
  std::ostringstream fc;
  fc << "scene,preset,frame_id,height_m,tilt_deg,pan_deg,method,candidates,top1,top5,top10,top1_debris,"
        "top1_safe_debris,top1_z_error_m,average_precision,truth_landable_share,ms,stages_ms,condition,top1_distance_m\n";
  for (const FrameMetrics& f : r.frames) {
    fc << csvText(f.scene) << "," << csvText(f.preset) << "," << csvText(f.frame_id) << "," << csvNum(f.height_m) << "," << csvNum(f.tilt_deg) << ","
       << csvNum(f.pan_deg) << "," << csvText(f.method) << "," << f.candidates << "," << csvNum(f.top1) << "," << csvNum(f.top5) << ","
       << csvNum(f.top10) << "," << csvNum(f.top1_debris) << "," << csvNum(f.top1_safe_debris) << ","
       << csvNum(f.top1_z_error_m) << "," << csvNum(f.ap) << "," << csvNum(f.truth_share) << "," << csvNum(f.ms) << ",";
    std::string stages;
    for (std::size_t i = 0; i < f.stage_ms.size(); ++i) {
      stages += (i ? ";" : "") + f.stage_ms[i].first + "=" + csvNum(f.stage_ms[i].second);
    }
    fc << csvText(stages) << "," << csvText(f.condition) << "," << csvNum(f.top1_distance_m) << "\n";
  }
  return fc.str();
}

}  // namespace

void writeMetrics(const EvalResult& r, const EvalJob& job, const fs::path& dir) {
  ensureWritableDirectory(dir);
  writeFileAtomic(dir / "metrics.json", metricsToJson(r, job, dir).dump(1) + "\n");
  writeFileAtomic(dir / "metrics.csv", metricsCsv(r));
  writeFileAtomic(dir / "frames.csv", framesCsv(r));
}

// ---------------------------------------------------------------- metrics.json read back
namespace {

double numOrNaN(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return kNaN;
  return jsonNumber(j, key, where);
}

Interval intervalFromJson(const nlohmann::json& m, const char* key, const std::string& where) {
  const nlohmann::json& j = jsonKey(m, key, where);
  const std::string w = where + "." + key;
  Interval i;
  i.value = numOrNaN(j, "value", w);
  i.lo = numOrNaN(j, "lo", w);
  i.hi = numOrNaN(j, "hi", w);
  i.n = jsonInt(j, "n", w);
  return i;
}

// A method's summary as readMetrics gives it back (the breakdowns and the curve stay in the file).
MethodSummary methodSummaryFromJson(const nlohmann::json& m, const std::string& name, const std::string& w) {
  MethodSummary s;
  s.method = name;
  s.detector = m.contains("detector") && m.at("detector").is_string() ? m.at("detector").get<std::string>() : entryMethod(name);
  if (m.contains("preset") && m.at("preset").is_string()) s.preset = m.at("preset").get<std::string>();
  if (m.contains("condition") && m.at("condition").is_object()) {
    const nlohmann::json& c = m.at("condition");
    if (c.contains("depth") && c.at("depth").is_string()) s.depth = c.at("depth").get<std::string>();
    if (c.contains("pose") && c.at("pose").is_string()) s.pose = c.at("pose").get<std::string>();
  }
  s.distance_mean_m = numOrNaN(m, "top1_distance_mean_m", w);
  s.frames = jsonInt(m, "frames", w);
  s.frames_without_sites = jsonInt(m, "frames_without_sites", w);
  s.sequences_without_sites = jsonInt(m, "sequences_without_sites", w);
  s.top1 = intervalFromJson(m, "frame_top1", w);
  s.top5 = intervalFromJson(m, "frame_top5", w);
  s.top10 = intervalFromJson(m, "frame_top10", w);
  s.seq_top1 = intervalFromJson(m, "sequence_top1", w);
  s.seq_top5 = intervalFromJson(m, "sequence_top5", w);
  s.seq_top10 = intervalFromJson(m, "sequence_top10", w);
  s.debris = intervalFromJson(m, "top1_debris", w);
  s.safe_debris = intervalFromJson(m, "top1_safe_debris", w);
  s.seq_debris = intervalFromJson(m, "sequence_top1_debris", w);
  s.ap = intervalFromJson(m, "average_precision", w);
  const nlohmann::json& at = jsonKey(m, "at_threshold", w);
  s.threshold = jsonNumber(at, "threshold", w + ".at_threshold");
  s.precision_at_threshold = numOrNaN(at, "precision", w);
  s.recall_at_threshold = numOrNaN(at, "recall", w);
  const nlohmann::json& z = jsonKey(m, "z_error_m", w);
  s.z_error_median_m = numOrNaN(z, "median", w);
  s.z_error_p95_m = numOrNaN(z, "p95", w);
  const nlohmann::json& rt = jsonKey(m, "runtime", w);
  s.ms_median = numOrNaN(rt, "median_ms", w);
  s.ms_p95 = numOrNaN(rt, "p95_ms", w);
  return s;
}

}  // namespace

EvalMetrics readMetrics(const fs::path& path) {
  const std::string where = path.string();
  const nlohmann::json j = readJsonFile(path);
  checkFormat(j, where, "autoland-eval", 1);
  EvalMetrics out;
  const nlohmann::json& methods = jsonKey(j, "methods", where);
  if (!methods.is_array()) throw IoError(where + ": methods must be a list");
  for (const auto& m : methods) {
    if (!m.is_string()) throw IoError(where + ": every method must be a name");
    out.methods.push_back(m.get<std::string>());
  }
  const nlohmann::json& results = jsonKey(j, "results", where);
  for (const std::string& name : out.methods) {
    out.summaries.push_back(methodSummaryFromJson(jsonKey(results, name.c_str(), where + " results"), name, where + " results." + name));
  }
  return out;
}

}  // namespace autoland::eval
