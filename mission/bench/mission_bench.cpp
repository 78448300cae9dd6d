// The mission's speed on this machine (docs/performance.md, "The mission"): TSDF integration and OctoMap
// insertion per 640 x 480 frame, one next-best-view replan, and whole 30 s missions of each strategy
// (simulated seconds per wall second). Scene: rubble-field, seed 1. Run: build/dev/mission/mission_bench
#include "../src/mesh.hpp"
#include "../src/sensors.hpp"

#include <autoland/core/pose.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/mission/mission.hpp>
#include <autoland/plan/exploration.hpp>
#include <autoland/scenes/scene.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <unistd.h>

namespace autoland::mission {
namespace {

const PinholeCamera kCam = PinholeCamera::defaultCamera();

const scenes::Scene& scene() {
  static const scenes::Scene s = scenes::generateScene(scenes::SceneParams::forPreset("rubble-field"));
  return s;
}

// Eight frames along a row at 15 m, the mission's 30 deg mount tilt, rendered once before any timing.
struct Frames {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<FrameImages> images;
};
const Frames& frames() {
  static const Frames f = [] {
    Frames out;
    const datasets::EmbreeRenderer r(scene(), {}, datasets::LightSettings());
    for (int i = 0; i < 8; ++i) {
      out.poses.push_back(cameraPoseFromMount({-15.0 + 3.0 * i, -10.0, 15.0}, degToRad(30), 0.0));
      out.images.emplace_back();
      r.render(kCam, out.poses.back(), out.images.back());
    }
    return out;
  }();
  return f;
}
const bool kWarm = (frames(), true);

void BM_TsdfIntegrate_640x480(benchmark::State& state) {
  TsdfMesh tsdf(0.1, 0.3, 30.0);
  // The first integration into a volume allocates its blocks (0.7 s here); MinTime averages it away.
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& f = frames();
    tsdf.integrate(f.images[i % 8].rgb, f.images[i % 8].depth_m, kCam, f.poses[i % 8]);
    ++i;
  }
}
BENCHMARK(BM_TsdfIntegrate_640x480)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

void BM_OctoMapIntegrate_Stride4(benchmark::State& state) {
  plan::OccupancyMap map(0.5);
  map.trackChanges(true);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& f = frames();
    map.integrate(f.images[i % 8].depth_m, kCam, f.poses[i % 8], 30.0, 4);
    map.takeChanges();
    ++i;
  }
}
BENCHMARK(BM_OctoMapIntegrate_Stride4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_NbvReplan(benchmark::State& state) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-20, -20, -1.5), Eigen::Vector3d(20, 20, 17));
  plan::OccupancyMap map(0.5);
  map.trackChanges(true);
  plan::ExplorationGrid grid(box, 0.5);
  const auto& f = frames();
  for (int i = 0; i < 8; ++i) {
    map.integrate(f.images[i].depth_m, kCam, f.poses[i], 30.0, 4);
    map.clearSphere(f.poses[i].translation(), 2.0);
  }
  grid.update(map);
  plan::MountedCamera cam;
  cam.camera = kCam;
  cam.tilt_rad = degToRad(30);
  const plan::NbvParams params;
  std::uint64_t seed = 1;
  std::size_t nodes = 0;
  for (auto _ : state) {
    SplitMix64 rng(seed++);
    const plan::NbvResult r = plan::planNextBestView(grid, cam, f.poses.back().translation(), 0.0, params, rng);
    nodes += r.tree.size();
  }
  state.counters["nodes"] = benchmark::Counter(static_cast<double>(nodes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_NbvReplan)->Unit(benchmark::kMillisecond)->UseRealTime();

// One stereo view as the mission senses it, and its parts: the full render of the left view, the right image, SGBM and
// its depth; and the same view at half resolution (the camera subsampled by 2).
const datasets::EmbreeRenderer& renderer() {
  static const datasets::EmbreeRenderer r(scene(), {}, datasets::LightSettings());
  return r;
}

void BM_StereoSense(benchmark::State& state) {
  MissionJob job;
  job.depth = "stereo";
  const Sensors sensors(job);
  int i = 0;
  for (auto _ : state) {
    FrameImages img;
    benchmark::DoNotOptimize(sensors.sense(renderer(), frames().poses[i % 8], img, static_cast<std::uint64_t>(i)).data);
    ++i;
  }
}
BENCHMARK(BM_StereoSense)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_RenderFull_640x480(benchmark::State& state) {
  int i = 0;
  for (auto _ : state) {
    FrameImages img;
    renderer().render(kCam, frames().poses[i++ % 8], img);
  }
}
BENCHMARK(BM_RenderFull_640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderDepthOnly_640x480(benchmark::State& state) {
  int i = 0;
  cv::Mat depth;
  for (auto _ : state) renderer().renderDepth(kCam, frames().poses[i++ % 8], depth);
}
BENCHMARK(BM_RenderDepthOnly_640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderNoShadows_640x480(benchmark::State& state) {
  datasets::LightSettings light;
  light.shadows = false;
  static const datasets::EmbreeRenderer r(scene(), {}, light);
  int i = 0;
  for (auto _ : state) {
    FrameImages img;
    r.render(kCam, frames().poses[i++ % 8], img);
  }
}
BENCHMARK(BM_RenderNoShadows_640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// The shadows looked up in a 2 cm map along the sun (LightSettings::shadow_map_cell_m) instead of traced: the map's
// tiles that the 8 views need are built before the timing (their cost is the counter build_ms).
struct ShadowMapRenderer {
  static datasets::LightSettings light() {
    datasets::LightSettings l;
    l.shadow_map_cell_m = 0.02;
    return l;
  }
  datasets::EmbreeRenderer r{scene(), {}, light()};
  double build_ms = 0.0;  // the first pass over the 8 views less the second: the tiles' construction

  ShadowMapRenderer() {
    FrameImages img;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& T : frames().poses) r.render(kCam, T, img);
    const auto t1 = std::chrono::steady_clock::now();
    for (const auto& T : frames().poses) r.render(kCam, T, img);
    const auto t2 = std::chrono::steady_clock::now();
    build_ms = std::chrono::duration<double, std::milli>((t1 - t0) - (t2 - t1)).count();
  }
};
const ShadowMapRenderer& shadowMapRenderer() {
  static const ShadowMapRenderer s;
  return s;
}

void BM_RenderShadowMap_640x480(benchmark::State& state) {
  const ShadowMapRenderer& s = shadowMapRenderer();
  int i = 0;
  for (auto _ : state) {
    FrameImages img;
    s.r.render(kCam, frames().poses[i++ % 8], img);
  }
  state.counters["build_ms"] = s.build_ms;
}
BENCHMARK(BM_RenderShadowMap_640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StereoSenseShadowMap(benchmark::State& state) {
  MissionJob job;
  job.depth = "stereo";
  const Sensors sensors(job);
  const datasets::EmbreeRenderer& r = shadowMapRenderer().r;
  int i = 0;
  for (auto _ : state) {
    FrameImages img;
    benchmark::DoNotOptimize(sensors.sense(r, frames().poses[i % 8], img, static_cast<std::uint64_t>(i)).data);
    ++i;
  }
}
BENCHMARK(BM_StereoSenseShadowMap)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_Sgbm_640x480(benchmark::State& state) {
  MissionJob job;
  job.depth = "stereo";
  const Sensors sensors(job);
  FrameImages right;
  renderer().render(kCam, sensors.rig.rightPose(frames().poses[0]), right);
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(sensor::matchSgbm(frames().images[0].rgb, right.rgb, sensors.sgbm, seed++).data);
}
BENCHMARK(BM_Sgbm_640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole mission: simulated seconds per wall second (the counter), mesh included.
void BM_Mission30s(benchmark::State& state, const char* strategy) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("autoland_mission_bench_" + std::to_string(getpid()));
  scenes::writeScene(scene(), dir / "scene");
  MissionJob job;
  job.scene_dir = dir / "scene";
  job.out = dir / "out";
  job.strategy = strategy;
  job.duration_s = 30.0;
  double simulated = 0.0;
  for (auto _ : state) {
    const MissionSummary s = runMission(job);
    simulated += s.results.front().flight_s;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK_CAPTURE(BM_Mission30s, nbv, "nbv")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Mission30s, lawnmower, "lawnmower")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Mission30s, frontier, "frontier")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace autoland::mission

BENCHMARK_MAIN();
