// Renderer throughput on the default city-block scene (seed 1), this machine: primary rays in packets of 8
// against one ray at a time (same rays, same run), whole views with every modality, with and without
// encoding, and bytes per view. Run: build/dev/datasets/render_bench  (see docs/performance.md)
#include <autoland/core/pose.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/sensor/stereo.hpp>

#include <benchmark/benchmark.h>
#include <map>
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

// An image texture against the procedural look: one 40 m plane of Terrain seen from 15 m, once with a 2048 x 2048
// texture (mipmaps, trilinear), once with the soil's procedural octaves; the same rays, one view on one core.
scenes::Scene plane(bool textured) {
  scenes::TriMesh m;
  for (int i = 0; i < 4; ++i) {
    const double x = (i & 1) ? 20.0 : -20.0, y = (i & 2) ? 20.0 : -20.0;
    m.vertices.emplace_back(x, y, 0.0);
    m.uv.emplace_back((x + 20.0) / 40.0, (y + 20.0) / 40.0);
  }
  m.triangles = {{0, 1, 3}, {0, 3, 2}};
  scenes::Scene s;
  int t = -1;
  if (textured) {
    cv::Mat image(2048, 2048, CV_8UC3);
    cv::randu(image, 0, 256);
    t = s.addTexture(image);
  }
  s.add(SemanticClass::kTerrain, "ground", m, false, t);
  return s;
}

void BM_View_Plane(benchmark::State& state) {
  const EmbreeRenderer r(plane(state.range(0) != 0), {}, LightSettings());
  const Eigen::Isometry3d T = cameraPoseFromMount({0.3, -0.2, 15.0}, 0.0, 0.0);
  FrameImages f;
  for (auto _ : state) r.render(kCam, T, f);
  state.SetLabel(state.range(0) ? "image texture" : "procedural soil");
}
BENCHMARK(BM_View_Plane)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The stereo camera, one 640 x 480 frame on one core: the right view, SGBM on the pair, the analytic model
// (with its exact occlusion rays), and encoding a frame with every modality.
struct StereoFixture {
  sensor::StereoRig rig;
  sensor::SgbmSettings sgbm = sensor::SgbmSettings::forRig(rig, kCam, 2.0);
  sensor::StereoModel model = sensor::StereoModel::forSettings(sgbm);
  std::vector<FrameImages> frames;
  StereoFixture() {
    for (const auto& T : views()) {
      FrameImages f, r;
      renderer().render(kCam, T, f);
      renderer().render(kCam, rig.rightPose(T), r);
      f.rgb_right = r.rgb;
      f.depth_stereo_m = sensor::disparityToDepth(sensor::matchSgbm(f.rgb, f.rgb_right, sgbm, 1), rig, kCam);
      frames.push_back(f);
    }
  }
};
const StereoFixture& stereo() {
  static const StereoFixture s;
  return s;
}

void BM_Stereo_RightView_OneCore(benchmark::State& state) {
  const auto vs = views();
  const StereoFixture& s = stereo();  // built before the timing
  FrameImages r;
  std::size_t i = 0;
  for (auto _ : state) renderer().render(kCam, s.rig.rightPose(vs[i++ % vs.size()]), r);
}
BENCHMARK(BM_Stereo_RightView_OneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Stereo_Sgbm_OneCore(benchmark::State& state) {
  const StereoFixture& s = stereo();
  std::size_t i = 0;
  for (auto _ : state) {
    const FrameImages& f = s.frames[i++ % s.frames.size()];
    benchmark::DoNotOptimize(sensor::matchSgbm(f.rgb, f.rgb_right, s.sgbm, i));
  }
}
BENCHMARK(BM_Stereo_Sgbm_OneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Stereo_SgbmWls_OneCore(benchmark::State& state) {
  const StereoFixture& s = stereo();
  sensor::SgbmSettings wls = s.sgbm;
  wls.wls = true;
  std::size_t i = 0;
  for (auto _ : state) {
    const FrameImages& f = s.frames[i++ % s.frames.size()];
    benchmark::DoNotOptimize(sensor::matchSgbm(f.rgb, f.rgb_right, wls, i));
  }
}
BENCHMARK(BM_Stereo_SgbmWls_OneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Stereo_Model_OneCore(benchmark::State& state) {
  const StereoFixture& s = stereo();
  const auto vs = views();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % s.frames.size();
    const FrameImages& f = s.frames[k];
    const cv::Mat vis = renderer().visibleFrom(kCam, vs[k], f.depth_m, s.rig.rightPose(vs[k]).translation());
    benchmark::DoNotOptimize(sensor::modelDisparity(f.depth_m, f.rgb, vis, s.rig, kCam, s.model, i));
  }
}
BENCHMARK(BM_Stereo_Model_OneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

// Encoding a stereo frame with every modality, one core; bytes per view and per modality.
void BM_Stereo_EncodeFrame_OneCore(benchmark::State& state) {
  const StereoFixture& s = stereo();
  std::map<std::string, double> bytes;
  double total = 0;
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    io::FrameRecord rec;
    rec.frame_id = "bench";
    const io::EncodedFrame e = io::encodeFrame(rec, s.frames[i++ % s.frames.size()]);
    for (const auto& [modality, f] : e.record.files) {
      bytes[modality] += static_cast<double>(f.bytes);
      total += static_cast<double>(f.bytes);
    }
    ++n;
  }
  state.counters["MB/view"] = total / static_cast<double>(n) / 1e6;
  for (const auto& [m, b] : bytes) state.counters["kB " + m] = b / static_cast<double>(n) / 1e3;
}
BENCHMARK(BM_Stereo_EncodeFrame_OneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace autoland::datasets

BENCHMARK_MAIN();
