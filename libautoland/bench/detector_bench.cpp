// Per-stage run time of the paper's detector on a 640 x 480 frame, one thread (cv::setNumThreads(1)),
// like the paper's runtime table; the site list and clustering at 1k, 10k and 100k global sites; and
// PCL's integral-image normals as the reference for the steepness stage (same frame, same run).
// Run: build/dev/libautoland/bench/detector_bench  (see docs/performance.md)
#include <autoland/testing/reference_costmaps.hpp>
#include <autoland/testing/reference_frames.hpp>
#if AUTOLAND_BENCH_WITH_PCL
#include <autoland/testing/pcl_normals.hpp>
#endif

#include <autoland/base/rng.hpp>
#include <autoland/core/costmaps.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/footprint_check.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/site_list.hpp>
#include <autoland/core/map_detector.hpp>
#include <autoland/core/terrain_map.hpp>
#include <autoland/core/terrain_sites.hpp>
#if AUTOLAND_BENCH_WITH_BASELINES
#include <autoland/baselines/baselines.hpp>
#include <autoland/core/detector.hpp>
#endif

#include <algorithm>
#include <cmath>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

namespace autoland {
namespace {

const testing::ReferenceFrame& frame() {
  static const testing::ReferenceFrame f = testing::referenceFrame("rubble");
  return f;
}

// Pixels where both our normals and PCL's are defined and the exact normal is well defined, so that the
// two mean angular errors are over the same pixels.
const cv::Mat& comparisonMask() {
  static const cv::Mat mask = [] {
    cv::Mat clean, valid, n, nv;
    sanitizeDepth(frame().view.depth_m, DepthRange(), clean, valid);
    surfaceNormalsWorld(clean, valid, frame().camera, frame().T_W_C.linear(), 5, n, nv);
    cv::Mat m = testing::comparableMask(frame()) & nv;
#if AUTOLAND_BENCH_WITH_PCL
    testing::PclNormalEstimator pcl;
    pcl.compute(frame().view.depth_m, frame().camera);
    cv::Mat pn, pv;
    pcl.toWorld(frame().T_W_C.linear(), pn, pv);
    m &= pv;
#endif
    return m;
  }();
  return mask;
}

// A detector that has run every stage once on the reference frame.
MittalDetector& warmDetector() {
  static MittalDetector det = [] {
    cv::setNumThreads(1);
    MittalDetector d(MittalParams::sim());
    d.detect(frame().view.depth_m, frame().camera, frame().T_W_C);
    return d;
  }();
  return det;
}

void BM_Stage_DepthAccuracy(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  for (auto _ : state) {
    d.stageValid(frame().view.depth_m);  // the valid mask is the first step of every stage
    d.stageDepthAccuracy();
    benchmark::DoNotOptimize(d.maps().J_DE.data);
  }
}
BENCHMARK(BM_Stage_DepthAccuracy)->Unit(benchmark::kMillisecond);

// The depth pre-filters (prefilterDepth) on the reference frame with this project's rig's k, against
// BM_Stage_DepthAccuracy: arg 1 median3, 2 median5, 3 bilateral.
void BM_Part_Prefilter(benchmark::State& state) {
  cv::setNumThreads(1);
  cv::Mat clean, valid, scratch;
  sanitizeDepth(frame().view.depth_m, DepthRange(), clean, valid);
  const auto filter = static_cast<DepthPrefilter>(state.range(0));
  state.SetLabel(depthPrefilterName(filter));
  for (auto _ : state) {
    cv::Mat z = clean.clone();
    prefilterDepth(z, valid, DepthRange(), filter, DepthNoise{0.2 / 38.4}, scratch);
    benchmark::DoNotOptimize(z.data);
  }
}
BENCHMARK(BM_Part_Prefilter)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_Stage_Flatness(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  for (auto _ : state) {
    d.stageFlatness();
    benchmark::DoNotOptimize(d.maps().J_FL.data);
  }
}
BENCHMARK(BM_Stage_Flatness)->Unit(benchmark::kMillisecond);

// The flatness stage's parts, and the plain OpenCV implementation each replaced (reference_costmaps.cpp).
void BM_Part_Gradient(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  cv::Mat dx, dy;
  for (auto _ : state) {
    depthGradient(d.maps().clean_m, dx, dy);
    benchmark::DoNotOptimize(dx.data);
  }
}
BENCHMARK(BM_Part_Gradient)->Unit(benchmark::kMillisecond);

void BM_Part_Canny(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  cv::Mat dx, dy, edges;
  depthGradient(d.maps().clean_m, dx, dy);
  for (auto _ : state) {
    cannyFromGradient(dx, dy, 80.0, 160.0, edges);
    benchmark::DoNotOptimize(edges.data);
  }
}
BENCHMARK(BM_Part_Canny)->Unit(benchmark::kMillisecond);

void BM_Part_DistanceTransform(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  cv::Mat out;
  for (auto _ : state) {
    flatnessRaw(d.maps().edges, d.maps().valid, false, out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_Part_DistanceTransform)->Unit(benchmark::kMillisecond);

void BM_Reference_OpenCvSobelCanny(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  cv::Mat edges;
  for (auto _ : state) {
    testing::depthEdges(d.maps().clean_m, 0.08, 0.16, edges);
    benchmark::DoNotOptimize(edges.data);
  }
}
BENCHMARK(BM_Reference_OpenCvSobelCanny)->Unit(benchmark::kMillisecond);

void BM_Reference_OpenCvDistanceTransform(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  cv::Mat out;
  for (auto _ : state) {
    testing::flatnessRaw(d.maps().edges, d.maps().valid, false, out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_Reference_OpenCvDistanceTransform)->Unit(benchmark::kMillisecond);

void BM_Reference_OpenCvBoxFilterNormals(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  cv::Mat n, nv;
  for (auto _ : state) {
    testing::surfaceNormalsWorld(d.maps().clean_m, d.maps().valid, frame().camera, frame().T_W_C.linear(), 5, n, nv);
    benchmark::DoNotOptimize(n.data);
  }
}
BENCHMARK(BM_Reference_OpenCvBoxFilterNormals)->Unit(benchmark::kMillisecond);

void BM_Stage_Steepness(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  const Eigen::Matrix3d R = frame().T_W_C.linear();
  for (auto _ : state) {
    d.stageSteepness(frame().camera, R);
    benchmark::DoNotOptimize(d.maps().J_N.data);
  }
  int n = 0;
  const cv::Mat mask = comparisonMask() & d.maps().normal_valid;
  state.counters["mean_err_deg"] = testing::meanAngularErrorDeg(frame(), d.maps().normals_W, mask, &n);
  state.counters["px_compared"] = n;
}
BENCHMARK(BM_Stage_Steepness)->Unit(benchmark::kMillisecond);

#if AUTOLAND_BENCH_WITH_PCL
void BM_Reference_PclIntegralImageNormals(benchmark::State& state) {
  cv::setNumThreads(1);
  testing::PclNormalEstimator pcl;
  for (auto _ : state) {
    pcl.compute(frame().view.depth_m, frame().camera);
    benchmark::DoNotOptimize(pcl.normals.points.data());
  }
  cv::Mat n, valid;
  pcl.toWorld(frame().T_W_C.linear(), n, valid);
  int count = 0;
  const cv::Mat mask = comparisonMask() & valid;
  state.counters["mean_err_deg"] = testing::meanAngularErrorDeg(frame(), n, mask, &count);
  state.counters["px_compared"] = count;
}
BENCHMARK(BM_Reference_PclIntegralImageNormals)->Unit(benchmark::kMillisecond);
#endif

void BM_Stage_Energy(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  for (auto _ : state) {
    d.stageEnergy(frame().camera);
    benchmark::DoNotOptimize(d.maps().J_EC.data);
  }
}
BENCHMARK(BM_Stage_Energy)->Unit(benchmark::kMillisecond);

void BM_Stage_Final(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  for (auto _ : state) {
    d.stageFinal();
    benchmark::DoNotOptimize(d.maps().J.data);
  }
}
BENCHMARK(BM_Stage_Final)->Unit(benchmark::kMillisecond);

void BM_Stage_DenseDetection(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  std::size_t n = 0;
  for (auto _ : state) {
    auto c = d.stageDense(frame().camera, frame().T_W_C);
    n = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["candidates"] = static_cast<double>(n);
}
BENCHMARK(BM_Stage_DenseDetection)->Unit(benchmark::kMillisecond);

// Every costmap plus dense detection: MittalDetector::detect on the frame.
void BM_CostmapsPlusDense(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  for (auto _ : state) {
    auto r = d.detect(frame().view.depth_m, frame().camera, frame().T_W_C);
    benchmark::DoNotOptimize(r.candidates.data());
  }
}
BENCHMARK(BM_CostmapsPlusDense)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The multi-threaded mode: the same detector with OpenCV's thread pool at N threads (every stage runs its
// rows in bands on the pool). Real time, since the work is spread over threads.
void BM_CostmapsPlusDense_Threads(benchmark::State& state) {
  MittalDetector& d = warmDetector();
  cv::setNumThreads(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto r = d.detect(frame().view.depth_m, frame().camera, frame().T_W_C);
    benchmark::DoNotOptimize(r.candidates.data());
  }
  cv::setNumThreads(1);
}
BENCHMARK(BM_CostmapsPlusDense_Threads)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Site list with N sites already (0.2 m grid); each iteration adds one frame of 256 candidates at
// random places in the same area (most are repeats, the rest join and link clusters).
void BM_SiteListUpdate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  SiteList list;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<Candidate> seed;
  for (int i = 0; i < n; ++i) {
    Candidate c;
    c.p_W = Eigen::Vector3d(0.2 * (i % side), 0.2 * (i / side), 0.0);
    c.score = 0.8;
    seed.push_back(c);
  }
  list.add(seed, 0);
  SplitMix64 rng(7);
  std::vector<Candidate> frame_cands(256);
  int frame_index = 1;
  for (auto _ : state) {
    state.PauseTiming();
    for (Candidate& c : frame_cands) {
      c.p_W = Eigen::Vector3d(rng.uniform(0, 0.2 * side), rng.uniform(0, 0.2 * side), rng.uniform(0, 0.005));
      c.score = rng.uniform(0.72, 1.0);
    }
    state.ResumeTiming();
    benchmark::DoNotOptimize(list.add(frame_cands, frame_index++));
  }
  state.counters["sites_at_end"] = static_cast<double>(list.size());
}
BENCHMARK(BM_SiteListUpdate)->Arg(1000)->Arg(10000)->Arg(100000)->Iterations(300)->Unit(benchmark::kMillisecond);

// Reading the clusters out of the list (centroids, mean scores, members, sorted): done on demand.
void BM_ClusterExtraction(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  SiteList list;
  SplitMix64 rng(9);
  const double side = 0.2 * std::sqrt(static_cast<double>(n));
  std::vector<Candidate> cs(n);
  for (Candidate& c : cs) {
    c.p_W = Eigen::Vector3d(rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, 0.05));
    c.score = rng.uniform(0.72, 1.0);
  }
  list.add(cs, 0);
  std::size_t clusters = 0;
  for (auto _ : state) {
    auto c = list.clusters();
    clusters = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["sites"] = static_cast<double>(list.size());
  state.counters["clusters"] = static_cast<double>(clusters);
}
BENCHMARK(BM_ClusterExtraction)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Descend-and-confirm's last look (docs/mission.md): the flat roof 1.6 m below a camera tilted 30 degrees, its
// centre on the optical axis, with this project's rig's noise per pixel (k = 0.0052 per m). The footprint check
// on that frame, against the stereo preset's detector on the same frame and sigma map (one thread).
struct ConfirmFrame {
  PinholeCamera camera = PinholeCamera::defaultCamera();
  Eigen::Isometry3d T_W_C;
  Eigen::Vector3d site{0.0, 0.0, 6.0};
  DepthNoise noise = DepthNoise::fromRig(0.2, 38.4);
  cv::Mat depth, sigma;
};
const ConfirmFrame& confirmFrame() {
  static const ConfirmFrame f = [] {
    ConfirmFrame c;
    const double tilt = degToRad(30.0), h = 1.6;
    c.T_W_C = cameraPoseFromMount(c.site + Eigen::Vector3d(-h * std::tan(tilt), 0.0, h), tilt, 0.0);
    c.depth = sim::AnalyticWorld::named("flat-roof", 7).render(c.camera, c.T_W_C).depth_m;
    SplitMix64 rng(1);
    addDepthNoise(c.depth, c.noise, rng);
    depthSigmaMap(c.depth, DepthRange{}, c.noise, c.sigma);
    return c;
  }();
  return f;
}

void BM_Confirm_FootprintCheck(benchmark::State& state) {
  const ConfirmFrame& f = confirmFrame();
  for (auto _ : state) {
    const FootprintCheck c = checkFootprint(f.depth, f.camera, f.T_W_C, f.site, f.noise);
    if (!c.flat()) state.SkipWithError(c.failed);
    benchmark::DoNotOptimize(c.rms_residual_m);
  }
}
BENCHMARK(BM_Confirm_FootprintCheck)->Unit(benchmark::kMillisecond);

void BM_Confirm_MittalStereo(benchmark::State& state) {
  cv::setNumThreads(1);
  const ConfirmFrame& f = confirmFrame();
  MittalDetector det(MittalParams::stereo());
  MittalResult r;
  for (auto _ : state) {
    det.detect(f.depth, f.camera, f.T_W_C, r, f.sigma);
    benchmark::DoNotOptimize(r.candidates.data());
  }
}
BENCHMARK(BM_Confirm_MittalStereo)->Unit(benchmark::kMillisecond);

#if AUTOLAND_BENCH_WITH_BASELINES
DetectorFrame benchFrame() {
  DetectorFrame f;
  f.camera = frame().camera;
  f.T_W_C = frame().T_W_C;
  f.depth_m = frame().view.depth_m;
  f.rgb = sim::shadeView(frame().view, frame().T_W_C.linear());
  return f;
}

// The paper's method through the same interface, for the comparison rows.
void BM_Method_Mittal(benchmark::State& state) {
  cv::setNumThreads(1);
  auto det = makeMittalDetector({});
  const DetectorFrame f = benchFrame();
  for (auto _ : state) benchmark::DoNotOptimize(det->process(f).candidates.data());
}
BENCHMARK(BM_Method_Mittal)->Unit(benchmark::kMillisecond);

// The terrain map's update with one 640 x 480 frame (the reference frame: 15 m over the flat roof among rubble, with
// the 12 cm rig's noise model), one core; beside BM_Method_Mittal, the per-frame detector on the same frame.
void BM_TerrainMap_Fuse(benchmark::State& state) {
  TerrainMap map;
  const DepthNoise noise{0.0026};
  map.recentre(frame().T_W_C.translation().x(), frame().T_W_C.translation().y());
  for (auto _ : state) benchmark::DoNotOptimize(map.fuse(frame().view.depth_m, frame().camera, frame().T_W_C, noise));
}
BENCHMARK(BM_TerrainMap_Fuse)->Unit(benchmark::kMillisecond);

// The sites on the map of that frame: every 4th cell of the 20 x 20 m window judged (plane, slope, roughness, rise
// and their bounds), ranked and kept apart. One core.
void BM_TerrainSites_Find(benchmark::State& state) {
  TerrainMap map;
  const DepthNoise noise{0.0026};
  map.recentre(frame().T_W_C.translation().x(), frame().T_W_C.translation().y());
  map.fuse(frame().view.depth_m, frame().camera, frame().T_W_C, noise);
  TerrainSiteFinder finder(TerrainSiteParams(), map.params().cell_m);
  std::vector<TerrainSite> sites;
  TerrainSiteCounts counts;
  for (auto _ : state) {
    finder.find(map, frame().T_W_C.translation(), sites, &counts);
    benchmark::DoNotOptimize(sites.data());
  }
  state.counters["footprints"] = counts.footprints;
  state.counters["known_cells"] = static_cast<double>(map.knownCells());
}
BENCHMARK(BM_TerrainSites_Find)->Unit(benchmark::kMillisecond);

// The whole terrain-map detector (fuse, sites, candidates) on the frame with the rig's sigma map, as eval runs it.
void BM_Method_MittalMap(benchmark::State& state) {
  cv::setNumThreads(1);
  auto det = makeMapDetector({});
  DetectorFrame f = benchFrame();
  depthSigmaMap(f.depth_m, DepthRange{}, DepthNoise{0.0026}, f.depth_sigma_m);
  for (auto _ : state) benchmark::DoNotOptimize(det->process(f).candidates.data());
}
BENCHMARK(BM_Method_MittalMap)->Unit(benchmark::kMillisecond);

// The same with the frame marked as a stereo matcher's depth (DetectorFrame::depth_outliers): a would-be resolved-unsafe
// site is judged again on its confirmed cells.
void BM_Method_MittalMap_Outliers(benchmark::State& state) {
  cv::setNumThreads(1);
  auto det = makeMapDetector({});
  DetectorFrame f = benchFrame();
  depthSigmaMap(f.depth_m, DepthRange{}, DepthNoise{0.0026}, f.depth_sigma_m);
  f.depth_outliers = true;
  for (auto _ : state) benchmark::DoNotOptimize(det->process(f).candidates.data());
}
BENCHMARK(BM_Method_MittalMap_Outliers)->Unit(benchmark::kMillisecond);

// The stereo preset (docs/detector.md) on the same frame with the sigma map of this project's SGBM rig
// (sigma_d 0.2 px, f b = 38.4 px m: k = 0.0052 per m), against BM_Method_Mittal.
void BM_Method_MittalStereo(benchmark::State& state) {
  cv::setNumThreads(1);
  auto det = makeMittalDetector({"stereo", {}, {}});
  DetectorFrame f = benchFrame();
  depthSigmaMap(f.depth_m, DepthRange{}, DepthNoise::fromRig(0.2, 38.4), f.depth_sigma_m);
  for (auto _ : state) benchmark::DoNotOptimize(det->process(f).candidates.data());
}
BENCHMARK(BM_Method_MittalStereo)->Unit(benchmark::kMillisecond);

void BM_Method_Park(benchmark::State& state) {
  cv::setNumThreads(1);
  baselines::ParkDetector det;
  const DetectorFrame f = benchFrame();
  for (auto _ : state) benchmark::DoNotOptimize(det.process(f).candidates.data());
}
BENCHMARK(BM_Method_Park)->Unit(benchmark::kMillisecond);

void BM_Method_Forster_Update(benchmark::State& state) {
  cv::setNumThreads(1);
  baselines::ForsterDetector det;
  const DetectorFrame f = benchFrame();
  for (auto _ : state) det.update(f);
}
BENCHMARK(BM_Method_Forster_Update)->Unit(benchmark::kMillisecond);

void BM_Method_Forster_Query(benchmark::State& state) {
  cv::setNumThreads(1);
  baselines::ForsterDetector det;
  const DetectorFrame f = benchFrame();
  det.update(f);
  for (auto _ : state) benchmark::DoNotOptimize(det.query(f).data());
}
BENCHMARK(BM_Method_Forster_Query)->Unit(benchmark::kMillisecond);

// A forest trained on the frame's own patches (labels from its classes): the texture stage's real cost.
void BM_Method_Hinzmann(benchmark::State& state) {
  cv::setNumThreads(1);
  const DetectorFrame f = benchFrame();
  cv::Mat samples;
  std::vector<int> labels;
  baselines::collectTrainingPatches(f.rgb, frame().view.semantic, 32, samples, labels);
  baselines::TextureClassifier forest;
  if (std::count(labels.begin(), labels.end(), 1) > 0 && std::count(labels.begin(), labels.end(), 0) > 0) forest.train(samples, labels);
  baselines::HinzmannDetector det(baselines::HinzmannParams(), forest);
  for (auto _ : state) benchmark::DoNotOptimize(det.process(f).candidates.data());
  state.counters["degraded"] = det.degraded() ? 1 : 0;
}
BENCHMARK(BM_Method_Hinzmann)->Unit(benchmark::kMillisecond);

// Hinzmann with every patch promising (no forest): the 3D hazard stage over the whole image.
void BM_Method_Hinzmann_AllPromising(benchmark::State& state) {
  cv::setNumThreads(1);
  baselines::HinzmannDetector det{baselines::HinzmannParams(), baselines::TextureClassifier()};
  const DetectorFrame f = benchFrame();
  for (auto _ : state) benchmark::DoNotOptimize(det.process(f).candidates.data());
}
BENCHMARK(BM_Method_Hinzmann_AllPromising)->Unit(benchmark::kMillisecond);
#endif

}  // namespace
}  // namespace autoland

BENCHMARK_MAIN();
