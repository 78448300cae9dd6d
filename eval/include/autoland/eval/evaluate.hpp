// `autoland eval`: what an evaluation is (EvalJob) and what it gives (EvalResult: per-frame and
// per-sequence metrics, per-method summaries, example frames), the summaries from the metrics, the
// metrics files and their reader, and the methods' colours. The evaluation runs as shards
// (runEvalShard, shard.hpp) merged into the result and its files (mergeEval and the one-process runEval,
// merge.hpp); report.html is writeReport's (report.hpp).
#pragma once

#include <autoland/core/detector.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/shard.hpp>
#include <autoland/sensor/stereo_error.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace autoland::eval {

struct EvalJob {
  std::filesystem::path dataset;
  std::filesystem::path out;
  // Where the scenes' meshes are: <scenes_dir>/<scene_id>/scene.ply. Empty: <dataset>/<scene_id>/scene.ply
  // (autoland render keeps a copy there).
  std::filesystem::path scenes_dir;
  // Entries: a registered method, or METHOD:PRESET (the same method under one of its presets, evaluated
  // beside it: "mittal,mittal:real"). Every entry runs under every source below; its results are labelled
  // ENTRY, or ENTRY@CONDITION off the truth ("mittal@stereo", "mittal:real@stereo+est").
  std::vector<std::string> methods;
  std::map<std::string, DetectorConfig> configs;  // per entry; an entry not listed gets its default
  // What the detectors see (--depth truth,stereo --pose truth,estimated): each combination in turn. Sites
  // are judged against the exact mesh, in the true frame, where their coordinates put them.
  std::vector<io::FrameSource> sources = {io::FrameSource{}};
  TruthParams truth;
  double surface_tolerance_m = 0.10;  // a site off the top surface by more than this is not safe
  int max_frames = 0;                 // per scene, 0 = all
  int resamples = 1000;               // bootstrap resamples
  std::uint64_t seed = 1;             // bootstrap seed
  double level = 0.95;                // interval level
  int examples = 3;                   // example frames in the report
  // --shard K/N: this process evaluates its part of the frames (runEvalShard) and `eval merge` joins the
  // shards. Frame i (in scene order, then file order) is shard i mod N + 1's; a detector that keeps
  // sequence state (Detector::keepsSequenceState) sees whole scenes, scene s going to shard s mod N + 1.
  io::ShardSpec shard;
  bool restart = false;               // discard the shard's earlier records and start it over
  std::filesystem::path truth_cache;  // ground-truth cache (cachedLandability); empty: <out>/truth-cache
  void validate() const;              // throws std::invalid_argument naming the member
};

// The registered method of an entry or a result label: "mittal:real@stereo" -> "mittal".
std::string entryMethod(const std::string& label);

// The condition label of a source: "" for truth depth and pose, else "stereo", "est", "stereo+est".
std::string conditionLabel(const io::FrameSource& source);

// One method on one frame.
struct FrameMetrics {
  std::string scene, preset, frame_id, method;
  std::string condition;                          // conditionLabel of its source
  double top1_distance_m = kNaN;                  // from the UAV (its true camera centre) to the best candidate
  double height_m = 0, tilt_deg = 0, pan_deg = 0;
  int candidates = 0;
  double top1 = kNaN, top5 = kNaN, top10 = kNaN;  // safe rates of the best-first candidates
  double top1_debris = kNaN;                      // 1 when the best candidate lies on Rocks or Houses
  double top1_safe_debris = kNaN;                 // 1 when it is safe and on Rocks or Houses
  double top1_z_error_m = kNaN;                   // |z error| of the best candidate
  double ap = kNaN;                               // of this frame's decision map (NaN: none or no positives)
  double truth_share = kNaN;                      // share of valid pixels that are landable in truth
  double ms = 0;                                  // process() wall time
  std::vector<std::pair<std::string, double>> stage_ms;
  bool has_map = false;
  ScoreHistogram histogram;
};

// One method on one scene's sequence (clusters of the global site list).
struct SequenceMetrics {
  std::string scene, method;
  int clusters = 0;
  double top1 = kNaN, top5 = kNaN, top10 = kNaN;
  double top1_debris = kNaN;
  std::filesystem::path sites_json;
};

// A terrain map's sites in one state, judged (docs/eval.md, "Site states"): over each scene every site an entry listed
// or refused counts once, under its latest state, in the height group of the frame that gave it ("all" besides).
// How a site counts once over a scene, under its latest state (eval's merge and `autoland eval states` alike): its
// place on the terrain map's world-fixed lattice, x and y to the centimetre, and the height group of the frame that
// gave it ("h15").
std::pair<long, long> siteLatticeKey(const Eigen::Vector3d& p_W);
std::string heightGroup(double height_m);

struct StateCount {
  std::string method;  // the entry's label
  std::string group;   // "all" or "h<height>"
  std::string state;   // siteStateName
  int n = 0, safe = 0;
};

struct MethodSummary {
  std::string method;             // the label: ENTRY or ENTRY@CONDITION
  std::string detector, preset;   // the registered method and its preset ("" = its defaults)
  std::string depth = "truth", pose = "truth";
  double distance_mean_m = kNaN;  // mean distance from the UAV to the best candidate, over frames with one
  int frames = 0;
  int frames_without_sites = 0;                // frames where the method proposed nothing (left out of the rates)
  Interval top1, top5, top10;                  // over frames
  Interval seq_top1, seq_top5, seq_top10;      // over sequences
  int sequences_without_sites = 0;             // sequences without a cluster (left out of the rates)
  Interval debris, safe_debris;                // mission relevance of top-1 candidates
  Interval seq_debris;                         // of top-1 clusters
  Interval ap;                                 // decision map, resampled over frames
  std::vector<PrPoint> pr;
  // The decision map's operating point at the method's own threshold (Detector::minSafeScore): precision
  // and recall of calling pixels at or above it landable.
  double threshold = 0.5, precision_at_threshold = kNaN, recall_at_threshold = kNaN;
  double z_error_median_m = kNaN, z_error_p95_m = kNaN;
  double ms_median = kNaN, ms_p95 = kNaN;
  std::vector<std::pair<std::string, std::pair<double, double>>> stages;  // name -> (median, p95) ms
  std::map<double, Interval> by_tilt, by_height;  // top-1 over frames
  std::map<std::string, Interval> by_preset;
  std::map<std::string, Interval> debris_by_preset;  // top-1 on debris per scene preset
};

// An example frame for the report: PNG bytes of each picture.
struct ExampleFrame {
  std::string scene, frame_id;
  double height_m = 0, tilt_deg = 0;
  std::vector<unsigned char> marked;                           // each method's best site marked
  std::vector<unsigned char> truth;                            // ground-truth landable mask over the image
  std::vector<std::pair<std::string, std::vector<unsigned char>>> maps;  // "method map" -> picture
};

struct EvalResult {
  std::vector<std::string> methods;
  std::vector<std::string> scenes;
  std::map<std::string, std::string> scene_presets;
  std::vector<FrameMetrics> frames;
  std::vector<SequenceMetrics> sequences;
  std::vector<StateCount> states;  // only entries whose sites carry a state (a terrain map's)
  std::vector<MethodSummary> summaries;
  std::vector<ExampleFrame> examples;
  std::filesystem::path report;
  // Stereo depth against exact depth over the evaluated frames, when a source reads stereo depth.
  bool has_stereo_error = false;
  sensor::StereoErrorStats stereo_error;
  sensor::StereoRig rig;
  PinholeCamera camera;
};

// Progress: stage text, done, total.
using EvalProgress = std::function<void(const std::string&, int, int)>;

// Summaries from per-frame and per-sequence metrics (what runEval does after the detection pass).
std::vector<MethodSummary> summarize(const std::vector<std::string>& methods, const std::vector<FrameMetrics>& frames,
                                     const std::vector<SequenceMetrics>& sequences, int resamples, std::uint64_t seed,
                                     double level);

// The metrics files of a result in `dir`: metrics.json (format "autoland-eval", version 1), metrics.csv (one
// row per metric and breakdown group) and frames.csv (one row per frame and entry). report.html is
// writeReport's (report.hpp).
void writeMetrics(const EvalResult& result, const EvalJob& job, const std::filesystem::path& dir);

// metrics.json read back (format "autoland-eval", version checked): each method's summary (its intervals,
// operating point, z errors and run time; the per-group breakdowns and the curve stay in the file).
// IoError naming the file on a foreign, newer or malformed file.
struct EvalMetrics {
  std::vector<std::string> methods;
  std::vector<MethodSummary> summaries;  // in the order of methods
};
EvalMetrics readMetrics(const std::filesystem::path& path);

// A method's colour from its registry entry (the paper's: cyan ours, red Park, green Forster, yellow
// Hinzmann; grey for a name the registry does not know): RGB for marks on pictures, and a darker
// "#rrggbb" of the same hue for lines and bars on a white page.
cv::Scalar methodColour(const std::string& method);
std::string methodColourHex(const std::string& method);

}  // namespace autoland::eval
