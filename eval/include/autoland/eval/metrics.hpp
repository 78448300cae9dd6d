// The evaluation's metrics as plain functions, so that each can be checked on hand-made inputs: how a site
// stands against the ground-truth map, top-k safe rates of a ranked list, precision-recall of a per-pixel
// decision map against the ground-truth mask, quantiles and percentile-bootstrap intervals.
#pragma once

#include <autoland/eval/truth.hpp>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace autoland::eval {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One site against the ground truth.
struct SiteTruth {
  bool on_surface = false;  // on a judged cell with a surface, |z error| <= the tolerance
  bool safe = false;        // on_surface and the cell is landable
  bool debris = false;      // the cell's top surface is Rocks or Houses (mission relevance), safe or not
  double z_error_m = kNaN;  // site z minus the top-surface height of its cell; NaN off the judged map
};
SiteTruth judgeSite(const LandabilityMap& map, const Eigen::Vector3d& p_W, double surface_tolerance_m = 0.10);

// Share of the first min(k, n) entries that are true (precision at k of a best-first list); NaN when the
// list is empty.
double topKRate(const std::vector<bool>& safe_best_first, int k);

// Scores of a decision map in kBins equal bins over [0, 1], split by the ground-truth mask.
struct ScoreHistogram {
  static constexpr int kBins = 100;
  std::array<std::uint64_t, kBins> positive{};
  std::array<std::uint64_t, kBins> negative{};
  // Counts the pixels where `valid` is non-zero (every pixel when it is empty); `truth` non-zero =
  // landable. score: CV_32FC1 in [0, 1] (values outside are clamped, NaN skipped).
  void add(const cv::Mat& score, const cv::Mat& truth, const cv::Mat& valid = cv::Mat());
  ScoreHistogram& operator+=(const ScoreHistogram& other);
  std::uint64_t positives() const;
  std::uint64_t total() const;
};

struct PrPoint {
  double threshold = 0;  // a pixel is called landable when its score >= threshold (the bin's lower edge)
  double precision = 0;
  double recall = 0;
};
// One point per non-empty bin, from the highest threshold down (each is a distinct operating point).
std::vector<PrPoint> prCurve(const ScoreHistogram& h);
// Sum over the curve of (recall step) x precision; NaN when there are no positives.
double averagePrecision(const ScoreHistogram& h);

// Linear-interpolation quantile of the finite values (q in [0, 1]); NaN when there are none.
double quantile(std::vector<double> values, double q);

// A value with its percentile-bootstrap interval and the number of samples it stands on.
struct Interval {
  double value = kNaN;
  double lo = kNaN;
  double hi = kNaN;
  int n = 0;
};
// The share successes / n with its Wilson score interval at `level` (two-sided): the interval for a rate near 0 or 1
// that a bootstrap cannot give (all successes resample to all successes). n = 0: all NaN. std::invalid_argument
// unless 0 <= successes <= n and 0 < level < 1.
Interval wilsonInterval(int successes, int n, double level = 0.95);
// Mean of the finite values, with a `level` percentile-bootstrap interval from `resamples` resamples
// drawn with a seeded generator (same inputs and seed, same interval). n = 0: all NaN.
Interval bootstrapMean(const std::vector<double>& values, int resamples = 1000, std::uint64_t seed = 1,
                       double level = 0.95);
// Average precision of the summed histograms, with the interval from resampling the frames. A resample
// without any landable pixel has no AP and is left out of the interval (n stays the number of frames).
Interval bootstrapAp(const std::vector<ScoreHistogram>& frames, int resamples = 1000, std::uint64_t seed = 1,
                     double level = 0.95);
// The same over histograms held elsewhere (the evaluation's per-frame rows), without copying them.
Interval bootstrapAp(const std::vector<const ScoreHistogram*>& frames, int resamples = 1000, std::uint64_t seed = 1,
                     double level = 0.95);

}  // namespace autoland::eval
