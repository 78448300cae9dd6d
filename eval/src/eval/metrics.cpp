#include <autoland/base/rng.hpp>
#include <autoland/core/classes.hpp>
#include <autoland/eval/metrics.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autoland::eval {

SiteTruth judgeSite(const LandabilityMap& map, const Eigen::Vector3d& p_W, double tol) {
  SiteTruth t;
  int c = 0, r = 0;
  if (!p_W.allFinite() || !map.cellOf(p_W.x(), p_W.y(), &c, &r) || !map.judgedCell(c, r)) return t;
  const float h = map.height.at<float>(r, c);
  if (!std::isfinite(h)) return t;
  t.z_error_m = p_W.z() - h;
  const unsigned char cls = map.semantic.at<unsigned char>(r, c);
  t.debris = cls == static_cast<unsigned char>(SemanticClass::kRocks) || cls == static_cast<unsigned char>(SemanticClass::kHouses);
  t.on_surface = std::fabs(t.z_error_m) <= tol;
  t.safe = t.on_surface && map.landable.at<unsigned char>(r, c) != 0;
  return t;
}

double topKRate(const std::vector<bool>& safe, int k) {
  if (k < 1) throw std::invalid_argument("topKRate: k must be >= 1");
  const std::size_t n = std::min<std::size_t>(safe.size(), static_cast<std::size_t>(k));
  if (n == 0) return kNaN;
  return static_cast<double>(std::count(safe.begin(), safe.begin() + static_cast<std::ptrdiff_t>(n), true)) /
         static_cast<double>(n);
}

void ScoreHistogram::add(const cv::Mat& score, const cv::Mat& truth, const cv::Mat& valid) {
  if (score.type() != CV_32FC1 || truth.type() != CV_8UC1 || truth.size() != score.size() ||
      (!valid.empty() && (valid.type() != CV_8UC1 || valid.size() != score.size()))) {
    throw std::invalid_argument("ScoreHistogram::add: score CV_32FC1, truth and valid CV_8UC1 of one size");
  }
  for (int v = 0; v < score.rows; ++v) {
    const float* s = score.ptr<float>(v);
    const unsigned char* t = truth.ptr<unsigned char>(v);
    const unsigned char* ok = valid.empty() ? nullptr : valid.ptr<unsigned char>(v);
    for (int u = 0; u < score.cols; ++u) {
      if ((ok && !ok[u]) || std::isnan(s[u])) continue;
      const float x = std::min(std::max(s[u], 0.0f), 1.0f);  // before the cast: inf and huge values are safe
      const int bin = std::min(kBins - 1, static_cast<int>(x * kBins));
      ++(t[u] ? positive : negative)[bin];
    }
  }
}

ScoreHistogram& ScoreHistogram::operator+=(const ScoreHistogram& o) {
  for (int i = 0; i < kBins; ++i) {
    positive[i] += o.positive[i];
    negative[i] += o.negative[i];
  }
  return *this;
}

std::uint64_t ScoreHistogram::positives() const {
  std::uint64_t n = 0;
  for (auto c : positive) n += c;
  return n;
}

std::uint64_t ScoreHistogram::total() const {
  std::uint64_t n = positives();
  for (auto c : negative) n += c;
  return n;
}

std::vector<PrPoint> prCurve(const ScoreHistogram& h) {
  std::vector<PrPoint> curve;
  const double P = static_cast<double>(h.positives());
  std::uint64_t tp = 0, fp = 0;
  for (int i = ScoreHistogram::kBins - 1; i >= 0; --i) {
    if (h.positive[i] + h.negative[i] == 0) continue;  // same operating point as the bin above
    tp += h.positive[i];
    fp += h.negative[i];
    PrPoint p;
    p.threshold = static_cast<double>(i) / ScoreHistogram::kBins;
    p.precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
    p.recall = P > 0 ? static_cast<double>(tp) / P : 0.0;
    curve.push_back(p);
  }
  return curve;
}

double averagePrecision(const ScoreHistogram& h) {
  if (h.positives() == 0) return kNaN;
  double ap = 0.0, prev_recall = 0.0;
  for (const PrPoint& p : prCurve(h)) {
    ap += (p.recall - prev_recall) * p.precision;
    prev_recall = p.recall;
  }
  return ap;
}

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

namespace {

void checkBootstrap(int resamples, double level) {
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples must be >= 1");
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("bootstrap: level must be in (0, 1)");
}

// Percentile interval of resampled statistics; `stat` gets the drawn indices (and is called from several
// threads at once). Resample b takes draws b n .. (b + 1) n - 1 of one SplitMix64 stream from `seed`:
// each resample jumps to its part, so they run in parallel and give what one thread drawing them in
// order gives.
template <class Stat>
Interval percentileBootstrap(double value, std::size_t n, int resamples, std::uint64_t seed, double level,
                             Stat stat) {
  Interval out;
  out.value = value;
  out.n = static_cast<int>(n);
  if (n == 0) return out;
  std::vector<double> stats(static_cast<std::size_t>(resamples));
  tbb::parallel_for(tbb::blocked_range<int>(0, resamples, 8), [&](const tbb::blocked_range<int>& range) {
    std::vector<std::size_t> idx(n);
    for (int b = range.begin(); b < range.end(); ++b) {
      SplitMix64 rng(seed);
      rng.discard(static_cast<std::uint64_t>(b) * n);
      for (auto& i : idx) i = static_cast<std::size_t>(rng.next() % n);
      stats[static_cast<std::size_t>(b)] = stat(idx);
    }
  });
  out.lo = quantile(stats, (1.0 - level) / 2.0);
  out.hi = quantile(stats, 1.0 - (1.0 - level) / 2.0);
  return out;
}

}  // namespace

Interval bootstrapMean(const std::vector<double>& values, int resamples, std::uint64_t seed, double level) {
  checkBootstrap(resamples, level);
  std::vector<double> v;
  for (double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  double mean = kNaN;
  if (!v.empty()) {
    mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
  }
  return percentileBootstrap(mean, v.size(), resamples, seed, level, [&](const std::vector<std::size_t>& idx) {
    double s = 0.0;
    for (auto i : idx) s += v[i];
    return s / static_cast<double>(idx.size());
  });
}

Interval bootstrapAp(const std::vector<ScoreHistogram>& frames, int resamples, std::uint64_t seed, double level) {
  std::vector<const ScoreHistogram*> p;
  p.reserve(frames.size());
  for (const auto& f : frames) p.push_back(&f);
  return bootstrapAp(p, resamples, seed, level);
}

Interval bootstrapAp(const std::vector<const ScoreHistogram*>& frames, int resamples, std::uint64_t seed, double level) {
  checkBootstrap(resamples, level);
  ScoreHistogram all;
  for (const auto* f : frames) all += *f;
  Interval out;
  out.value = averagePrecision(all);
  out.n = static_cast<int>(frames.size());
  const std::size_t n = frames.size();
  if (n == 0) return out;
  // The draws of percentileBootstrap (resample after resample, n indices each, from one stream), summed
  // as multiplicities: resample r's histogram is the sum over frames of count(r, i) x frame i. A group of
  // resamples goes over the frames once, each frame's histogram staying in cache while every resample of
  // the group takes its share, instead of one random 1.6 kB read per draw. Integer sums: the same
  // histograms, the same AP, whatever the order.
  constexpr int kGroup = 16;
  std::vector<double> stats(static_cast<std::size_t>(resamples));
  const int groups = (resamples + kGroup - 1) / kGroup;
  tbb::parallel_for(0, groups, [&](int group) {
    const int b0 = group * kGroup, g = std::min(kGroup, resamples - b0);
    std::vector<std::uint32_t> counts(n * kGroup, 0u);  // [frame][resample of the group]
    SplitMix64 rng(seed);
    rng.discard(static_cast<std::uint64_t>(b0) * n);  // the group's part of the stream
    for (int r = 0; r < g; ++r) {
      for (std::size_t k = 0; k < n; ++k) ++counts[static_cast<std::size_t>(rng.next() % n) * kGroup + r];
    }
    std::vector<ScoreHistogram> acc(kGroup);
    for (std::size_t i = 0; i < n; ++i) {
      const ScoreHistogram& h = *frames[i];
      const std::uint32_t* w = &counts[i * kGroup];
      for (int r = 0; r < g; ++r) {
        if (w[r] == 0) continue;
        const std::uint64_t m = w[r];
        for (int j = 0; j < ScoreHistogram::kBins; ++j) {
          acc[r].positive[j] += m * h.positive[j];
          acc[r].negative[j] += m * h.negative[j];
        }
      }
    }
    for (int r = 0; r < g; ++r) stats[static_cast<std::size_t>(b0 + r)] = averagePrecision(acc[r]);
  });
  // A resample without any landable pixel has no AP: quantile() leaves it out.
  out.lo = quantile(stats, (1.0 - level) / 2.0);
  out.hi = quantile(stats, 1.0 - (1.0 - level) / 2.0);
  return out;
}

Interval wilsonInterval(int successes, int n, double level) {
  if (n < 0 || successes < 0 || successes > n || !(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("wilsonInterval: needs 0 <= successes <= n and a level in (0, 1)");
  }
  Interval out;
  out.n = n;
  if (n == 0) return out;
  // The standard normal quantile of (1 + level) / 2: erfc(z / sqrt 2) = 1 - level, by bisection.
  double lo = 0.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > 1.0 - level ? lo : hi) = mid;
  }
  const double z = 0.5 * (lo + hi), z2 = z * z, p = static_cast<double>(successes) / n;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  out.value = p;
  out.lo = std::max(0.0, centre - half);
  out.hi = std::min(1.0, centre + half);
  return out;
}

}  // namespace autoland::eval
