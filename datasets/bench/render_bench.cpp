// Renderer throughput on the default city-block scene (seed 1), this machine: primary rays in packets of 8
// against one ray at a time (same rays, same run), whole views with every modality, with and without
// encoding, and bytes per view. Run: build/dev/datasets/render_bench  (see docs/performance.md)
#include <autoland/core/pose.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/scenes/scene.hpp>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

namespace autoland::datasets {
namespace {

const PinholeCamera kCam = PinholeCamera::defaultCamera();

const scenes::Scene& scene() {
  static const scenes::Scene s = scenes::generateScene(scenes::SceneParams::forPreset("city-block"));
  return s;
}

const EmbreeRenderer& renderer() {
  static const EmbreeRenderer r(scene(), {}, LightSettings());
  return r;
}

// The scene is built once, before any timing.
const bool kWarm = (renderer(), true);

// Views like the quick sweep's over the middle of the block.
std::vector<Eigen::Isometry3d> views() {
  std::vector<Eigen::Isometry3d> v;
  for (double tilt : {0.0, 30.0}) {
    for (double pan : {0.0, 90.0}) {
      for (double h : {15.0, 25.0}) v.push_back(cameraPoseFromMount({5.0, -7.0, h}, degToRad(tilt), degToRad(pan)));
    }
  }
  return v;
}

void BM_PrimaryRays_Packet8_OneCore(benchmark::State& state) {
  const auto vs = views();
  cv::Mat depth;
  std::size_t rays = 0, i = 0;
  for (auto _ : state) rays += renderer().castPrimaryPackets(kCam, vs[i++ % vs.size()], depth);
  state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(rays) / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PrimaryRays_Packet8_OneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PrimaryRays_Single_OneCore(benchmark::State& state) {
  const auto vs = views();
  cv::Mat depth;
  std::size_t rays = 0, i = 0;
  for (auto _ : state) rays += renderer().castPrimarySingle(kCam, vs[i++ % vs.size()], depth);
  state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(rays) / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PrimaryRays_Single_OneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

// All modalities (RGB with shadow rays, depth, normals, classes, instances), views in parallel on every core.
void BM_Views_AllModalities_NoEncoding(benchmark::State& state) {
  const auto vs = views();
  std::vector<FrameImages> frames(vs.size());
  for (auto _ : state) {
    tbb::parallel_for(std::size_t(0), vs.size(), [&](std::size_t i) { renderer().render(kCam, vs[i], frames[i]); });
  }
  state.counters["views/s"] = benchmark::Counter(static_cast<double>(state.iterations() * vs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Views_AllModalities_NoEncoding)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same plus encoding every file (PNG, EXR, hashes) in memory; writing is measured by `autoland render`.
void BM_Views_AllModalities_WithEncoding(benchmark::State& state) {
  const auto vs = views();
  std::vector<io::EncodedFrame> enc(vs.size());
  double bytes = 0;
  for (auto _ : state) {
    tbb::parallel_for(std::size_t(0), vs.size(), [&](std::size_t i) {
      FrameImages f;
      renderer().render(kCam, vs[i], f);
      io::FrameRecord rec;
      rec.frame_id = "bench";
      rec.T_W_C = vs[i];
      enc[i] = io::encodeFrame(rec, f);
    });
  }
  for (const auto& e : enc) {
    for (const auto& p : e.payloads) bytes += static_cast<double>(p.second.size());
  }
  state.counters["views/s"] = benchmark::Counter(static_cast<double>(state.iterations() * vs.size()), benchmark::Counter::kIsRate);
  state.counters["MB/view"] = bytes / vs.size() / 1e6;
}
BENCHMARK(BM_Views_AllModalities_WithEncoding)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace autoland::datasets

BENCHMARK_MAIN();
