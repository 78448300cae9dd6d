// runEval end to end on a small rendered scene whose answer is known (a flat roof on flat ground: every
// method's best site should be safe), its bookkeeping against its own per-frame rows, and refusals.
#include <autoland/baselines/baselines.hpp>
#include <autoland/datasets/render_job.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/scenes/scene.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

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

void registerOnce() {
  if (!detectorRegistry().contains("forster")) baselines::registerBaselines(detectorRegistry());
}

TEST(Evaluate, FlatRoofSceneEndToEnd) {
  registerOnce();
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
  // A second run into the same directory replaces the first's files.
  job.methods = {"mittal"};
  job.examples = 0;
  const EvalResult again = runEval(job);
  EXPECT_EQ(again.frames.size(), 8u);
  std::ifstream csv2(job.out / "frames.csv");
  EXPECT_EQ(std::count(std::istreambuf_iterator<char>(csv2), std::istreambuf_iterator<char>(), '\n'), 1 + 8);
  fs::remove_all(dir);
}

TEST(Evaluate, RefusesBeforeWriting) {
  registerOnce();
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

}  // namespace
}  // namespace autoland::eval
