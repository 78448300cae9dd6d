#include <autoland/core/terrain_map.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace autoland {

namespace {

// A literal's check builds its message only when it fails (fuse() allocates nothing); the parameters' checks build theirs
// with the values.
void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("terrain map: ") + what);
}
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("terrain map: " + what);
}

// The world index of coordinate x: floor(x / cell).
long cellIndex(double x, double cell_m) { return static_cast<long>(std::floor(x / cell_m)); }

// i mod n in [0, n).
long wrap(long i, long n) {
  const long r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

void TerrainMapParams::validate() const {
  require(std::isfinite(cell_m) && cell_m >= 0.005 && cell_m <= 5.0, "cell_m must be 0.005 to 5 m, got " + std::to_string(cell_m));
  require(cells >= 2 && cells <= 4096, "cells must be 2 to 4096, got " + std::to_string(cells));
  require(std::isfinite(gate_sigma) && gate_sigma > 0.0, "gate_sigma must be positive, got " + std::to_string(gate_sigma));
  require(replace_after >= 1 && replace_after <= 1000, "replace_after must be 1 to 1000, got " + std::to_string(replace_after));
  require(std::isfinite(min_sigma_m) && min_sigma_m > 0.0, "min_sigma_m must be positive, got " + std::to_string(min_sigma_m));
  require(std::isfinite(max_range_m) && max_range_m > 0.0, "max_range_m must be positive, got " + std::to_string(max_range_m));
  require(std::isfinite(pixels_per_look) && pixels_per_look >= 1.0 && pixels_per_look <= 1e6,
          "pixels_per_look must be 1 to 1e6, got " + std::to_string(pixels_per_look));
  require(std::isfinite(pose_sigma_m) && pose_sigma_m >= 0.0 && pose_sigma_m <= 100.0,
          "pose_sigma_m must be 0 to 100 m, got " + std::to_string(pose_sigma_m));
}

TerrainMap::TerrainMap(const TerrainMapParams& params) : params_(params) {
  params_.validate();
  const std::size_t n = static_cast<std::size_t>(params_.cells) * static_cast<std::size_t>(params_.cells);
  cells_.assign(n, TerrainCell{});
  looks_.assign(n, Look{});
  touched_.reserve(n);
  ground_x_.reserve(2048);
  ground_y_.reserve(2048);
  recentre(0.0, 0.0);
}

void TerrainMap::clear() { std::fill(cells_.begin(), cells_.end(), TerrainCell{}); }

long TerrainMap::slot(long ix, long iy) const {
  const long n = params_.cells;
  if (ix < ix0_ || ix >= ix0_ + n || iy < iy0_ || iy >= iy0_ + n) return -1;
  return wrap(iy, n) * n + wrap(ix, n);
}

void TerrainMap::clearColumn(long ix) {
  const long n = params_.cells;
  for (long r = 0; r < n; ++r) cells_[static_cast<std::size_t>(r * n + wrap(ix, n))] = TerrainCell{};
}

void TerrainMap::clearRow(long iy) {
  const long n = params_.cells;
  std::fill_n(cells_.begin() + wrap(iy, n) * n, n, TerrainCell{});
}

void TerrainMap::recentre(double x_W, double y_W) {
  require(std::isfinite(x_W) && std::isfinite(y_W), "recentre needs a finite centre");
  const long n = params_.cells;
  const long nx0 = cellIndex(x_W, params_.cell_m) - n / 2, ny0 = cellIndex(y_W, params_.cell_m) - n / 2;
  if (std::labs(nx0 - ix0_) >= n || std::labs(ny0 - iy0_) >= n) {
    clear();
  } else {
    // The columns and rows that leave the window are the ones the new window's new columns and rows reuse.
    for (long ix = ix0_; ix < ix0_ + n; ++ix) {
      if (ix < nx0 || ix >= nx0 + n) clearColumn(ix);
    }
    for (long iy = iy0_; iy < iy0_ + n; ++iy) {
      if (iy < ny0 || iy >= ny0 + n) clearRow(iy);
    }
  }
  ix0_ = nx0;
  iy0_ = ny0;
}

void TerrainMap::endLook(TerrainCell& c, Look& look) const {
  const double pose2 = params_.pose_sigma_m * params_.pose_sigma_m;
  // Pixels of a frame in a cell share their errors: pixels_per_look of them are one independent measurement.
  auto variance = [&](double sum_r, std::uint32_t n) { return sum_r / n / std::max(1.0, n / params_.pixels_per_look) + pose2; };
  // The cells that share a look's error: a group of pixels_per_look pixels spread over pixels_per_look / n cells.
  auto shared = [&](std::uint32_t n) { return std::clamp(params_.pixels_per_look / n, 1.0, 65535.0); };
  if (look.n_up > look.n) {  // mostly above the estimate: evidence of a higher surface
    if (++c.above >= params_.replace_after) {
      c.height_m = static_cast<float>(look.sum_h_up / look.n_up);
      c.variance_m2 = static_cast<float>(variance(look.sum_r_up, look.n_up));
      c.shared = static_cast<std::uint16_t>(std::lround(shared(look.n_up)));
      c.hits = 1;
      c.above = 0;
    }
  } else if (look.n > 0) {
    const double h = look.sum_h / look.n, r = variance(look.sum_r, look.n);
    const double m = shared(look.n);
    if (!c.known()) {
      c.height_m = static_cast<float>(h);
      c.variance_m2 = static_cast<float>(r);
      c.shared = static_cast<std::uint16_t>(std::lround(m));
    } else {
      const double k = c.variance_m2 / (c.variance_m2 + r);
      c.height_m = static_cast<float>(c.height_m + k * (h - c.height_m));
      c.variance_m2 = static_cast<float>((1.0 - k) * c.variance_m2);
      c.shared = static_cast<std::uint16_t>(std::clamp(std::lround(c.shared + k * (m - c.shared)), 1L, 65535L));
    }
    ++c.hits;
    c.above = 0;
  }
  look = Look{};
}

void TerrainMap::checkFrame(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                            const cv::Mat& depth_sigma_m) const {
  require(depth_m.type() == CV_32FC1, "depth must be CV_32FC1 metres");
  if (depth_m.cols != camera.width || depth_m.rows != camera.height) {  // the message only when it is needed: no allocation
    require(false, "depth is " + std::to_string(depth_m.cols) + "x" + std::to_string(depth_m.rows) + ", the camera " +
                       std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  const Eigen::Matrix3d R = T_W_C.linear();
  require(R.allFinite() && T_W_C.translation().allFinite() &&
              (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6,
          "the pose must be finite and its rotation orthonormal");
  require(depth_sigma_m.empty() || (depth_sigma_m.type() == CV_32FC1 && depth_sigma_m.size() == depth_m.size()),
          "the depth sigma map must be CV_32FC1 of the depth's size");
}

template <class SigmaAt>
std::size_t TerrainMap::fuseWith(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                                 SigmaAt sigma_at) {
  const Eigen::Matrix3d R = T_W_C.linear();
  const Eigen::Vector3d t = T_W_C.translation();
  const double cell = params_.cell_m, floor2 = params_.min_sigma_m * params_.min_sigma_m;
  const double gate2 = params_.gate_sigma * params_.gate_sigma, pose2 = params_.pose_sigma_m * params_.pose_sigma_m;
  std::size_t fused = 0;
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* row = depth_m.ptr<float>(v);
    const double ry = (v - camera.cy) / camera.fy;
    for (int u = 0; u < depth_m.cols; ++u) {
      const double z = row[u];
      if (!(z > 0.0) || !(z <= params_.max_range_m)) continue;  // NaN, infinite, zero, negative, too far
      const Eigen::Vector3d ray_W = R * Eigen::Vector3d((u - camera.cx) / camera.fx, ry, 1.0);
      const Eigen::Vector3d p = t + z * ray_W;
      const long s = slot(cellIndex(p.x(), cell), cellIndex(p.y(), cell));
      if (s < 0) continue;
      // The depth's error moves the point along its ray: the height's sigma is the ray's z per metre of depth. The
      // sigma is taken at the range where the ray meets the cell's estimate, not at the measured range: a measurement
      // that is too far would otherwise count less than one too near, and the estimate would drift up.
      const TerrainCell& c = cells_[static_cast<std::size_t>(s)];
      const double dz = ray_W.z();
      double z_sigma = z;
      if (c.known() && std::fabs(dz) > 1e-6) {
        const double z_hat = (c.height_m - t.z()) / dz;
        if (z_hat > 0.0) z_sigma = z_hat;
      }
      const double sigma_z = std::max(params_.min_sigma_m, sigma_at(u, v, z, z_sigma));
      const double r = std::max(floor2, sigma_z * sigma_z * dz * dz);
      Look& look = looks_[static_cast<std::size_t>(s)];
      if (look.n == 0 && look.n_up == 0) touched_.push_back(static_cast<std::uint32_t>(s));
      const double d = p.z() - c.height_m;
      if (!c.known() || d * d <= gate2 * (c.variance_m2 + r + pose2)) {
        look.sum_h += p.z();
        look.sum_r += r;
        ++look.n;
      } else if (d > 0.0) {
        look.sum_h_up += p.z();
        look.sum_r_up += r;
        ++look.n_up;
      }
      ++fused;
    }
  }
  for (const std::uint32_t s : touched_) endLook(cells_[s], looks_[s]);
  touched_.clear();
  return fused;
}

std::size_t TerrainMap::fuse(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                             const DepthNoise& noise) {
  checkFrame(depth_m, camera, T_W_C);
  require(std::isfinite(noise.k_per_m) && noise.k_per_m >= 0.0, "the depth noise must be finite and not negative");
  return fuseWith(depth_m, camera, T_W_C, [&](int, int, double, double z) { return noise.sigmaAt(z); });
}

std::size_t TerrainMap::fuse(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                             const cv::Mat& depth_sigma_m) {
  checkFrame(depth_m, camera, T_W_C, depth_sigma_m);
  if (depth_sigma_m.empty()) return fuseWith(depth_m, camera, T_W_C, [](int, int, double, double) { return 0.0; });
  // A sigma map is sigma_z at the measured depth: sigma_z = k z^2 there, carried to the range of the estimate.
  return fuseWith(depth_m, camera, T_W_C, [&](int u, int v, double z, double z_at) {
    const double s = depth_sigma_m.at<float>(v, u);
    if (!(s > 0.0) || !std::isfinite(s)) return 0.0;
    const double q = z_at / z;
    return s * q * q;
  });
}

const TerrainCell* TerrainMap::cell(double x_W, double y_W) const {
  if (!std::isfinite(x_W) || !std::isfinite(y_W)) return nullptr;
  const long s = slot(cellIndex(x_W, params_.cell_m), cellIndex(y_W, params_.cell_m));
  return s < 0 ? nullptr : &cells_[static_cast<std::size_t>(s)];
}

void TerrainMap::follow(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C) {
  ground_x_.clear();
  ground_y_.clear();
  const Eigen::Matrix3d R = T_W_C.linear();
  const Eigen::Vector3d t = T_W_C.translation();
  if (!t.allFinite()) return;
  if (depth_m.type() == CV_32FC1) {
    const int step = std::max(1, static_cast<int>(std::sqrt(depth_m.total() / 1024.0)));
    for (int v = step / 2; v < depth_m.rows; v += step) {
      const float* row = depth_m.ptr<float>(v);
      for (int u = step / 2; u < depth_m.cols; u += step) {
        const double z = row[u];
        if (!(z > 0.0) || !(z <= params_.max_range_m)) continue;
        const Eigen::Vector3d p = t + R * camera.backProject(u, v, z);
        ground_x_.push_back(p.x());
        ground_y_.push_back(p.y());
      }
    }
  }
  double cx = t.x(), cy = t.y();
  if (!ground_x_.empty()) {
    const auto mid = static_cast<std::ptrdiff_t>(ground_x_.size() / 2);
    std::nth_element(ground_x_.begin(), ground_x_.begin() + mid, ground_x_.end());
    std::nth_element(ground_y_.begin(), ground_y_.begin() + mid, ground_y_.end());
    cx = ground_x_[static_cast<std::size_t>(mid)];
    cy = ground_y_[static_cast<std::size_t>(mid)];
  }
  if (!std::isfinite(cx) || !std::isfinite(cy)) return;
  const Eigen::Vector2d c0 = centre();
  if (knownCells() == 0 || std::max(std::fabs(cx - c0.x()), std::fabs(cy - c0.y())) > 0.25 * sideM()) recentre(cx, cy);
}

long TerrainMap::indexOf(double x_W) const { return cellIndex(x_W, params_.cell_m); }

const TerrainCell* TerrainMap::cellAt(long ix, long iy) const {
  const long s = slot(ix, iy);
  return s < 0 ? nullptr : &cells_[static_cast<std::size_t>(s)];
}

Eigen::Vector2d TerrainMap::centre() const {
  const long n = params_.cells;
  return {(ix0_ + n / 2 + 0.5) * params_.cell_m, (iy0_ + n / 2 + 0.5) * params_.cell_m};
}

std::size_t TerrainMap::knownCells() const {
  return static_cast<std::size_t>(std::count_if(cells_.begin(), cells_.end(), [](const TerrainCell& c) { return c.known(); }));
}

MapJumpGuard::MapJumpGuard(double max_jump_m, const char* who) : max_jump_m_(max_jump_m) {
  if (!(max_jump_m > 0.0) || !std::isfinite(max_jump_m)) {
    throw std::invalid_argument(std::string(who) + ": the map's largest camera jump is " + std::to_string(max_jump_m) + " m (must be positive)");
  }
}

bool MapJumpGuard::jumped(const Eigen::Vector3d& camera_W) {
  const bool jump = has_last_ && (camera_W - last_).norm() > max_jump_m_;
  if (jump) ++resets_;
  last_ = camera_W;
  has_last_ = true;
  return jump;
}

}  // namespace autoland
