// Stereo depth measured against exact depth (docs/stereo.md): per range bin, the share of pixels with a
// measurement and the distribution of |z_stereo - z_true| and of the disparity error; per class and per
// texture level, the share measured. Accumulates over frames; histograms, so memory stays constant.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/sensor/stereo.hpp>

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace autoland::sensor {

// A histogram of non-negative values on log-spaced bins, for quantiles.
class LogHistogram {
 public:
  void add(double v);
  double quantile(double q) const;  // NaN when empty
  std::uint64_t count() const { return n_; }
  static constexpr int kBins = 400;  // 1e-5 .. 1e3, 50 per decade, plus one bin below and one above
  using Bins = std::array<std::uint64_t, kBins + 2>;
  const Bins& bins() const { return bins_; }
  // Adds counts bin by bin: another histogram (a merge of shards) or one read back from a file.
  void addBins(const Bins& counts);

 private:
  Bins bins_{};
  std::uint64_t n_ = 0;
};

// Signed disparity error on -8 .. 8 px in steps of 1/32 px.
class ErrorHistogram {
 public:
  static constexpr int kBins = 512;
  static constexpr double kStep = 1.0 / 32.0;
  void add(double e);
  double robustSigma() const;  // 1.4826 x the median absolute error; NaN when empty
  double share(double lo, double hi) const;  // of the samples in [lo, hi)
  std::uint64_t count() const { return n_; }
  using Bins = std::array<std::uint64_t, kBins>;
  const Bins& bins() const { return bins_; }
  void addBins(const Bins& counts);  // as LogHistogram::addBins

 private:
  Bins bins_{};
  std::uint64_t n_ = 0;
};

struct RangeBin {
  double lo_m = 0, hi_m = 0;
  std::uint64_t truth = 0;     // pixels with exact depth in the bin
  std::uint64_t measured = 0;  // ... that the stereo depth measures
  LogHistogram abs_dz;         // |z_stereo - z_true| (m)
  ErrorHistogram dd;           // d_stereo - d_true away from depth edges (px)
};

struct StereoErrorStats {
  std::vector<RangeBin> bins;  // 0-5, 5-10, ..., 35-40, 40-60, 60+ m
  std::array<std::uint64_t, 16> class_truth{}, class_measured{};
  std::array<ErrorHistogram, 16> class_dd;
  // Share measured by the left image's grey standard deviation over the block (0..20 DN in 0.5 DN bins;
  // bin t holds [t / 2, (t + 1) / 2)), of the pixels a matcher could match: right of its left band of
  // band_px and inside the right image.
  std::array<std::uint64_t, 41> texture_truth{}, texture_measured{};
  std::array<std::uint64_t, 41> texture_off{}, texture_judged{};  // |dd| >= 0.5 px among measured, away from edges
  std::array<ErrorHistogram, 41> texture_dd;                       // disparity errors, away from edges
  ErrorHistogram dd_all;  // away from edges, every range
  std::uint64_t frames = 0;

  StereoErrorStats();
  // semantic and rgb may be empty. Pixels within edge_px of a depth step of more than 1 px of disparity
  // are left out of the disparity errors (they hold the mixed depths), not out of the shares.
  void add(const cv::Mat& depth_true_m, const cv::Mat& depth_stereo_m, const cv::Mat& semantic, const cv::Mat& rgb,
           const StereoRig& rig, const PinholeCamera& camera, int block_size = 5, int band_px = 32);
  // Adds another's counts (the same bins): statistics of disjoint frame sets merge exactly.
  StereoErrorStats& operator+=(const StereoErrorStats& other);
  std::string table() const;  // a text table, one line per range bin
};

// How well a per-pixel sigma_z predicts the stereo depth's error (docs/stereo.md, "Which sigma"): over the measured
// pixels away from depth edges, the share within 1, 2 and 3 sigma of the exact depth (a Gaussian's 68.3, 95.4
// and 99.7 %) and the median of |dz| / sigma (0.674), for two sigmas of the same form z^2 sigma_d / (f b):
//  - rig: one sigma_d for the whole image, as detect and the mission derive it from dataset.json;
//  - texture: sigma_d from the left image's grey standard deviation over the block (StereoModel's
//    sigma_d_by_texture), the quantity SGBM's matching cost follows (OpenCV's matcher does not give its costs).
class SigmaCalibration {
 public:
  struct Score {
    std::uint64_t judged = 0;
    std::array<std::uint64_t, 3> within{};  // |dz| <= 1, 2, 3 sigma
    LogHistogram ratio;                      // |dz| / sigma
    double share(int sigmas) const { return judged ? static_cast<double>(within[sigmas - 1]) / static_cast<double>(judged) : 0.0; }
  };
  Score rig, texture;
  // rgb may be empty (then texture stays empty).
  void add(const cv::Mat& depth_true_m, const cv::Mat& depth_stereo_m, const cv::Mat& rgb, const StereoRig& rig_geometry,
           const PinholeCamera& camera, double sigma_d_px, const StereoModel& model = {});
};

}  // namespace autoland::sensor
