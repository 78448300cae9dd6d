#include <autoland/sensor/stereo.hpp>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>
#include <string>

namespace autoland::sensor {

void StereoRig::validate() const {
  if (!std::isfinite(baseline_m) || baseline_m <= 0.0 || baseline_m > kMaxBaselineM) {
    throw std::invalid_argument("--baseline-m must be above 0 and at most " + std::to_string(kMaxBaselineM).substr(0, 3) +
                                " m, got " + std::to_string(baseline_m));
  }
}

void SgbmSettings::validate() const {
  if (num_disparities < 16 || num_disparities % 16 != 0 || num_disparities > 1024) {
    throw std::invalid_argument("SGBM num_disparities must be a multiple of 16 from 16 to 1024, got " + std::to_string(num_disparities));
  }
  if (block_size < 1 || block_size % 2 == 0 || block_size > 11) {
    throw std::invalid_argument("SGBM block_size must be odd, 1 to 11, got " + std::to_string(block_size));
  }
  if (uniqueness_ratio < 0 || uniqueness_ratio > 100) throw std::invalid_argument("SGBM uniqueness_ratio must be 0 to 100");
  if (speckle_window_px < 0 || speckle_range_px < 0) throw std::invalid_argument("SGBM speckle settings must not be negative");
  if (!(image_noise_dn >= 0.0 && image_noise_dn <= 50.0)) throw std::invalid_argument("SGBM image_noise_dn must be 0 to 50");
}

SgbmSettings SgbmSettings::forRig(const StereoRig& rig, const PinholeCamera& camera, double nearest_m) {
  rig.validate();
  if (!(nearest_m > 0.0)) throw std::invalid_argument("the nearest range must be positive");
  SgbmSettings s;
  // The nearest point's planar depth: at the image's corner a point at range r has z = r cos(theta).
  const double tan_x = std::max(camera.cx, camera.width - 1 - camera.cx) / camera.fx;
  const double tan_y = std::max(camera.cy, camera.height - 1 - camera.cy) / camera.fy;
  const double cos_corner = 1.0 / std::sqrt(1.0 + tan_x * tan_x + tan_y * tan_y);
  const double d_max = rig.disparityPx(nearest_m * cos_corner, camera) + 1.0;  // +1: room for the sub-pixel fit
  s.num_disparities = std::max(16, static_cast<int>(std::ceil(d_max / 16.0)) * 16);
  if (s.num_disparities > 1024) {
    throw std::invalid_argument("the rig needs " + std::to_string(s.num_disparities) +
                                " disparities at the nearest range (more than SGBM's 1024): a shorter baseline or a larger clearance");
  }
  return s;
}

namespace {

cv::Mat greyWithNoise(const cv::Mat& rgb, double sigma_dn, std::uint64_t seed) {
  cv::Mat grey;
  if (rgb.type() == CV_8UC3) {
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  } else if (rgb.type() == CV_8UC1) {
    grey = rgb.clone();
  } else {
    throw std::invalid_argument("stereo images must be 8-bit RGB or grey");
  }
  if (sigma_dn <= 0.0) return grey;
  cv::Mat noise(grey.size(), CV_32FC1);
  cv::RNG rng(seed ? seed : 1);  // OpenCV's generator: the same numbers on every platform
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma_dn);
  cv::Mat g32;
  grey.convertTo(g32, CV_32FC1);
  g32 += noise;
  g32.convertTo(grey, CV_8UC1);  // rounds and saturates
  return grey;
}

// A field uniform on [0, 1] per pixel, smooth over blob_px: box-filtered white noise, renormalised to a
// standard normal and mapped through its distribution function.
cv::Mat smoothUniform(cv::Size size, int blob_px, std::uint64_t seed) {
  cv::Mat white(size, CV_32FC1), smooth;
  cv::RNG rng(seed ? seed : 1);
  rng.fill(white, cv::RNG::NORMAL, 0.0, static_cast<double>(blob_px));  // box mean of blob^2 draws: sigma 1
  cv::boxFilter(white, smooth, CV_32F, cv::Size(blob_px, blob_px), cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  // The normal distribution function through a table on [-6, 6] (an erfc per pixel costs more than the rest).
  static const std::vector<float> table = [] {
    std::vector<float> t(4097);
    for (int i = 0; i <= 4096; ++i) t[i] = static_cast<float>(0.5 * std::erfc(-(-6.0 + 12.0 * i / 4096.0) / std::sqrt(2.0)));
    return t;
  }();
  for (int v = 0; v < smooth.rows; ++v) {
    float* p = smooth.ptr<float>(v);
    for (int u = 0; u < smooth.cols; ++u) {
      const float x = std::min(6.0f, std::max(-6.0f, p[u]));
      p[u] = table[static_cast<int>((x + 6.0f) * (4096.0f / 12.0f) + 0.5f)];
    }
  }
  return smooth;
}

}  // namespace

cv::Mat matchSgbm(const cv::Mat& left_rgb, const cv::Mat& right_rgb, const SgbmSettings& s, std::uint64_t seed) {
  s.validate();
  if (left_rgb.empty() || left_rgb.size() != right_rgb.size() || left_rgb.type() != right_rgb.type()) {
    throw std::invalid_argument("the stereo pair must be two images of the same size and type");
  }
  const cv::Mat left = greyWithNoise(left_rgb, s.image_noise_dn, seed * 2 + 1);
  const cv::Mat right = greyWithNoise(right_rgb, s.image_noise_dn, seed * 2 + 2);
    // P1, P2: a quarter of OpenCV's suggested smoothness penalties for one channel (measured: sub-pixel
  // error 0.21 px instead of 0.30 px on rendered textured views; docs/stereo.md).
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, s.num_disparities, s.block_size, s.p1(), s.p2(), s.disp12_max_diff_px,
                                                        63, s.uniqueness_ratio, s.speckle_window_px, s.speckle_range_px,
                                                        cv::StereoSGBM::MODE_SGBM);
  cv::Mat disp16;
  sgbm->compute(left, right, disp16);  // CV_16S, 16 x disparity; invalid < 0
  if (s.wls) {
    cv::Ptr<cv::StereoMatcher> right_matcher = cv::ximgproc::createRightMatcher(sgbm);
    cv::Mat disp16_right, filtered;
    right_matcher->compute(right, left, disp16_right);
    cv::Ptr<cv::ximgproc::DisparityWLSFilter> wls = cv::ximgproc::createDisparityWLSFilter(sgbm);
    wls->setLambda(8000.0);
    wls->setSigmaColor(1.5);
    wls->filter(disp16, left, filtered, disp16_right);
    // The filter fills every hole; only the pixels it is confident about are kept (its confidence map is
    // 0..255; 128 measured best: median |dz| 0.73 m against SGBM's 1.04 m on the demo's views).
    const cv::Mat confidence = wls->getConfidenceMap();
    filtered.setTo(-16, confidence < s.wls_min_confidence);
    disp16 = filtered;
  }
  cv::Mat disp;
  disp16.convertTo(disp, CV_32FC1, 1.0 / 16.0);
  disp.setTo(0.0f, disp16 <= 0);
  return disp;
}

cv::Mat disparityToDepth(const cv::Mat& d, const StereoRig& rig, const PinholeCamera& camera) {
  CV_Assert(d.type() == CV_32FC1);
  const float fb = static_cast<float>(rig.fb(camera));
  cv::Mat z(d.size(), CV_32FC1);
  for (int v = 0; v < d.rows; ++v) {
    const float* in = d.ptr<float>(v);
    float* out = z.ptr<float>(v);
    for (int u = 0; u < d.cols; ++u) out[u] = in[u] > 0.0f && std::isfinite(in[u]) ? fb / in[u] : 0.0f;
  }
  return z;
}

cv::Mat depthToDisparity(const cv::Mat& z, const StereoRig& rig, const PinholeCamera& camera) {
  return disparityToDepth(z, rig, camera);  // the same map both ways: d = f b / z, z = f b / d
}

void StereoModel::validate() const {
  if (!(sigma_d_px >= 0.0 && sigma_d_px < 10.0)) throw std::invalid_argument("stereo model sigma_d_px must be 0 to 10");
  if (!(quantum_px >= 0.0 && quantum_px <= 1.0)) throw std::invalid_argument("stereo model quantum_px must be 0 to 1");
  if (texture_dn.empty() || texture_dn.size() != measured_share.size() || texture_dn.size() != wrong_share.size() ||
      texture_dn.size() != sigma_d_by_texture.size()) {
    throw std::invalid_argument("stereo model texture tables must have one share per texture level");
  }
  for (std::size_t i = 0; i < texture_dn.size(); ++i) {
    if ((i > 0 && !(texture_dn[i] > texture_dn[i - 1])) || !(measured_share[i] >= 0 && measured_share[i] <= 1) ||
        !(wrong_share[i] >= 0 && wrong_share[i] <= 1) || !(sigma_d_by_texture[i] >= 0 && sigma_d_by_texture[i] < 10)) {
      throw std::invalid_argument("stereo model texture levels must ascend and shares lie in [0, 1]");
    }
  }
  if (!(pixel_locking >= 0.0 && pixel_locking <= 1.0)) throw std::invalid_argument("stereo model pixel_locking must be 0 to 1");
  if (!(sigma_wrong_px >= 0.0 && sigma_wrong_px < 32.0)) throw std::invalid_argument("stereo model sigma_wrong_px must be 0 to 32");
  if (blob_px < 1 || blob_px > 101) throw std::invalid_argument("stereo model blob_px must be 1 to 101");
  if (block_size < 1 || block_size % 2 == 0 || block_size > 11) throw std::invalid_argument("stereo model block_size must be odd, 1 to 11");
  if (edge_px < 0 || edge_px > 10) throw std::invalid_argument("stereo model edge_px must be 0 to 10");
}

double StereoModel::atTexture(const std::vector<double>& table, double t) const {
  if (t <= texture_dn.front()) return table.front();
  for (std::size_t i = 1; i < texture_dn.size(); ++i) {
    if (t < texture_dn[i]) {
      const double a = (t - texture_dn[i - 1]) / (texture_dn[i] - texture_dn[i - 1]);
      return table[i - 1] + a * (table[i] - table[i - 1]);
    }
  }
  return table.back();
}

StereoModel StereoModel::forSettings(const SgbmSettings& s) {
  StereoModel m;
  m.block_size = s.block_size;
  m.num_disparities = s.num_disparities;
  m.edge_px = s.block_size / 2;
  return m;
}

cv::Mat localTexture(const cv::Mat& rgb, int block_size) {
  cv::Mat grey, g;
  if (rgb.channels() == 3) {
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  } else {
    grey = rgb;
  }
  grey.convertTo(g, CV_32FC1);
  cv::Mat mean, mean2;
  const cv::Size k(block_size, block_size);
  cv::boxFilter(g, mean, CV_32F, k, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  cv::boxFilter(g.mul(g), mean2, CV_32F, k, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  cv::Mat var = mean2 - mean.mul(mean);
  cv::max(var, 0.0, var);
  cv::Mat sd;
  cv::sqrt(var, sd);
  return sd;
}

cv::Mat modelDisparity(const cv::Mat& depth_true_m, const cv::Mat& left_rgb, const cv::Mat& visible_right, const StereoRig& rig,
                       const PinholeCamera& camera, const StereoModel& m, std::uint64_t seed) {
  m.validate();
  CV_Assert(depth_true_m.type() == CV_32FC1 && visible_right.type() == CV_8UC1 && visible_right.size() == depth_true_m.size());
  const cv::Mat d_true = depthToDisparity(depth_true_m, rig, camera);
  // Mixed depths: within edge_px of a step, the block is dominated by the nearer surface.
  cv::Mat d = d_true.clone();
  if (m.edge_px > 0) {
    cv::Mat d_max;
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * m.edge_px + 1, 2 * m.edge_px + 1));
    cv::dilate(d_true, d_max, kernel);
    for (int v = 0; v < d.rows; ++v) {
      const float* mx = d_max.ptr<float>(v);
      float* o = d.ptr<float>(v);
      for (int u = 0; u < d.cols; ++u) {
        if (mx[u] - o[u] > m.edge_step_px) o[u] = mx[u];
      }
    }
  }
  // Matching noise, correlated over the block: white noise box-filtered to a unit field, scaled per pixel
  // by the sigma of its texture below (or sigma_d_px without a left image).
  cv::Mat unit_noise(d.size(), CV_32FC1);
  {
    cv::Mat white(d.size(), CV_32FC1);
    cv::RNG rng(seed ? seed : 1);
    rng.fill(white, cv::RNG::NORMAL, 0.0, static_cast<double>(m.block_size));
    cv::boxFilter(white, unit_noise, CV_32F, cv::Size(m.block_size, m.block_size), cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  }
  // Where SGBM fails or goes wrong depends on the texture; its holes and mismatches come in blobs, so
  // the draws come from smooth random fields of blob_px.
  const cv::Mat texture = left_rgb.empty() ? cv::Mat() : localTexture(left_rgb, m.block_size);
  const cv::Mat keep = smoothUniform(d.size(), m.blob_px, seed * 3 + 11);
  const cv::Mat wrong = smoothUniform(d.size(), m.blob_px, seed * 3 + 12);
  cv::Mat wrong_error(d.size(), CV_32FC1);
  {
    cv::Mat white(d.size(), CV_32FC1);
    cv::RNG rng(seed * 3 + 13);
    rng.fill(white, cv::RNG::NORMAL, 0.0, m.sigma_wrong_px * m.blob_px);
    cv::boxFilter(white, wrong_error, CV_32F, cv::Size(m.blob_px, m.blob_px), cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  }
  auto share = [&](const std::vector<double>& table, double t) { return m.atTexture(table, t); };
  for (int v = 0; v < d.rows; ++v) {
    float* o = d.ptr<float>(v);
    const float* dt = d_true.ptr<float>(v);
    const unsigned char* vis = visible_right.ptr<unsigned char>(v);
    const float* tex = texture.empty() ? nullptr : texture.ptr<float>(v);
    const float* k = keep.ptr<float>(v);
    const float* w = wrong.ptr<float>(v);
    const float* we = wrong_error.ptr<float>(v);
    for (int u = 0; u < d.cols; ++u) {
      bool ok = dt[u] > 0.0f && vis[u] != 0 && u >= m.num_disparities && u - dt[u] >= 0.0f;
      if (ok) {
        const double s = std::sin(M_PI * dt[u]);
        const double lock = 1.0 - m.pixel_locking + 2.0 * m.pixel_locking * s * s;
        o[u] += unit_noise.at<float>(v, u) * static_cast<float>(lock * (tex ? share(m.sigma_d_by_texture, tex[u]) : m.sigma_d_px));
      }
      if (ok && tex) {
        ok = k[u] < share(m.measured_share, tex[u]);
        // A wrong one is off by half a pixel or more, as the table counts them.
        if (ok && w[u] < share(m.wrong_share, tex[u])) o[u] += we[u] + std::copysign(0.5f, we[u]);
      }
      if (ok && m.quantum_px > 0.0) o[u] = static_cast<float>(std::round(o[u] / m.quantum_px) * m.quantum_px);
      if (!ok || !(o[u] > 0.0f)) o[u] = 0.0f;
    }
  }
  return d;
}

}  // namespace autoland::sensor
