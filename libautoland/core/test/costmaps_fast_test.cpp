// The fused, allocation-free costmap stages (src/core/costmaps.cpp) against the plain OpenCV implementation
// they replaced (support/reference_costmaps.cpp: Sobel + cv::Canny, cv::distanceTransform, cv::boxFilter), on
// every view of the analytic worlds' sequences, on the same views with depth noise and holes, with and
// without the border as an edge and at other normal windows, and with OpenCV on one thread or two.
#include <autoland/testing/reference_costmaps.hpp>

#include <autoland/core/costmaps.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace autoland {
namespace {

struct View {
  std::string name;
  cv::Mat depth;
  Eigen::Isometry3d T_W_C;
};

// Every analytic view, then a noisy copy of every third (sigma_z = 0.0005 z^2, 2 % holes). Under an emulator
// (AUTOLAND_TEST_EMULATED, the arm64 toolchain file) every second view of each sequence, with its noisy copy where it
// has one: each view costs about 50 times more there, and scripts/compare-digests.sh compares every view's maps.
const std::vector<View>& views() {
  static const std::vector<View> all = [] {
    const bool every_second = std::getenv("AUTOLAND_TEST_EMULATED") != nullptr;
    std::vector<View> out;
    const PinholeCamera cam = PinholeCamera::defaultCamera();
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    std::uniform_real_distribution<float> hole(0.0f, 1.0f);
    for (const std::string& name : sim::AnalyticWorld::names()) {
      const sim::AnalyticWorld world = sim::AnalyticWorld::named(name, 1);
      int k = 0;
      for (const sim::ViewSpec& v : sim::namedSequence(name)) {
        if (every_second && k % 2 == 1) {
          ++k;
          continue;
        }
        const Eigen::Isometry3d T = cameraPoseFromMount({v.x_m, v.y_m, v.height_m}, degToRad(v.tilt_deg), degToRad(v.pan_deg));
        View view{name + "-" + std::to_string(k), world.render(cam, T).depth_m, T};
        if (k % 3 == 0) {
          View noisy{view.name + "-noisy", view.depth.clone(), T};
          for (auto it = noisy.depth.begin<float>(); it != noisy.depth.end<float>(); ++it) {
            *it = hole(rng) < 0.02f ? 0.0f : *it + 0.0005f * *it * *it * noise(rng);
          }
          out.push_back(std::move(noisy));
        }
        out.push_back(std::move(view));
        ++k;
      }
    }
    return out;
  }();
  return all;
}

int countDifferent(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

class FastCostmaps : public ::testing::TestWithParam<int> {  // the parameter: OpenCV's thread count
 protected:
  void SetUp() override {
    if (std::getenv("AUTOLAND_TEST_OPENCV_THREADS")) {
      fixed_ = true;
      if (GetParam() != 1) GTEST_SKIP() << "OpenCV's thread count is fixed by AUTOLAND_TEST_OPENCV_THREADS (under qemu-user oneTBB hangs)";
      return;
    }
    threads_ = cv::getNumThreads();
    cv::setNumThreads(GetParam());
  }
  void TearDown() override {
    if (!fixed_) cv::setNumThreads(threads_);
  }
  int threads_ = 1;
  bool fixed_ = false;
};

// Sobel in float and a conversion to 16 bits, as testing::depthEdges computes the gradient.
void sobel16(const cv::Mat& clean, cv::Mat& dx, cv::Mat& dy) {
  cv::Mat gx, gy;
  cv::Sobel(clean, gx, CV_32F, 1, 0, 3, 250.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(clean, gy, CV_32F, 0, 1, 3, 250.0, 0.0, cv::BORDER_REPLICATE);
  gx.convertTo(dx, CV_16S);
  gy.convertTo(dy, CV_16S);
}

TEST_P(FastCostmaps, CannyIsCvCannyOnTheSameGradient) {
  for (const View& v : views()) {
    cv::Mat clean, valid, dx, dy, mine_dx, mine_dy;
    sanitizeDepth(v.depth, DepthRange(), clean, valid);
    sobel16(clean, dx, dy);
    depthGradient(clean, mine_dx, mine_dy);
    for (const auto& [lo, hi] : {std::pair{80.0, 160.0}, std::pair{20.0, 50.0}, std::pair{300.0, 200.0}}) {
      for (const cv::Mat* g : {&dx, &mine_dx}) {
        const cv::Mat& gy = g == &dx ? dy : mine_dy;
        cv::Mat fast, ref;
        cannyFromGradient(*g, gy, lo, hi, fast);
        cv::Canny(*g, gy, ref, lo, hi, true);
        EXPECT_EQ(countDifferent(fast, ref), 0) << v.name << " thresholds " << lo << " " << hi
                                                 << (g == &dx ? " (OpenCV's gradient)" : " (ours)");
      }
    }
  }
}

TEST_P(FastCostmaps, GradientIsSobelToWithinOneUnitAndEdgesAlmostEverywhere) {
  long pixels = 0, differing = 0, edge_pixels = 0;
  int worst_view = 0;
  for (const View& v : views()) {
    cv::Mat clean, valid, dx, dy, mine_dx, mine_dy, fast, ref;
    sanitizeDepth(v.depth, DepthRange(), clean, valid);
    sobel16(clean, dx, dy);
    depthGradient(clean, mine_dx, mine_dy);
    for (const auto& [a, b] : {std::pair{&dx, &mine_dx}, std::pair{&dy, &mine_dy}}) {
      cv::Mat diff;
      cv::absdiff(*a, *b, diff);
      double worst = 0;
      cv::minMaxLoc(diff, nullptr, &worst);
      EXPECT_LE(worst, 1.0) << v.name;
      differing += cv::countNonZero(diff);
      pixels += static_cast<long>(diff.total());
    }
    depthEdges(clean, 0.08, 0.16, fast);
    testing::depthEdges(clean, 0.08, 0.16, ref);
    worst_view = std::max(worst_view, countDifferent(fast, ref));
    edge_pixels += cv::countNonZero(ref);
  }
  // One unit is a micrometre-scale step: float rounding in a different order of the same sums.
  EXPECT_LT(static_cast<double>(differing) / pixels, 1e-2);
  // A gradient one unit off flips an edge only where the magnitude sits exactly on a threshold.
  EXPECT_LE(worst_view, 30) << "of 307200 pixels";
  std::printf("gradient components one unit off: %ld of %ld; most edge pixels changed in a view: %d (of %ld edge pixels in all)\n",
              differing, pixels, worst_view, edge_pixels);
}

TEST_P(FastCostmaps, FlatnessIsTheExactDistanceTransform) {
  for (const View& v : views()) {
    cv::Mat clean, valid, edges;
    sanitizeDepth(v.depth, DepthRange(), clean, valid);
    testing::depthEdges(clean, 0.08, 0.16, edges);
    for (bool border : {false, true}) {
      cv::Mat fast, ref;
      flatnessRaw(edges, valid, border, fast);
      testing::flatnessRaw(edges, valid, border, ref);
      double worst = 0;
      cv::Mat diff;
      cv::absdiff(fast, ref, diff);
      cv::minMaxLoc(diff, nullptr, &worst);
      EXPECT_LE(worst, 1e-4) << v.name << (border ? " border is edge" : "");
    }
  }
}

TEST_P(FastCostmaps, NormalsAreTheBoxFilteredGradientWithinFloatRounding) {
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  for (const View& v : views()) {
    cv::Mat clean, valid;
    sanitizeDepth(v.depth, DepthRange(), clean, valid);
    for (int window : {5, 3, 9}) {
      cv::Mat n, nv, rn, rnv;
      surfaceNormalsWorld(clean, valid, cam, v.T_W_C.linear(), window, n, nv);
      testing::surfaceNormalsWorld(clean, valid, cam, v.T_W_C.linear(), window, rn, rnv);
      int validity = 0, far = 0;
      for (int r = 0; r < n.rows; ++r) {
        for (int c = 0; c < n.cols; ++c) {
          if (nv.at<unsigned char>(r, c) != rnv.at<unsigned char>(r, c)) {
            ++validity;
            continue;
          }
          if (!nv.at<unsigned char>(r, c)) {
            EXPECT_EQ(n.at<cv::Vec3f>(r, c), cv::Vec3f(0, 0, 0));
            continue;
          }
          const double dot = n.at<cv::Vec3f>(r, c).dot(rn.at<cv::Vec3f>(r, c));
          if (std::acos(std::min(1.0, dot)) > 1e-3) ++far;  // 0.06 degrees
        }
      }
      EXPECT_EQ(validity, 0) << v.name << " window " << window;
      // Float sums against OpenCV's double sums: only near-degenerate windows (a crease or a silhouette
      // two pixels away, where the gradient of the means nearly cancels) may move by more than 1e-3 rad.
      EXPECT_LE(far, 20) << v.name << " window " << window;
    }
  }
}

// Frames of 1 to 4 pixels a side, with invalid pixels: every fused stage runs, gives finite outputs, and
// agrees with the plain OpenCV stages where those are defined.
TEST_P(FastCostmaps, TinyFramesWork) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> depth(0.5f, 30.0f), coin(0.0f, 1.0f);
  for (int rows = 1; rows <= 4; ++rows) {
    for (int cols = 1; cols <= 4; ++cols) {
      for (int trial = 0; trial < 4; ++trial) {
        cv::Mat d(rows, cols, CV_32FC1);
        for (auto it = d.begin<float>(); it != d.end<float>(); ++it) *it = coin(rng) < 0.3f ? std::nanf("") : depth(rng);
        PinholeCamera cam;
        cam.width = cols;
        cam.height = rows;
        cam.cx = cols / 2.0;
        cam.cy = rows / 2.0;
        cv::Mat clean, valid, edges, ref_edges, fl, ref_fl, n, nv;
        sanitizeDepth(d, DepthRange(), clean, valid);
        depthEdges(clean, 0.08, 0.16, edges);
        testing::depthEdges(clean, 0.08, 0.16, ref_edges);
        EXPECT_EQ(countDifferent(edges, ref_edges), 0) << rows << "x" << cols;
        for (bool border : {false, true}) {
          flatnessRaw(edges, valid, border, fl);
          testing::flatnessRaw(edges, valid, border, ref_fl);
          cv::Mat diff;
          cv::absdiff(fl, ref_fl, diff);
          double worst = 0;
          cv::minMaxLoc(diff, nullptr, &worst);
          EXPECT_LE(worst, 1e-4) << rows << "x" << cols << (border ? " border" : "");
        }
        surfaceNormalsWorld(clean, valid, cam, Eigen::Matrix3d::Identity(), 5, n, nv);
        ASSERT_EQ(n.size(), d.size());
        EXPECT_TRUE(cv::checkRange(n)) << rows << "x" << cols;
        EXPECT_EQ(cv::countNonZero(nv), rows < 3 || cols < 3 ? 0 : cv::countNonZero(nv));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, FastCostmaps, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& i) { return std::to_string(i.param) + "Threads"; });

}  // namespace
}  // namespace autoland
