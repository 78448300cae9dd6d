// runEval end to end on a small rendered scene whose answer is known (a flat roof on flat ground: every
// method's best site should be safe), its bookkeeping against its own per-frame rows, and refusals.
#include <autoland/datasets/render_job.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/eval/merge.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/base/files.hpp>
#include <autoland/scenes/scene.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include <unistd.h>

namespace autoland::eval {
namespace {

namespace fs = std::filesystem;

// Each test renders its own copy: ctest runs the tests of this file as separate processes, in parallel.
fs::path renderFlatRoof(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("autoland_evaluate_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  scenes::writeScene(scenes::generateScene(scenes::SceneParams::forPreset("test-flat")), dir / "scenes" / "flat");
  datasets::RenderJob rj;
  rj.scene_dir = dir / "scenes" / "flat";
  rj.out = dir / "data";
  rj.positions = 1;
  datasets::runRenderJob(rj);
  return dir;
}


TEST(Evaluate, FlatRoofSceneEndToEnd) {
  const fs::path dir = renderFlatRoof("end_to_end");
  EvalJob job;
  job.dataset = dir / "data";
  job.out = dir / "out";
  job.methods = {"mittal", "park", "forster"};
  job.resamples = 100;
  fs::remove_all(job.out);
  const EvalResult r = runEval(job);
  ASSERT_EQ(r.summaries.size(), 3u);
  ASSERT_EQ(r.frames.size(), 3u * 8u);  // the quick sweep at one position: 8 views
  for (const MethodSummary& s : r.summaries) {
    EXPECT_EQ(s.frames, 8) << s.method;
    EXPECT_DOUBLE_EQ(s.top1.value, 1.0) << s.method << ": a best site off the flat roof or ground";
    // The summary is the mean of the method's per-frame rows.
    double sum = 0;
    int n = 0;
    for (const FrameMetrics& f : r.frames) {
      if (f.method == s.method && std::isfinite(f.top5)) {
        sum += f.top5;
        ++n;
      }
    }
    EXPECT_NEAR(s.top5.value, sum / n, 1e-12) << s.method;
    EXPECT_LE(s.top5.lo, s.top5.value);
    EXPECT_GE(s.top5.hi, s.top5.value);
    EXPECT_LT(s.z_error_p95_m, 0.10) << s.method;
    EXPECT_EQ(s.by_tilt.size(), 2u);
    EXPECT_EQ(s.by_height.size(), 2u);
  }
  EXPECT_EQ(r.summaries[0].stages.size(), 7u);  // mittal's stages
  EXPECT_GT(r.summaries[0].ap.value, 0.5);
  // The operating point at mittal's threshold is the curve's last point at or above it.
  const MethodSummary& mittal = r.summaries[0];
  EXPECT_DOUBLE_EQ(mittal.threshold, 0.72);
  const PrPoint* at = nullptr;
  for (const PrPoint& p : mittal.pr) {
    if (p.threshold + 1e-9 >= 0.72) at = &p;
  }
  ASSERT_NE(at, nullptr);
  EXPECT_DOUBLE_EQ(mittal.precision_at_threshold, at->precision);
  EXPECT_DOUBLE_EQ(mittal.recall_at_threshold, at->recall);
  EXPECT_GT(mittal.recall_at_threshold, 0.0);
  EXPECT_LT(mittal.recall_at_threshold, 1.0);
  EXPECT_EQ(mittal.sequences_without_sites, 0);
  EXPECT_TRUE(std::isnan(r.summaries[2].ap.value));  // forster has no image map
  ASSERT_EQ(r.sequences.size(), 3u);
  for (const SequenceMetrics& q : r.sequences) {
    EXPECT_GT(q.clusters, 0) << q.method;
    EXPECT_TRUE(fs::exists(q.sites_json));
  }
  ASSERT_FALSE(r.examples.empty());
  EXPECT_FALSE(r.examples[0].marked.empty());
  EXPECT_FALSE(r.examples[0].truth.empty());
  EXPECT_EQ(r.examples[0].maps.size(), 5u + 1u);  // mittal's five maps, park's decision map
  std::ifstream csv(job.out / "frames.csv");
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(csv), std::istreambuf_iterator<char>(), '\n'), 1 + 24);
  std::ifstream html(job.out / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  for (const char* id : {"fig-safe-rate", "fig-pr", "fig-safe-vs-tilt", "fig-safe-vs-height", "fig-runtime"}) {
    EXPECT_NE(page.find(id), std::string::npos) << id;
  }
  // metrics.json reads back to the same summaries (NaN where the run had none).
  const EvalMetrics back = readMetrics(job.out / "metrics.json");
  ASSERT_EQ(back.methods, r.methods);
  const auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(a)); };
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    const MethodSummary &a = r.summaries[i], &b = back.summaries[i];
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.frames_without_sites, b.frames_without_sites);
    for (const auto& [x, y] : {std::pair{a.top1, b.top1}, {a.top5, b.top5}, {a.seq_top1, b.seq_top1}, {a.ap, b.ap}, {a.debris, b.debris}}) {
      EXPECT_TRUE(same(x.value, y.value) && same(x.lo, y.lo) && same(x.hi, y.hi)) << a.method;
      EXPECT_EQ(x.n, y.n);
    }
    EXPECT_EQ(a.threshold, b.threshold);
    EXPECT_TRUE(same(a.ms_median, b.ms_median));
  }
  {
    std::string text = readTextFile(job.out / "metrics.json");
    text.replace(text.find("\"version\": 1"), 12, "\"version\": 2");
    writeFileAtomic(job.out / "newer.json", text);
    EXPECT_THROW(readMetrics(job.out / "newer.json"), IoError);
    EXPECT_THROW(readMetrics(job.out / "truth" / "flat" / "truth.json"), IoError);  // a foreign format
  }
  // A second run of another evaluation into the same directory is refused, naming what differs; with
  // restart it replaces the first's files.
  job.methods = {"mittal"};
  job.examples = 0;
  try {
    runEval(job);
    ADD_FAILURE() << "records of another evaluation were taken for this one's";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("differs in"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("methods"), std::string::npos) << e.what();
  }
  job.restart = true;
  const EvalResult again = runEval(job);
  EXPECT_EQ(again.frames.size(), 8u);
  std::ifstream csv2(job.out / "frames.csv");
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(csv2), std::istreambuf_iterator<char>(), '\n'), 1 + 8);
  fs::remove_all(dir);
}

// Every frame's pose estimate set to the truth moved by `drift` (what a drifted state estimator reports).
void setDrift(const fs::path& dataset, const Eigen::Vector3d& drift) {
  const fs::path manifest = dataset / "flat" / "frames.jsonl";
  std::ifstream in(manifest);
  std::string line, out;
  while (std::getline(in, line)) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
    nlohmann::ordered_json T = j["T_W_C"];
    for (int r = 0; r < 3; ++r) T[r * 4 + 3] = T[r * 4 + 3].get<double>() + drift[r];
    j["T_W_C_est"] = T;
    out += j.dump() + "\n";
  }
  in.close();
  writeFileAtomic(manifest, out);
}

TEST(Evaluate, DriftedPoseMovesTheSitesAndIsJudgedWhereTheyReallyAre) {
  const fs::path dir = renderFlatRoof("drift");
  EvalJob job;
  job.dataset = dir / "data";
  job.methods = {"mittal"};
  job.resamples = 50;
  job.examples = 0;
  job.out = dir / "truth";
  const EvalResult truth = runEval(job);
  ASSERT_DOUBLE_EQ(truth.summaries[0].seq_top1.value, 1.0);
  const io::SitesFile t = io::readSitesFile(truth.sequences[0].sites_json);
  ASSERT_FALSE(t.clusters.empty());
  // A drift that puts the best cluster on the roof's edge (x = 5 m of the 10 m roof at the origin), where
  // a UAV would land half off the roof.
  const Eigen::Vector3d best = t.clusters[0].p_W;
  const Eigen::Vector3d drift(5.0 - best.x(), 0.0 - best.y(), 0.0);
  setDrift(job.dataset, drift);
  job.sources = {io::FrameSource{}, io::FrameSource::parse("truth", "estimated")};
  job.out = dir / "both";
  const EvalResult r = runEval(job);
  ASSERT_EQ(r.summaries.size(), 2u);
  EXPECT_EQ(r.summaries[1].method, "mittal@est");
  EXPECT_EQ(r.summaries[1].pose, "estimated");
  EXPECT_DOUBLE_EQ(r.summaries[0].seq_top1.value, 1.0) << "truth is unchanged";
  const io::SitesFile e = io::readSitesFile(r.sequences[1].sites_json);
  ASSERT_EQ(e.clusters.size(), t.clusters.size());
  for (std::size_t i = 0; i < e.clusters.size(); ++i) {
    EXPECT_LT((e.clusters[i].p_W - (t.clusters[i].p_W + drift)).norm(), 1e-6) << "cluster " << i << " moved by the drift";
  }
  // Judged against the exact mesh where its coordinates put it: on the roof's edge, not safe.
  EXPECT_DOUBLE_EQ(r.summaries[1].seq_top1.value, 0.0);
  fs::remove_all(dir);
}

TEST(Evaluate, RefusesBeforeWriting) {
  const fs::path dir = renderFlatRoof("refusals");
  EvalJob job;
  job.dataset = dir / "data";
  job.out = dir / "refused";
  fs::remove_all(job.out);
  job.methods = {"mittal", "nope"};
  EXPECT_THROW(runEval(job), std::invalid_argument);
  job.methods = {"mittal"};
  job.scenes_dir = dir / "elsewhere";
  EXPECT_THROW(runEval(job), std::runtime_error);  // no mesh there
  job.scenes_dir.clear();
  job.resamples = 0;
  EXPECT_THROW(runEval(job), std::invalid_argument);
  EXPECT_FALSE(fs::exists(job.out));
  fs::remove_all(dir);
}

// NaN and zero depth are invalid pixels: the evaluation runs, judges none of them, and no method's best
// site lies in a hole. A depth file cut short stops it with the file's name, before any report is written.
TEST(Evaluate, HolesInTheDepthAndACutFile) {
  const fs::path dir = renderFlatRoof("holes");
  const io::DatasetReader reader(dir / "data");
  {
    io::DatasetWriter writer(dir / "holes", reader.info().camera, "evaluate_test", io::SensorDescription{}, "{}");
    writer.beginScene("flat", readTextFile(dir / "data" / "flat" / "scene.json"));
    for (const io::FrameRecord& rec : reader.frames("flat")) {
      FrameImages im;
      im.depth_m = reader.loadDepth("flat", rec).clone();
      im.depth_m(cv::Rect(100, 100, 200, 150)).setTo(std::numeric_limits<float>::quiet_NaN());
      im.depth_m(cv::Rect(400, 260, 120, 120)).setTo(0.0f);
      im.rgb = reader.loadRgb("flat", rec);
      writer.writeFrame(rec, im);
    }
  }
  EvalJob job;
  job.dataset = dir / "holes";
  job.scenes_dir = dir / "scenes";
  job.out = dir / "out";
  job.methods = {"mittal", "park", "forster"};
  job.resamples = 50;
  const EvalResult r = runEval(job);
  ASSERT_EQ(r.frames.size(), 3u * 8u);
  const cv::Rect nan_hole(100, 100, 200, 150), zero_hole(400, 260, 120, 120);
  for (const std::string method : {"mittal", "park"}) {  // forster's sites come from its map, not pixels
    const auto doc = nlohmann::json::parse(readTextFile(job.out / "sites" / method / "flat" / "sites.json"));
    int best_sites = 0;
    for (const auto& frame : doc.at("frames")) {
      if (frame.at("candidates").empty()) continue;
      const auto& best = frame.at("candidates")[0];
      const cv::Point px(best.at("u").get<int>(), best.at("v").get<int>());
      EXPECT_FALSE(nan_hole.contains(px) || zero_hole.contains(px)) << method << " picked a hole in " << frame.at("frame_id");
      ++best_sites;
    }
    EXPECT_GT(best_sites, 0) << method;
  }
  for (const MethodSummary& s : r.summaries) {
    EXPECT_EQ(s.frames, 8) << s.method;
    EXPECT_GT(s.top1.n, 0) << s.method;
  }
  for (const FrameMetrics& f : r.frames) {
    EXPECT_TRUE(std::isfinite(f.truth_share)) << f.frame_id;
    if (f.has_map) {
      EXPECT_FALSE(std::isnan(f.ap)) << f.method << " " << f.frame_id;
    }
  }
  // Cut one depth file short, as a killed copy would.
  const auto first = reader.frames("flat").front();
  const fs::path depth = dir / "holes" / "flat" / first.files.at("depth").path;
  fs::resize_file(depth, fs::file_size(depth) / 2);
  job.restart = true;  // a resume would not read the frames it has recorded
  try {
    runEval(job);
    FAIL() << "a cut depth file was read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(depth.filename().string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cut short"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(job.out / "report.html"));  // the earlier run's report does not outlive a failed run
  fs::remove_all(dir);
}

}  // namespace
}  // namespace autoland::eval
