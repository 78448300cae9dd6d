// LandingSiteStream over long flights, with every heap allocation of the process counted: malloc, calloc,
// realloc and the aligned forms are replaced in this executable (glibc's own are called through __libc_*), so
// that OpenCV's buffers count as well as operator new's. Not built with the sanitizers, which replace them too.
//  - Steady state: over mapped ground, a frame allocates nothing.
//  - A flight of 100,000 frames over new ground: the site list stays within its capacity, only frames that
//    add sites or compact allocate, and the resident size stays flat.
#include <autoland/core/pose.hpp>
#include <autoland/core/stream.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" {
void* malloc(size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(size_t alignment, size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(size_t alignment, size_t n) { return memalign(alignment, n); }
int posix_memalign(void** out, size_t alignment, size_t n) {
  void* p = memalign(alignment, n);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

namespace autoland {
namespace {

// One thread, unless the emulator has fixed OpenCV's thread count (support/opencv_threads.cpp).
void oneThread() {
  if (!std::getenv("AUTOLAND_TEST_OPENCV_THREADS")) cv::setNumThreads(1);
}

long residentKiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

struct Frame {
  cv::Mat depth;
  Eigen::Isometry3d T_W_C;
};

std::vector<Frame> flight(const PinholeCamera& cam) {
  std::vector<Frame> out;
  const auto world = sim::AnalyticWorld::named("mixed", 1);
  for (const sim::ViewSpec& v : sim::namedSequence("mixed")) {
    const Eigen::Isometry3d T = cameraPoseFromMount({v.x_m, v.y_m, v.height_m}, degToRad(v.tilt_deg), degToRad(v.pan_deg));
    out.push_back({world.render(cam, T).depth_m, T});
  }
  return out;
}

TEST(StreamAllocations, NonePerFrameOverMappedGround) {
  oneThread();
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  const std::vector<Frame> frames = flight(cam);
  LandingSiteStream stream;
  double stamp = 0;
  for (int lap = 0; lap < 3; ++lap) {
    for (const Frame& f : frames) stream.process(f.depth, cam, f.T_W_C, stamp += 0.1);
  }
  ASSERT_GT(stream.clusters().size(), 0u);
  long allocating_frames = 0, worst = 0;
  // 20 laps; AUTOLAND_STREAM_TEST_LAPS makes it fewer where the machine is emulated (the arm64 toolchain file).
  const char* env = std::getenv("AUTOLAND_STREAM_TEST_LAPS");
  const int laps = env ? std::max(2, std::atoi(env)) : 20;
  for (int lap = 0; lap < laps; ++lap) {
    for (const Frame& f : frames) {
      const long before = g_allocations.load();
      const StreamFrameStats& s = stream.process(f.depth, cam, f.T_W_C, stamp += 0.1);
      const long n = g_allocations.load() - before;
      EXPECT_EQ(s.new_sites, 0u);
      allocating_frames += n > 0;
      worst = std::max(worst, n);
    }
  }
  EXPECT_EQ(allocating_frames, 0) << "worst frame: " << worst << " allocations";
  std::printf("%zu frames of 640 x 480 over mapped ground: %ld allocating frames\n", laps * frames.size(), allocating_frames);
}

TEST(StreamAllocations, HundredThousandFramesStayWithinCapacityAndFlatResidentSize) {
  oneThread();
  // An 80 x 60 camera with the default's field of view, so that 100,000 frames take seconds; the code path is
  // the one of every frame size.
  const PinholeCamera cam = testing::smallCamera(80, 60);
  const std::vector<Frame> frames = flight(cam);
  MittalParams params = MittalParams::sim();
  params.nms_cell_px = 4;
  StreamOptions options;
  options.site_capacity = 4000;
  LandingSiteStream stream(params, options);
  // 100,000 frames; AUTOLAND_STREAM_TEST_FRAMES makes it fewer where the machine is emulated (the arm64
  // suite under qemu runs 5,000: docs/onboard.md).
  const char* env = std::getenv("AUTOLAND_STREAM_TEST_FRAMES");
  const int kFrames = env ? std::max(2000, std::atoi(env)) : 100000;
  const int warm = kFrames / 10;
  long rss_at_warm = 0, rss_max = 0, other_allocating = 0;
  std::size_t most_sites = 0, sites_added = 0;
  for (int i = 0; i < kFrames; ++i) {
    const Frame& f = frames[i % frames.size()];
    Eigen::Isometry3d T = f.T_W_C;
    T.translation().y() += 50.0 * static_cast<double>(i / frames.size());  // new ground on every lap
    const long before = g_allocations.load();
    const StreamFrameStats& s = stream.process(f.depth, cam, T, 0.05 * i);
    const long n = g_allocations.load() - before;
    if (n > 0 && s.new_sites == 0 && !s.compacted) ++other_allocating;
    sites_added += s.new_sites;
    most_sites = std::max(most_sites, stream.sites().size());
    if (i == warm) rss_at_warm = residentKiB();
    if (i > warm && i % 500 == 0) rss_max = std::max(rss_max, residentKiB());
  }
  EXPECT_LE(most_sites, options.site_capacity);
  EXPECT_GT(sites_added, 10 * options.site_capacity);  // the list really turned over many times
  EXPECT_GT(stream.compactions(), 10u);
  EXPECT_EQ(other_allocating, 0);
  ASSERT_GT(rss_at_warm, 0);
  // Flat: at most 1 MiB above the resident size at frame 10,000 (the allocator's own slack).
  EXPECT_LE(rss_max - rss_at_warm, 1024) << "KiB at frame " << warm << ": " << rss_at_warm << ", most after: " << rss_max;
  std::printf("%d frames: %zu sites added, at most %zu held (capacity %zu), %zu compactions; resident %ld KiB at frame %d, "
              "at most %ld KiB after\n",
              kFrames, sites_added, most_sites, options.site_capacity, stream.compactions(), rss_at_warm, warm, rss_max);
}

// The terrain map inside the stream (StreamOptions::terrain_map): over mapped ground no frame allocates, whatever the
// map fuses; only frames that add sites to the list may.
TEST(StreamAllocations, TerrainMapNonePerFrameOverMappedGround) {
  oneThread();
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  const std::vector<Frame> frames = flight(cam);
  StreamOptions options;
  options.terrain_map = true;
  LandingSiteStream stream(MittalParams::sim(), options);
  double stamp = 0;
  // Warm-up: the fused sites settle into their clusters over the first laps, whose storage grows until they have.
  for (int lap = 0; lap < 4; ++lap) {
    for (const Frame& f : frames) stream.process(f.depth, cam, f.T_W_C, stamp += 0.1);
  }
  ASSERT_GT(stream.clusters().size(), 0u);
  ASSERT_NE(stream.terrainMap(), nullptr);
  long other_allocating = 0, worst = 0;
  for (int lap = 0; lap < 3; ++lap) {
    for (const Frame& f : frames) {
      const long before = g_allocations.load();
      const StreamFrameStats& s = stream.process(f.depth, cam, f.T_W_C, stamp += 0.1);
      const long n = g_allocations.load() - before;
      if (n > 0 && s.new_sites == 0 && !s.compacted) ++other_allocating;
      worst = std::max(worst, n);
    }
  }
  EXPECT_EQ(other_allocating, 0) << "worst frame: " << worst << " allocations";
}

// 100,000 frames of a long flight with the terrain map (a 5 m window, so that they take a minute): the map's memory is
// fixed, the site list within its capacity, the resident size flat.
TEST(StreamAllocations, HundredThousandTerrainMapFramesKeepAFlatResidentSize) {
  oneThread();
  const PinholeCamera cam = testing::smallCamera(80, 60);
  const std::vector<Frame> frames = flight(cam);
  StreamOptions options;
  options.site_capacity = 4000;
  options.terrain_map = true;
  options.map.cells = 100;
  options.map.cell_m = 0.2;
  options.map_sites.max_sites = 64;
  options.map_sites.stride_cells = 2;
  options.map_sites.radius_m = 0.6;
  LandingSiteStream stream(MittalParams::sim(), options);
  const char* env = std::getenv("AUTOLAND_STREAM_TEST_FRAMES");
  const int kFrames = env ? std::max(2000, std::atoi(env)) : 100000;
  // Warm once the site list has filled and been compacted twice (its storage at its largest), and a quarter of the
  // frames have passed: the finder's and the clusters' storage reach their largest later than the site list's (at
  // 5,000 frames, the arm64 stage, the resident size grew by 1.1 MiB after frame 500).
  long warm = -1, rss_at_warm = 0, rss_max = 0, other_allocating = 0;
  std::size_t most_sites = 0;
  for (int i = 0; i < kFrames; ++i) {
    const Frame& f = frames[i % frames.size()];
    Eigen::Isometry3d T = f.T_W_C;
    T.translation().y() += 50.0 * static_cast<double>(i / frames.size());  // new ground on every lap
    const long before = g_allocations.load();
    const StreamFrameStats& s = stream.process(f.depth, cam, T, 0.05 * i);
    const long n = g_allocations.load() - before;
    if (warm >= 0 && n > 0 && s.new_sites == 0 && !s.compacted) ++other_allocating;
    most_sites = std::max(most_sites, stream.sites().size());
    if (warm < 0 && i >= kFrames / 4 && stream.compactions() >= 2) {
      warm = i;
      rss_at_warm = residentKiB();
    }
    if (warm >= 0 && i > warm && i % 500 == 0) rss_max = std::max(rss_max, residentKiB());
  }
  ASSERT_GE(warm, 0) << "the site list never filled";
  EXPECT_LT(warm, kFrames / 2);
  EXPECT_LE(most_sites, options.site_capacity);
  // Every lap starts 50 m away, and the flight itself jumps twice: three resets a lap.
  EXPECT_GE(stream.mapResets(), 3u * (static_cast<std::size_t>(kFrames) / frames.size()) - 3u);
  EXPECT_EQ(other_allocating, 0);
  ASSERT_GT(rss_at_warm, 0);
  EXPECT_LE(rss_max - rss_at_warm, 1024) << "KiB at frame " << warm << ": " << rss_at_warm << ", most after: " << rss_max;
  std::printf("%d terrain-map frames: at most %zu sites held, %zu map resets; resident %ld KiB at frame %ld, at most %ld KiB after\n",
              kFrames, most_sites, stream.mapResets(), rss_at_warm, warm, rss_max);
}

}  // namespace
}  // namespace autoland
