#include <autoland/sensor/stereo_error.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <limits>

namespace autoland::sensor {

void LogHistogram::add(double v) {
  if (!std::isfinite(v) || v < 0.0) return;
  int b = 0;
  if (v >= 1e-5) b = 1 + static_cast<int>(std::floor((std::log10(v) + 5.0) * 50.0));
  if (b > kBins + 1) b = kBins + 1;
  ++bins_[b];
  ++n_;
}

namespace {

// Adds counts bin by bin to a histogram's bins and its total.
template <std::size_t N>
void addCounts(std::array<std::uint64_t, N>& bins, std::uint64_t& total, const std::array<std::uint64_t, N>& counts) {
  for (std::size_t b = 0; b < N; ++b) {
    bins[b] += counts[b];
    total += counts[b];
  }
}

// The pixels whose matching block spans true disparities more than 1 px apart (CV_8UC1, 255): the mixed
// depths of an edge, left out of the disparity error's statistics.
cv::Mat disparityEdges(const cv::Mat& d_true, int block_size) {
  const int r = block_size / 2;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1));
  cv::Mat d_max, d_min, edges;
  cv::dilate(d_true, d_max, kernel);
  cv::erode(d_true, d_min, kernel);
  cv::compare(d_max - d_min, 1.0, edges, cv::CMP_GT);
  return edges;
}

}  // namespace

void LogHistogram::addBins(const Bins& counts) { addCounts(bins_, n_, counts); }

double LogHistogram::quantile(double q) const {
  if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
  const double target = q * static_cast<double>(n_);
  double seen = 0;
  for (int b = 0; b < kBins + 2; ++b) {
    seen += static_cast<double>(bins_[b]);
    if (seen >= target) {
      if (b == 0) return 0.0;
      return std::pow(10.0, (b - 0.5) / 50.0 - 5.0);  // the bin's centre (log)
    }
  }
  return 1e3;
}

void ErrorHistogram::add(double e) {
  if (!std::isfinite(e)) return;
  int b = static_cast<int>(std::floor(e / kStep)) + kBins / 2;
  b = std::max(0, std::min(kBins - 1, b));
  ++bins_[b];
  ++n_;
}

void ErrorHistogram::addBins(const Bins& counts) { addCounts(bins_, n_, counts); }

double ErrorHistogram::robustSigma() const {
  if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // Median of |e|: fold the bins around zero.
  std::array<std::uint64_t, kBins / 2> folded{};
  for (int b = 0; b < kBins; ++b) {
    const int f = b >= kBins / 2 ? b - kBins / 2 : kBins / 2 - 1 - b;
    folded[f] += bins_[b];
  }
  const double half = 0.5 * static_cast<double>(n_);
  double seen = 0;
  for (int f = 0; f < kBins / 2; ++f) {
    const double before = seen;
    seen += static_cast<double>(folded[f]);
    if (seen >= half) {
      const double within = folded[f] ? (half - before) / static_cast<double>(folded[f]) : 0.5;
      return 1.4826 * (f + within) * kStep;
    }
  }
  return 1.4826 * (kBins / 2) * kStep;
}

double ErrorHistogram::share(double lo, double hi) const {
  if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
  std::uint64_t in = 0;
  for (int b = 0; b < kBins; ++b) {
    const double centre = (b - kBins / 2 + 0.5) * kStep;
    if (centre >= lo && centre < hi) in += bins_[b];
  }
  return static_cast<double>(in) / static_cast<double>(n_);
}

StereoErrorStats& StereoErrorStats::operator+=(const StereoErrorStats& o) {
  if (o.bins.size() != bins.size()) throw std::invalid_argument("StereoErrorStats: range bins differ");
  for (std::size_t i = 0; i < bins.size(); ++i) {
    if (o.bins[i].lo_m != bins[i].lo_m) throw std::invalid_argument("StereoErrorStats: range bins differ");
    bins[i].truth += o.bins[i].truth;
    bins[i].measured += o.bins[i].measured;
    bins[i].abs_dz.addBins(o.bins[i].abs_dz.bins());
    bins[i].dd.addBins(o.bins[i].dd.bins());
  }
  const auto sum = [](auto& a, const auto& b) {
    for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
  };
  sum(class_truth, o.class_truth);
  sum(class_measured, o.class_measured);
  sum(texture_truth, o.texture_truth);
  sum(texture_measured, o.texture_measured);
  sum(texture_off, o.texture_off);
  sum(texture_judged, o.texture_judged);
  for (std::size_t i = 0; i < class_dd.size(); ++i) class_dd[i].addBins(o.class_dd[i].bins());
  for (std::size_t i = 0; i < texture_dd.size(); ++i) texture_dd[i].addBins(o.texture_dd[i].bins());
  dd_all.addBins(o.dd_all.bins());
  frames += o.frames;
  return *this;
}

StereoErrorStats::StereoErrorStats() {
  const double edges[] = {0, 5, 10, 15, 20, 25, 30, 35, 40, 60, std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i + 1 < sizeof(edges) / sizeof(edges[0]); ++i) {
    RangeBin b;
    b.lo_m = edges[i];
    b.hi_m = edges[i + 1];
    bins.push_back(b);
  }
}

void StereoErrorStats::add(const cv::Mat& z_true, const cv::Mat& z_st, const cv::Mat& semantic, const cv::Mat& rgb, const StereoRig& rig,
                           const PinholeCamera& camera, int block_size, int band_px) {
  CV_Assert(z_true.type() == CV_32FC1 && z_st.type() == CV_32FC1 && z_true.size() == z_st.size());
  ++frames;
  const double fb = rig.fb(camera);
  const cv::Mat d_true = depthToDisparity(z_true, rig, camera);
  const cv::Mat edges = disparityEdges(d_true, block_size);
  const cv::Mat texture = rgb.empty() ? cv::Mat() : localTexture(rgb, block_size);
  for (int v = 0; v < z_true.rows; ++v) {
    for (int u = 0; u < z_true.cols; ++u) {
      const double zt = z_true.at<float>(v, u);
      if (!(zt > 0.0) || !std::isfinite(zt)) continue;
      const double zs = z_st.at<float>(v, u);
      const bool measured = zs > 0.0 && std::isfinite(zs);
      const bool edge = edges.at<unsigned char>(v, u) != 0;
      std::size_t bi = 0;
      while (bi + 1 < bins.size() && zt >= bins[bi].hi_m) ++bi;
      RangeBin& b = bins[bi];
      ++b.truth;
      const int cls = semantic.empty() ? 15 : std::min(15, static_cast<int>(semantic.at<unsigned char>(v, u)));
      ++class_truth[cls];
      int t = -1;
      const bool matchable = u >= band_px && u - d_true.at<float>(v, u) >= 0.0f;
      if (!texture.empty() && matchable) {
        t = std::min(40, static_cast<int>(texture.at<float>(v, u) * 2.0f));
        ++texture_truth[t];
        if (measured) ++texture_measured[t];
      }
      if (!measured) continue;
      ++b.measured;
      ++class_measured[cls];
      b.abs_dz.add(std::fabs(zs - zt));
      if (!edge) {
        const double dd = fb / zs - fb / zt;
        b.dd.add(dd);
        class_dd[cls].add(dd);
        dd_all.add(dd);
        if (t >= 0) {
          ++texture_judged[t];
          texture_dd[t].add(dd);
          if (std::fabs(dd) >= 0.5) ++texture_off[t];
        }
      }
    }
  }
}

std::string StereoErrorStats::table() const {
  std::string out = "range m     truth px   measured  median|dz| m  p90|dz| m  sigma_d px  |dd|<0.5px\n";
  char line[200];
  for (const RangeBin& b : bins) {
    if (b.truth == 0) continue;
    std::snprintf(line, sizeof(line), "%5.0f-%-5.0f %10llu   %6.1f %%  %11.3f  %9.3f  %10.3f  %8.1f %%\n", b.lo_m,
                  std::isfinite(b.hi_m) ? b.hi_m : 999.0, static_cast<unsigned long long>(b.truth),
                  100.0 * static_cast<double>(b.measured) / static_cast<double>(b.truth), b.abs_dz.quantile(0.5), b.abs_dz.quantile(0.9),
                  b.dd.robustSigma(), 100.0 * b.dd.share(-0.5, 0.5));
    out += line;
  }
  return out;
}

void SigmaCalibration::add(const cv::Mat& z_true, const cv::Mat& z_st, const cv::Mat& rgb, const StereoRig& rig_geometry,
                           const PinholeCamera& camera, double sigma_d_px, const StereoModel& model) {
  CV_Assert(z_true.type() == CV_32FC1 && z_st.type() == CV_32FC1 && z_true.size() == z_st.size());
  const double fb = rig_geometry.fb(camera);
  const cv::Mat d_true = depthToDisparity(z_true, rig_geometry, camera);
  const cv::Mat edges = disparityEdges(d_true, model.block_size);
  const cv::Mat tex = rgb.empty() ? cv::Mat() : localTexture(rgb, model.block_size);
  const auto score = [](Score& s, double err, double sigma) {
    ++s.judged;
    for (int k = 0; k < 3; ++k) s.within[k] += err <= (k + 1) * sigma;
    s.ratio.add(err / sigma);
  };
  for (int v = 0; v < z_true.rows; ++v) {
    for (int u = 0; u < z_true.cols; ++u) {
      const double zt = z_true.at<float>(v, u), zs = z_st.at<float>(v, u);
      if (!(zt > 0.0) || !std::isfinite(zt) || !(zs > 0.0) || !std::isfinite(zs)) continue;
      if (edges.at<unsigned char>(v, u)) continue;  // the mixed depths of an edge
      const double err = std::fabs(zs - zt), z2 = zs * zs / fb;           // sigma from the measured depth, as a detector has it
      score(rig, err, z2 * sigma_d_px);
      if (!tex.empty()) score(texture, err, z2 * model.atTexture(model.sigma_d_by_texture, tex.at<float>(v, u)));
    }
  }
}

}  // namespace autoland::sensor
