// The evaluation's detection pass, one shard of it at a time, and the merge of shards into the result
// and its files (evaluate.hpp). A one-process evaluation is shard 1/1 merged: one code path, so that a
// sharded evaluation and a one-process one of the same frames cannot differ.
//
// <out>/shards/shard-K-of-N/
//   shard.json      the evaluation (what must agree between shards and between a run and its resume),
//                   the bootstrap, the camera, and "complete" once every frame of the shard is recorded
//   records.jsonl   per frame in order: one line per entry the shard owns on it ("entry"), and one line
//                   for the frame itself when the shard owns the frame ("frame_line"); a frame's lines
//                   are appended together and flushed
//   examples/       pictures of the report's example frames, written before the records that name them
//   stereo.json     the stereo statistics of the frames the shard owns, once complete
#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/hash.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/scenes/scene.hpp>

#include "eval_json.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

namespace autoland::eval {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

constexpr const char* kShardFormat = "autoland-eval-shard";
constexpr int kShardVersion = 1;

// How far off the top surface a site may be. On exact depth and pose, the surface tolerance (a site at
// the foot of a wall is not on the roof). On the sensor, a site's height carries the stereo or GPS error
// (metres at 20 m); the UAV descends onto its x, y until touchdown, so it is judged by the top surface
// under its x, y, and its z error is reported beside it.
double surfaceTolerance(const EvalJob& job, std::size_t source) {
  return job.sources[source].truth() ? job.surface_tolerance_m : std::numeric_limits<double>::infinity();
}


// The ground truth over a frame's picture (BGR): landable green, judged but not landable red, not judged
// (no depth, off the map) grey.
cv::Mat truthOverlay(const cv::Mat& bgr, const cv::Mat& mask, const cv::Mat& judged) {
  cv::Mat overlay = bgr.clone();
  overlay.setTo(cv::Scalar(40, 40, 40), judged == 0);
  const cv::Mat green(bgr.size(), CV_8UC3, cv::Scalar(60, 200, 60)), red(bgr.size(), CV_8UC3, cv::Scalar(60, 60, 200));
  cv::Mat blend;
  cv::addWeighted(bgr, 0.4, green, 0.6, 0.0, blend);
  blend.copyTo(overlay, mask);
  cv::addWeighted(bgr, 0.5, red, 0.5, 0.0, blend);
  blend.copyTo(overlay, (judged != 0) & (mask == 0));
  return overlay;
}

// A method's best site circled at the UAV's footprint, where it really is: its coordinates projected with
// the true pose (the detector may have placed it with a drifted one), at the site's own depth.
void markSite(cv::Mat& bgr, const Candidate& c, const Eigen::Isometry3d& T_W_C, const PinholeCamera& camera,
              double radius_m, const std::string& method) {
  const Eigen::Vector3d p_C = T_W_C.inverse() * c.p_W;
  if (!(p_C.z() > 0.1)) return;
  const Eigen::Vector2d uv = camera.project(p_C);
  const cv::Point at(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
  if (at.x < 0 || at.y < 0 || at.x >= bgr.cols || at.y >= bgr.rows) return;
  const double z = std::max(0.5, p_C.z());
  const int r = std::max(4, static_cast<int>(std::lround(camera.fx * radius_m / z)));
  const cv::Scalar rgb = methodColour(method);
  const cv::Scalar colour(rgb[2], rgb[1], rgb[0]);
  cv::circle(bgr, at, r + 3, cv::Scalar(0, 0, 0), 5, cv::LINE_AA);
  cv::circle(bgr, at, r + 3, colour, 3, cv::LINE_AA);
  cv::drawMarker(bgr, at, colour, cv::MARKER_CROSS, 10, 2);
}

std::vector<unsigned char> encodeJpeg(const cv::Mat& bgr, int width = 320) {
  cv::Mat small;
  cv::resize(bgr, small, cv::Size(width, bgr.rows * width / bgr.cols), 0, 0, cv::INTER_AREA);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".jpg", small, bytes, {cv::IMWRITE_JPEG_QUALITY, 88})) throw IoError("JPEG encoding failed");
  return bytes;
}

cv::Mat baseBgr(const cv::Mat& rgb, const cv::Mat& depth) {
  cv::Mat bgr;
  if (!rgb.empty()) {
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    return bgr;
  }
  cv::Mat grey;
  cv::Mat d = depth.clone();
  cv::patchNaNs(d, 0.0);
  double lo = 0, hi = 1;
  cv::minMaxLoc(d, &lo, &hi);
  d.convertTo(grey, CV_8UC1, hi > 0 ? 255.0 / hi : 1.0);
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

std::vector<bool> safeFlags(const std::vector<SiteTruth>& t) {
  std::vector<bool> out;
  out.reserve(t.size());
  for (const auto& s : t) out.push_back(s.safe);
  return out;
}

// The frames shown in the report: per scene its first frame at the smallest tilt, then per scene its
// first frame at the largest tilt, until `count`.
std::set<std::pair<std::string, std::string>> chooseExamples(
    const std::vector<std::pair<std::string, std::vector<io::FrameRecord>>>& scenes, int count) {
  std::set<std::pair<std::string, std::string>> chosen;
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [scene, frames] : scenes) {
      if (static_cast<int>(chosen.size()) >= count || frames.empty()) continue;
      const auto cmp = [](const io::FrameRecord& a, const io::FrameRecord& b) { return a.tilt_deg < b.tilt_deg; };
      const io::FrameRecord& f = pass == 0 ? *std::min_element(frames.begin(), frames.end(), cmp)
                                           : *std::max_element(frames.begin(), frames.end(), cmp);
      chosen.insert({scene, f.frame_id});
    }
  }
  return chosen;
}

// The preset of a scene's recipe; "" when there is none (a foreign or missing scene.json).
std::string scenePreset(const fs::path& scene_json) {
  if (!fs::exists(scene_json)) return "";
  try {
    return scenes::readSceneRecipe(scene_json).params.preset;
  } catch (const IoError&) {
    return "";
  }
}


// ---------------------------------------------------------------- what every shard and the merge agree on

struct Entry {
  std::string label, entry, detector, preset;
  std::size_t source = 0;
  bool sequential = false;  // the detector keeps sequence state: its scenes stay whole
};

struct SceneWork {
  std::string scene, preset, truth_key;
  fs::path mesh;
  std::vector<io::FrameRecord> frames;  // empty in the merge (it reads the records)
  std::size_t count = 0;                // frames evaluated
  std::size_t first = 0;                // global index of its first frame
};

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
    detectors.push_back(detectorRegistry().create(e.detector, cfg));
    e.sequential = detectors.back()->keepsSequenceState();
  }
  return detectors;
}

// Who records what: frame i (global) is shard i mod N + 1's, and so is every stateless entry on it; a
// sequential entry's frames are the shard's of its scene (scene s mod N + 1).
struct Ownership {
  io::ShardSpec shard;
  bool frame(std::size_t i) const { return shard.owns(i); }
  bool entry(const Entry& e, std::size_t scene_index, std::size_t i) const {
    return e.sequential ? shard.owns(scene_index) : shard.owns(i);
  }
  std::size_t lines(const std::vector<Entry>& entries, std::size_t scene_index, std::size_t i) const {
    std::size_t n = frame(i) ? 1 : 0;
    for (const Entry& e : entries) n += entry(e, scene_index, i) ? 1 : 0;
    return n;
  }
};

json numJson(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double numOf(const json& j) { return j.is_number() ? j.get<double>() : kNaN; }

json configJson(const DetectorConfig& c) {
  json o = json::object();
  for (const auto& [k, v] : c.overrides) o[k] = v;
  json f = json::object();
  for (const auto& [k, v] : c.files) f[k] = v.empty() ? std::string() : fs::absolute(v).lexically_normal().string();
  return {{"preset", c.preset}, {"overrides", o}, {"files", f}};
}

// What makes two shards parts of one evaluation, and a resume the same run: every input of a record.
json evaluationJson(const EvalJob& job, const std::string& dataset_sha256, const std::vector<SceneWork>& scenes) {
  json configs = json::object();
  for (const std::string& m : job.methods) {
    const auto it = job.configs.find(m);
    configs[m] = configJson(it == job.configs.end() ? DetectorConfig() : it->second);
  }
  json sources = json::array();
  for (const io::FrameSource& s : job.sources) sources.push_back({s.depthName(), s.poseName()});
  json sj = json::array();
  for (const SceneWork& s : scenes) {
    sj.push_back({{"scene", s.scene}, {"frames", s.count}, {"truth_key", s.truth_key}, {"preset", s.preset}});
  }
  return {{"dataset", fs::absolute(job.dataset).lexically_normal().string()},
          {"dataset_sha256", dataset_sha256},
          {"methods", job.methods},
          {"configs", configs},
          {"sources", sources},
          {"truth", json(truthJson(job))},
          {"max_frames", job.max_frames},
          {"examples", job.examples},
          {"scenes", sj}};
}

// The keys of two objects whose values differ, comma-separated.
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

// The dataset as the records saw it: dataset.json and every evaluated scene's frame list.
std::string datasetSha256(const io::DatasetReader& reader, const std::vector<std::string>& scenes) {
  std::string text = readTextFile(reader.info().root / "dataset.json");
  for (const std::string& s : scenes) {
    const fs::path f = reader.sceneDir(s) / "frames.jsonl";
    text += io::sha256OfFile(f);
  }
  return io::sha256Hex(text.data(), text.size());
}

// ---------------------------------------------------------------- record lines

json candidatesJson(const std::vector<Candidate>& cands) {
  json a = json::array();
  for (const Candidate& c : cands) a.push_back({c.u, c.v, c.p_W.x(), c.p_W.y(), c.p_W.z(), c.score});
  return a;
}

std::vector<Candidate> candidatesOf(const json& a, const std::string& where) {
  std::vector<Candidate> out;
  if (!a.is_array()) throw IoError(where + ": candidates must be a list");
  for (const json& c : a) {
    if (!c.is_array() || c.size() != 6) throw IoError(where + ": a candidate must be [u, v, x, y, z, score]");
    Candidate k;
    k.u = c[0].get<int>();
    k.v = c[1].get<int>();
    k.p_W = Eigen::Vector3d(c[2].get<double>(), c[3].get<double>(), c[4].get<double>());
    k.score = c[5].get<double>();
    out.push_back(k);
  }
  return out;
}

json entryLine(std::size_t i, const FrameMetrics& f, const std::vector<Candidate>& cands) {
  json j = {{"i", i},
            {"scene", f.scene},
            {"frame", f.frame_id},
            {"entry", f.method},
            {"height_m", f.height_m},
            {"tilt_deg", f.tilt_deg},
            {"pan_deg", f.pan_deg},
            {"top1", numJson(f.top1)},
            {"top5", numJson(f.top5)},
            {"top10", numJson(f.top10)},
            {"top1_debris", numJson(f.top1_debris)},
            {"top1_safe_debris", numJson(f.top1_safe_debris)},
            {"top1_z_error_m", numJson(f.top1_z_error_m)},
            {"top1_distance_m", numJson(f.top1_distance_m)},
            {"ap", numJson(f.ap)},
            {"truth_share", numJson(f.truth_share)},
            {"ms", f.ms},
            {"candidates", candidatesJson(cands)}};
  json st = json::array();
  for (const auto& [name, ms] : f.stage_ms) st.push_back({name, ms});
  j["stages"] = st;
  if (f.has_map) j["histogram"] = {f.histogram.positive, f.histogram.negative};
  return j;
}

FrameMetrics metricsOf(const json& j, const std::string& where) {
  FrameMetrics f;
  try {
    f.scene = j.at("scene").get<std::string>();
    f.frame_id = j.at("frame").get<std::string>();
    f.method = j.at("entry").get<std::string>();
    f.height_m = j.at("height_m").get<double>();
    f.tilt_deg = j.at("tilt_deg").get<double>();
    f.pan_deg = j.at("pan_deg").get<double>();
    f.top1 = numOf(j.at("top1"));
    f.top5 = numOf(j.at("top5"));
    f.top10 = numOf(j.at("top10"));
    f.top1_debris = numOf(j.at("top1_debris"));
    f.top1_safe_debris = numOf(j.at("top1_safe_debris"));
    f.top1_z_error_m = numOf(j.at("top1_z_error_m"));
    f.top1_distance_m = numOf(j.at("top1_distance_m"));
    f.ap = numOf(j.at("ap"));
    f.truth_share = numOf(j.at("truth_share"));
    f.ms = j.at("ms").get<double>();
    for (const json& s : j.at("stages")) f.stage_ms.emplace_back(s.at(0).get<std::string>(), s.at(1).get<double>());
    if (j.contains("histogram")) {
      const json& h = j.at("histogram");
      if (!h.is_array() || h.size() != 2 || h[0].size() != ScoreHistogram::kBins || h[1].size() != ScoreHistogram::kBins) {
        throw IoError(where + ": histogram must be two lists of " + std::to_string(ScoreHistogram::kBins) + " counts");
      }
      for (int b = 0; b < ScoreHistogram::kBins; ++b) {
        f.histogram.positive[b] = h[0][b].get<std::uint64_t>();
        f.histogram.negative[b] = h[1][b].get<std::uint64_t>();
      }
      f.has_map = true;
    }
  } catch (const json::exception& e) {
    throw IoError(where + ": a malformed record (" + e.what() + ")");
  }
  return f;
}

// ---------------------------------------------------------------- stereo statistics on disk

template <class H>
json binsJson(const H& h) {
  json a = json::array();
  for (auto c : h.bins()) a.push_back(c);
  return a;
}

template <class H>
void addBinsOf(H& h, const json& a, const std::string& where) {
  typename H::Bins b{};
  if (!a.is_array() || a.size() != b.size()) throw IoError(where + ": a histogram of the wrong size");
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = a[i].get<std::uint64_t>();
  h.addBins(b);
}

template <std::size_t N>
void addCounts(std::array<std::uint64_t, N>& a, const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != N) throw IoError(where + ": a count list of the wrong size");
  for (std::size_t i = 0; i < N; ++i) a[i] += j[i].get<std::uint64_t>();
}

json statsJson(const sensor::StereoErrorStats& s) {
  json bins = json::array();
  for (const sensor::RangeBin& b : s.bins) {
    bins.push_back({{"lo_m", b.lo_m}, {"truth", b.truth}, {"measured", b.measured}, {"abs_dz", binsJson(b.abs_dz)}, {"dd", binsJson(b.dd)}});
  }
  json cdd = json::array(), tdd = json::array();
  for (const auto& h : s.class_dd) cdd.push_back(binsJson(h));
  for (const auto& h : s.texture_dd) tdd.push_back(binsJson(h));
  return {{"format", "autoland-eval-stereo"}, {"version", 1},
          {"frames", s.frames},
          {"range_bins", bins},
          {"class_truth", s.class_truth},
          {"class_measured", s.class_measured},
          {"class_dd", cdd},
          {"texture_truth", s.texture_truth},
          {"texture_measured", s.texture_measured},
          {"texture_off", s.texture_off},
          {"texture_judged", s.texture_judged},
          {"texture_dd", tdd},
          {"dd_all", binsJson(s.dd_all)}};
}

void addStatsOf(sensor::StereoErrorStats& s, const fs::path& path) {
  const std::string where = path.string();
  const json j = readJsonFile(path);
  checkFormat(j, where, "autoland-eval-stereo", 1);
  try {
    const json& bins = j.at("range_bins");
    if (bins.size() != s.bins.size()) throw IoError(where + ": range bins differ");
    for (std::size_t i = 0; i < s.bins.size(); ++i) {
      if (bins[i].at("lo_m").get<double>() != s.bins[i].lo_m) throw IoError(where + ": range bins differ");
      s.bins[i].truth += bins[i].at("truth").get<std::uint64_t>();
      s.bins[i].measured += bins[i].at("measured").get<std::uint64_t>();
      addBinsOf(s.bins[i].abs_dz, bins[i].at("abs_dz"), where);
      addBinsOf(s.bins[i].dd, bins[i].at("dd"), where);
    }
    addCounts(s.class_truth, j.at("class_truth"), where);
    addCounts(s.class_measured, j.at("class_measured"), where);
    addCounts(s.texture_truth, j.at("texture_truth"), where);
    addCounts(s.texture_measured, j.at("texture_measured"), where);
    addCounts(s.texture_off, j.at("texture_off"), where);
    addCounts(s.texture_judged, j.at("texture_judged"), where);
    if (j.at("class_dd").size() != s.class_dd.size() || j.at("texture_dd").size() != s.texture_dd.size()) {
      throw IoError(where + ": histogram lists of the wrong size");
    }
    for (std::size_t i = 0; i < s.class_dd.size(); ++i) addBinsOf(s.class_dd[i], j.at("class_dd")[i], where);
    for (std::size_t i = 0; i < s.texture_dd.size(); ++i) addBinsOf(s.texture_dd[i], j.at("texture_dd")[i], where);
    addBinsOf(s.dd_all, j.at("dd_all"), where);
    s.frames += j.at("frames").get<std::uint64_t>();
  } catch (const json::exception& e) {
    throw IoError(where + ": malformed stereo statistics (" + e.what() + ")");
  }
}

// ---------------------------------------------------------------- records file

// The frames whose records are complete. A torn last line is cut off (it was never flushed whole), and so
// is a last frame with fewer lines than the shard owes it (killed between lines of one append).
std::set<std::size_t> repairRecords(const fs::path& path, const std::function<std::size_t(std::size_t)>& expected) {
  std::set<std::size_t> done;
  if (!fs::exists(path)) return done;
  const std::string text = readTextFile(path);
  const std::size_t last_newline = text.rfind('\n');
  std::size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
  std::size_t start = 0, group_start = 0, group_lines = 0;
  long long group = -1;
  while (start < keep) {
    const std::size_t end = text.find('\n', start);
    const std::size_t line_start = start;
    json j;
    try {
      j = json::parse(text.begin() + static_cast<long>(start), text.begin() + static_cast<long>(end));
    } catch (const json::exception&) {
      throw IoError(path.string() + ": a line is not a record (--restart starts the shard over)");
    }
    start = end + 1;
    if (!j.contains("i") || !j.at("i").is_number_unsigned()) throw IoError(path.string() + ": a record without its frame index");
    const std::size_t i = j.at("i").get<std::size_t>();
    if (static_cast<long long>(i) != group) {
      if (group >= 0) {
        if (group_lines != expected(static_cast<std::size_t>(group))) {
          throw IoError(path.string() + ": frame " + std::to_string(group) + " has " + std::to_string(group_lines) +
                        " records, not the shard's " + std::to_string(expected(static_cast<std::size_t>(group))) +
                        " (--restart starts the shard over)");
        }
        done.insert(static_cast<std::size_t>(group));
      }
      if (static_cast<long long>(i) < group) throw IoError(path.string() + ": records out of order (--restart starts the shard over)");
      group = static_cast<long long>(i);
      group_start = line_start;
      group_lines = 0;
    }
    ++group_lines;
  }
  if (group >= 0) {
    if (group_lines == expected(static_cast<std::size_t>(group))) {
      done.insert(static_cast<std::size_t>(group));
    } else {
      keep = group_start;  // the last frame's lines were cut short: redo it
    }
  }
  if (keep != text.size()) fs::resize_file(path, keep);
  return done;
}

void writeBytes(const fs::path& path, const std::vector<unsigned char>& bytes) { writeFileAtomic(path, bytes.data(), bytes.size()); }

std::vector<unsigned char> readBytes(const fs::path& path) {
  const std::string t = readTextFile(path);
  return std::vector<unsigned char>(t.begin(), t.end());
}

fs::path exampleDir(const fs::path& shard_dir, const std::string& scene, const std::string& frame_id) {
  return shard_dir / "examples" / scene / frame_id;
}

json cameraJson(const PinholeCamera& c) {
  return {{"width", c.width}, {"height", c.height}, {"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy}};
}

PinholeCamera cameraOf(const json& j) {
  PinholeCamera c;
  c.width = j.at("width").get<int>();
  c.height = j.at("height").get<int>();
  c.fx = j.at("fx").get<double>();
  c.fy = j.at("fy").get<double>();
  c.cx = j.at("cx").get<double>();
  c.cy = j.at("cy").get<double>();
  return c;
}

// A run into a directory of an earlier one: its summaries go first, so that a run that fails half-way
// leaves no report that speaks for sites it did not write.
void removeSummaries(const fs::path& out) {
  ensureWritableDirectory(out);
  for (const char* f : {"report.html", "metrics.json", "metrics.csv", "frames.csv"}) {
    std::error_code ec;
    fs::remove(out / f, ec);
    if (ec) throw IoError((out / f).string() + ": cannot remove the earlier run's file (" + ec.message() + ")");
  }
}

fs::path truthCacheOf(const EvalJob& job) { return job.truth_cache.empty() ? job.out / "truth-cache" : job.truth_cache; }

}  // namespace

// ---------------------------------------------------------------- one shard

ShardSummary runEvalShard(const EvalJob& job, const EvalProgress& progress) {
  job.validate();
  const io::DatasetReader reader(job.dataset);
  const PinholeCamera& camera = reader.info().camera;

  // Everything that can be refused is checked before anything is written.
  for (const io::FrameSource& src : job.sources) reader.checkSource(src);
  std::vector<Entry> entries = makeEntries(job);
  std::vector<std::unique_ptr<Detector>> detectors = makeDetectors(job, entries);
  bool stereo_source = false;
  for (const io::FrameSource& src : job.sources) stereo_source |= src.depth == io::FrameSource::Depth::kStereo;
  const sensor::StereoRig rig{reader.info().sensor.baseline_m()};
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
  const json evaluation = evaluationJson(job, datasetSha256(reader, reader.info().scenes), scenes);

  ShardSummary summary;
  summary.dir = job.out / "shards" / job.shard.tag();
  const fs::path manifest_path = summary.dir / "shard.json";
  // shard.json is the authority on what the records are of: a restart removes it first, so that a run
  // killed while removing the rest leaves records without a description, and those are never trusted.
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
  } else if (fs::exists(summary.dir)) {
    std::error_code ec;
    fs::remove_all(summary.dir, ec);
    if (ec) throw IoError(summary.dir.string() + ": cannot remove the earlier records (" + ec.message() + ")");
  }
  if (job.shard.whole()) removeSummaries(job.out);  // the one-process run: its merge follows
  ensureWritableDirectory(summary.dir);
  const auto writeManifest = [&](bool complete) {
    ojson m;
    m["format"] = kShardFormat;
    m["version"] = kShardVersion;
    m["shard"] = {{"k", job.shard.k}, {"n", job.shard.n}};
    m["complete"] = complete;
    m["evaluation"] = evaluation;
    m["bootstrap"] = {{"resamples", job.resamples}, {"seed", job.seed}, {"level", job.level}};
    m["camera"] = cameraJson(camera);
    m["baseline_m"] = rig.baseline_m;
    m["truth_cache"] = fs::absolute(truthCacheOf(job)).lexically_normal().string();
    m["scenes_dir"] = job.scenes_dir.empty() ? std::string() : fs::absolute(job.scenes_dir).lexically_normal().string();
    writeFileAtomic(manifest_path, m.dump(1) + "\n");
  };
  writeManifest(false);

  const Ownership own{job.shard};
  const fs::path records = summary.dir / "records.jsonl";
  std::vector<std::size_t> scene_of(total);
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t f = 0; f < scenes[s].count; ++f) scene_of[scenes[s].first + f] = s;
  }
  const std::set<std::size_t> done = repairRecords(records, [&](std::size_t i) { return i < total ? own.lines(entries, scene_of[i], i) : 0; });

  std::vector<std::pair<std::string, std::vector<io::FrameRecord>>> scene_frames;
  for (const SceneWork& w : scenes) scene_frames.emplace_back(w.scene, w.frames);
  const auto examples = chooseExamples(scene_frames, job.examples);
  sensor::StereoErrorStats stats;
  const fs::path cache = truthCacheOf(job);

  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const SceneWork& w = scenes[s];
    bool work = false, sequential_work = false;
    for (std::size_t f = 0; f < w.count; ++f) {
      const std::size_t i = w.first + f;
      if (own.lines(entries, s, i) == 0) continue;
      ++summary.frames;
      if (done.count(i)) {
        ++summary.skipped;
        continue;
      }
      work = true;
      for (const Entry& e : entries) sequential_work |= e.sequential && own.entry(e, s, i);
    }
    // Frames recorded before a resume still give their share of the stereo statistics.
    bool stats_due = false;
    if (stereo_source) {
      for (std::size_t f = 0; f < w.count && !stats_due; ++f) stats_due = own.frame(w.first + f) && done.count(w.first + f);
    }
    if (!work && !stats_due) continue;
    LandabilityMap truth;
    if (work) {
      if (progress) progress("truth " + w.scene, 0, 1);
      CachedTruth ct = cachedLandability(w.mesh, job.truth, cache, w.truth_key);
      summary.truth_computed += ct.computed ? 1 : 0;
      truth = std::move(ct.map);
    }
    for (auto& d : detectors) d->reset();
    for (std::size_t f = 0; f < w.count; ++f) {
      const std::size_t i = w.first + f;
      const io::FrameRecord& rec = w.frames[f];
      const bool frame_owned = own.frame(i);
      const bool is_done = done.count(i) > 0;
      // A sequential detector replays the recorded frames before the first one it still owes.
      bool replay = false;
      if (is_done && sequential_work) {
        for (const Entry& e : entries) replay |= e.sequential && own.entry(e, s, i);
      }
      const bool stats_now = stereo_source && frame_owned;
      if (own.lines(entries, s, i) == 0 || (is_done && !replay && !stats_now)) continue;
      if (progress) progress("detect " + w.scene, static_cast<int>(f), static_cast<int>(w.count));
      // The truth is judged on exact depth in the true frame, whatever the detectors see.
      const DetectorFrame frame = reader.loadFrame(w.scene, rec);
      std::vector<DetectorFrame> seen(job.sources.size());
      cv::Mat stereo_depth;  // read once, whichever sources use it
      for (std::size_t si = 0; si < job.sources.size(); ++si) {
        const io::FrameSource& src = job.sources[si];
        seen[si] = frame;
        if (src.depth == io::FrameSource::Depth::kStereo) {
          if (stereo_depth.empty()) stereo_depth = reader.loadStereoDepth(w.scene, rec);
          seen[si].depth_m = stereo_depth;
        }
        seen[si].T_W_C = reader.pose(w.scene, rec, src);
      }
      if (stats_now) stats.add(frame.depth_m, stereo_depth, reader.loadSemantic(w.scene, rec), frame.rgb, rig, camera);
      if (is_done) {
        if (replay) {
          for (std::size_t d = 0; d < detectors.size(); ++d) {
            if (entries[d].sequential && own.entry(entries[d], s, i)) detectors[d]->process(seen[entries[d].source]);
          }
        }
        continue;
      }
      cv::Mat judged;
      const cv::Mat mask = frameMask(truth, frame.depth_m, camera, rec.T_W_C, job.surface_tolerance_m, &judged);
      const int judged_px = cv::countNonZero(judged);
      const bool is_example = examples.count({w.scene, rec.frame_id}) > 0;
      const fs::path ex_dir = exampleDir(summary.dir, w.scene, rec.frame_id);
      if (is_example) ensureWritableDirectory(ex_dir);
      std::vector<std::string> lines;
      if (frame_owned) {
        json fl = {{"i", i}, {"scene", w.scene}, {"frame", rec.frame_id}, {"frame_line", true}};
        if (is_example) {
          const cv::Mat base = baseBgr(frame.rgb, frame.depth_m);
          io::writePng(ex_dir / "base.png", base);
          writeBytes(ex_dir / "truth.jpg", encodeJpeg(truthOverlay(base, mask, judged)));
          json pose = json::array();
          const Eigen::Matrix4d T = rec.T_W_C.matrix();
          for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c) pose.push_back(T(r, c));
          }
          fl["example"] = {{"height_m", rec.height_m}, {"tilt_deg", rec.tilt_deg}, {"T_W_C", pose}};
        }
        lines.push_back(fl.dump());
      }
      for (std::size_t d = 0; d < detectors.size(); ++d) {
        if (!own.entry(entries[d], s, i)) continue;
        const auto t0 = std::chrono::steady_clock::now();
        const DetectorFrame& input = seen[entries[d].source];
        DetectorOutput out = detectors[d]->process(input);
        const auto t1 = std::chrono::steady_clock::now();
        FrameMetrics fm;
        fm.condition = conditionLabel(job.sources[entries[d].source]);
        fm.scene = w.scene;
        fm.preset = w.preset;
        fm.frame_id = rec.frame_id;
        fm.method = entries[d].label;
        fm.height_m = rec.height_m;
        fm.tilt_deg = rec.tilt_deg;
        fm.pan_deg = rec.pan_deg;
        fm.ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
        fm.stage_ms = out.stage_ms;
        fm.candidates = static_cast<int>(out.candidates.size());
        fm.truth_share = judged_px > 0 ? static_cast<double>(cv::countNonZero(mask)) / judged_px : kNaN;
        std::vector<SiteTruth> judged_sites;
        const double tol = surfaceTolerance(job, entries[d].source);
        for (const Candidate& c : out.candidates) judged_sites.push_back(judgeSite(truth, c.p_W, tol));
        const std::vector<bool> safe = safeFlags(judged_sites);
        fm.top1 = topKRate(safe, 1);
        fm.top5 = topKRate(safe, 5);
        fm.top10 = topKRate(safe, 10);
        if (!judged_sites.empty()) {
          fm.top1_debris = judged_sites[0].debris ? 1.0 : 0.0;
          fm.top1_safe_debris = judged_sites[0].debris && judged_sites[0].safe ? 1.0 : 0.0;
          fm.top1_z_error_m = std::fabs(judged_sites[0].z_error_m);
          fm.top1_distance_m = (out.candidates.front().p_W - rec.T_W_C.translation()).norm();
        }
        if (out.decision_map >= 0 && out.decision_map < static_cast<int>(out.maps.size())) {
          fm.has_map = true;
          fm.histogram.add(out.maps[out.decision_map].map, mask, judged);
          fm.ap = averagePrecision(fm.histogram);
        }
        json line = entryLine(i, fm, out.candidates);
        if (f + 1 == w.count) {
          // The parameters as they stand after the sequence (a detector may report state), for sites.json.
          json p = json::array();
          for (const auto& [name, v] : detectors[d]->params()) p.push_back({name, numJson(v)});
          line["params"] = p;
        }
        if (is_example) {
          const cv::Mat valid = out.valid.empty() ? cv::Mat(input.depth_m > 0) : out.valid;
          json names = json::array();
          for (std::size_t k = 0; k < out.maps.size(); ++k) {
            writeBytes(ex_dir / ("entry" + std::to_string(d) + "-map" + std::to_string(k) + ".jpg"),
                       encodeJpeg(io::colourizeMap(out.maps[k].map, valid)));
            names.push_back(out.maps[k].name);
          }
          line["maps"] = names;
        }
        lines.push_back(line.dump());
      }
      std::string group;
      for (const std::string& l : lines) group += (group.empty() ? "" : "\n") + l;
      appendLineDurable(records, group);  // the frame counts once all of its lines are on disk
      summary.records += lines.size();
    }
  }
  if (stereo_source) writeFileAtomic(summary.dir / "stereo.json", statsJson(stats).dump() + "\n");
  writeManifest(true);
  return summary;
}

// ---------------------------------------------------------------- the merge
namespace {

struct ShardInput {
  fs::path dir;
  json manifest;
  int k = 0, n = 0;
  std::ifstream in;
  json head;  // the next record, null at the end
  std::size_t line = 0;

  std::string tag() const { return dir.filename().string(); }
  void next() {
    std::string text;
    head = nullptr;
    while (std::getline(in, text)) {
      ++line;
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      const std::string where = (dir / "records.jsonl").string() + " line " + std::to_string(line);
      try {
        head = json::parse(text);
      } catch (const json::exception&) {
        throw IoError(where + ": not a record (a torn line? resume the shard)");
      }
      if (!head.contains("i") || !head.at("i").is_number_unsigned()) throw IoError(where + ": a record without its frame index");
      return;
    }
  }
  std::size_t index() const { return head.at("i").get<std::size_t>(); }
};

EvalJob jobOf(const json& m, const fs::path& out, const std::string& where) {
  EvalJob job;
  try {
    const json& e = m.at("evaluation");
    job.dataset = e.at("dataset").get<std::string>();
    job.out = out;
    const std::string sd = m.at("scenes_dir").get<std::string>();
    job.scenes_dir = sd;
    job.methods = e.at("methods").get<std::vector<std::string>>();
    for (auto it = e.at("configs").begin(); it != e.at("configs").end(); ++it) {
      DetectorConfig c;
      c.preset = it->at("preset").get<std::string>();
      c.overrides = it->at("overrides").get<std::map<std::string, double>>();
      c.files = it->at("files").get<std::map<std::string, std::string>>();
      job.configs[it.key()] = c;
    }
    job.sources.clear();
    for (const json& s : e.at("sources")) job.sources.push_back(io::FrameSource::parse(s.at(0).get<std::string>(), s.at(1).get<std::string>()));
    json t = e.at("truth");
    job.surface_tolerance_m = t.at("surface_tolerance_m").get<double>();
    t.erase("surface_tolerance_m");
    for (const auto& f : TruthParams::table()) {
      if (!t.contains(f.name)) throw IoError(where + ": the truth parameters lack " + f.name);
    }
    paramsFromJson(job.truth, TruthParams::table(), t, where);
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

}  // namespace

EvalResult mergeEval(const fs::path& out, const MergeOptions& options, const EvalProgress& progress) {
  std::vector<fs::path> dirs = options.shards;
  if (dirs.empty()) {
    const fs::path root = out / "shards";
    if (!fs::is_directory(root)) throw IoError(root.string() + ": no shards to merge (run autoland eval --shard K/N --out " + out.string() + ")");
    for (const auto& d : fs::directory_iterator(root)) {
      if (d.is_directory() && d.path().filename().string().rfind("shard-", 0) == 0) dirs.push_back(d.path());
    }
    std::sort(dirs.begin(), dirs.end());
    if (dirs.empty()) throw IoError(root.string() + ": no shards to merge");
  }
  std::vector<std::unique_ptr<ShardInput>> shards;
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
  for (const auto& s : shards) {
    const std::string where = (s->dir / "shard.json").string();
    for (const char* key : {"evaluation", "bootstrap", "camera", "baseline_m", "truth_cache", "scenes_dir"}) {
      const json& a = jsonKey(first.manifest, key, (first.dir / "shard.json").string());
      const json& b = jsonKey(s->manifest, key, where);
      if (a == b) continue;
      const std::string what = a.is_object() && b.is_object() ? std::string(key) + " (" + differingKeys(a, b) + ")" : std::string(key);
      throw IoError("shards of different evaluations: " + s->tag() + " and " + first.tag() + " differ in " + what);
    }
    if (!s->manifest.value("complete", false)) {
      throw IoError(where + ": shard " + std::to_string(s->k) + " of " + std::to_string(n) + " is not complete (run it again to resume)");
    }
  }
  const EvalJob job = jobOf(first.manifest, out, (first.dir / "shard.json").string());
  job.validate();
  std::vector<Entry> entries = makeEntries(job);
  std::vector<std::unique_ptr<Detector>> detectors = makeDetectors(job, entries);
  std::map<std::string, std::size_t> entry_index;
  for (std::size_t d = 0; d < entries.size(); ++d) entry_index[entries[d].label] = d;

  EvalResult result;
  for (const Entry& e : entries) result.methods.push_back(e.label);
  result.camera = cameraOf(first.manifest.at("camera"));
  result.rig.baseline_m = first.manifest.at("baseline_m").get<double>();
  for (const io::FrameSource& src : job.sources) result.has_stereo_error |= src.depth == io::FrameSource::Depth::kStereo;
  std::vector<SceneWork> scenes;
  std::size_t total = 0;
  for (const json& sj : first.manifest.at("evaluation").at("scenes")) {
    SceneWork w;
    w.scene = sj.at("scene").get<std::string>();
    w.preset = sj.at("preset").get<std::string>();
    w.truth_key = sj.at("truth_key").get<std::string>();
    w.count = sj.at("frames").get<std::size_t>();
    w.first = total;
    total += w.count;
    result.scenes.push_back(w.scene);
    result.scene_presets[w.scene] = w.preset;
    scenes.push_back(std::move(w));
  }
  if (result.has_stereo_error) {
    for (const auto& s : shards) addStatsOf(result.stereo_error, s->dir / "stereo.json");
  }
  removeSummaries(out);
  result.frames.reserve(total * entries.size());  // one row per frame and entry, held for the bootstrap
  for (auto& s : shards) {
    s->in.open(s->dir / "records.jsonl");
    if (!s->in) throw IoError((s->dir / "records.jsonl").string() + ": cannot read the shard's records");
    s->next();
  }
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const SceneWork& w = scenes[si];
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
      // Every line of frame i, from whichever shard holds it.
      json frame_line;
      std::vector<json> lines(entries.size());
      std::vector<const ShardInput*> from(entries.size(), nullptr);
      const ShardInput* frame_from = nullptr;
      std::string frame_id;
      for (auto& s : shards) {
        while (!s->head.is_null() && s->index() <= i) {
          const std::string where = (s->dir / "records.jsonl").string() + " line " + std::to_string(s->line);
          if (s->index() < i) throw IoError(where + ": a record out of order or repeated (frame index " + std::to_string(s->index()) + ")");
          const std::string scene = s->head.value("scene", std::string()), id = s->head.value("frame", std::string());
          if (scene != w.scene) throw IoError(where + ": frame index " + std::to_string(i) + " is of scene '" + scene + "', not '" + w.scene + "'");
          if (frame_id.empty()) frame_id = id;
          if (id != frame_id) throw IoError(where + ": frame index " + std::to_string(i) + " is frame " + id + " there and " + frame_id + " elsewhere");
          if (s->head.contains("frame_line")) {
            if (frame_from) throw IoError("frame " + id + " of scene " + w.scene + " is recorded in two shards: " + frame_from->tag() + " and " + s->tag());
            frame_from = s.get();
            frame_line = std::move(s->head);
          } else {
            const std::string label = s->head.value("entry", std::string());
            const auto it = entry_index.find(label);
            if (it == entry_index.end()) throw IoError(where + ": a record of '" + label + "', which the evaluation does not list");
            if (from[it->second]) {
              throw IoError("the record of " + label + " on frame " + id + " of scene " + w.scene + " is in two shards: " + from[it->second]->tag() +
                            " and " + s->tag());
            }
            from[it->second] = s.get();
            lines[it->second] = std::move(s->head);
          }
          s->next();
        }
      }
      const std::string what = "frame index " + std::to_string(i) + " (scene " + w.scene + (frame_id.empty() ? "" : ", frame " + frame_id) + ")";
      if (!frame_from) throw IoError("no shard recorded " + what + " (a shard that is not the evaluation's?)");
      for (std::size_t d = 0; d < entries.size(); ++d) {
        if (!from[d]) throw IoError("no shard recorded " + entries[d].label + " on " + what);
      }
      const bool is_example = frame_line.contains("example");
      ExampleFrame example;
      cv::Mat marked;
      if (is_example) {
        const fs::path dir = exampleDir(frame_from->dir, w.scene, frame_id);
        example.scene = w.scene;
        example.frame_id = frame_id;
        example.height_m = frame_line.at("example").at("height_m").get<double>();
        example.tilt_deg = frame_line.at("example").at("tilt_deg").get<double>();
        example.truth = readBytes(dir / "truth.jpg");
        marked = cv::imread((dir / "base.png").string(), cv::IMREAD_COLOR);
        if (marked.empty()) throw IoError((dir / "base.png").string() + ": missing or not a picture");
      }
      for (std::size_t d = 0; d < entries.size(); ++d) {
        const std::string where = (from[d]->dir / "records.jsonl").string();
        FrameMetrics fm = metricsOf(lines[d], where);
        fm.condition = conditionLabel(job.sources[entries[d].source]);
        fm.preset = w.preset;
        std::vector<Candidate> cands = candidatesOf(lines[d].at("candidates"), where);
        fm.candidates = static_cast<int>(cands.size());
        if (lines[d].contains("params")) {
          ParamList p;
          for (const json& kv : lines[d].at("params")) p.emplace_back(kv.at(0).get<std::string>(), numOf(kv.at(1)));
          sequences[d].setReportedParams(std::move(p));
        }
        if (is_example) {
          if (!cands.empty()) {
            const json& tj = frame_line.at("example").at("T_W_C");
            Eigen::Matrix4d T;
            for (int r = 0; r < 4; ++r) {
              for (int c = 0; c < 4; ++c) T(r, c) = tj.at(static_cast<std::size_t>(r * 4 + c)).get<double>();
            }
            Eigen::Isometry3d T_W_C;
            T_W_C.matrix() = T;
            markSite(marked, cands.front(), T_W_C, result.camera, detectors[d]->uavRadius(), fm.method);
          }
          const fs::path dir = exampleDir(from[d]->dir, w.scene, frame_id);
          const json& names = lines[d].at("maps");
          for (std::size_t k = 0; k < names.size(); ++k) {
            example.maps.push_back({fm.method + " " + names[k].get<std::string>(),
                                    readBytes(dir / ("entry" + std::to_string(d) + "-map" + std::to_string(k) + ".jpg"))});
          }
        }
        sequences[d].add(frame_id, std::move(cands));
        result.frames.push_back(std::move(fm));
      }
      if (is_example) {
        example.marked = encodeJpeg(marked, 480);
        result.examples.push_back(std::move(example));
      }
    }
    for (std::size_t d = 0; d < detectors.size(); ++d) {
      SequenceMetrics q;
      q.scene = w.scene;
      q.method = entries[d].label;
      const io::SitesDocument& doc = sequences[d].finish();
      std::vector<SiteTruth> judged_clusters;
      const double tol = surfaceTolerance(job, entries[d].source);
      for (const Cluster& c : doc.clusters) judged_clusters.push_back(judgeSite(truth, c.p_W, tol));
      const std::vector<bool> safe = safeFlags(judged_clusters);
      q.clusters = static_cast<int>(doc.clusters.size());
      q.top1 = topKRate(safe, 1);
      q.top5 = topKRate(safe, 5);
      q.top10 = topKRate(safe, 10);
      if (!judged_clusters.empty()) q.top1_debris = judged_clusters[0].debris ? 1.0 : 0.0;
      q.sites_json = out / "sites" / q.method / w.scene / "sites.json";
      ensureWritableDirectory(q.sites_json.parent_path());
      writeFileAtomic(q.sites_json, io::sitesToJson(doc));
      result.sequences.push_back(std::move(q));
    }
  }
  for (const auto& s : shards) {
    if (!s->head.is_null()) {
      throw IoError((s->dir / "records.jsonl").string() + " line " + std::to_string(s->line) + ": a record beyond the evaluation's " +
                    std::to_string(total) + " frames");
    }
  }
  result.summaries = summarize(result.methods, result.frames, result.sequences, job.resamples, job.seed, job.level);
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
  if (progress) progress("writing metrics and report", 0, 1);
  writeMetrics(result, job, out);
  result.report = out / "report.html";
  writeReport(result, job, result.report);
  return result;
}

EvalResult runEval(const EvalJob& job, const EvalProgress& progress) {
  if (!job.shard.whole()) throw std::invalid_argument("shard: runEval is the one-process evaluation (runEvalShard runs a shard)");
  const ShardSummary s = runEvalShard(job, progress);
  MergeOptions m;
  m.shards = {s.dir};
  return mergeEval(job.out, m, progress);
}

}  // namespace autoland::eval
