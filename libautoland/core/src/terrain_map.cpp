#include <autoland/core/terrain_map.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace autoland {

namespace {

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
}

TerrainMap::TerrainMap(const TerrainMapParams& params) : params_(params) {
  params_.validate();
  cells_.assign(static_cast<std::size_t>(params_.cells) * static_cast<std::size_t>(params_.cells), TerrainCell{});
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

void TerrainMap::update(TerrainCell& c, double h, double r) const {
  if (!c.known()) {
    c.height_m = static_cast<float>(h);
    c.variance_m2 = static_cast<float>(r);
    c.hits = 1;
    c.above = 0;
    return;
  }
  const double d = h - c.height_m, s = c.variance_m2 + r;
  if (d * d > params_.gate_sigma * params_.gate_sigma * s) {
    if (d <= 0.0) return;
    if (c.above_frame != frame_) {  // one count a frame, however many of its pixels fall in the cell
      c.above_frame = frame_;
      ++c.above;
    }
    if (c.above >= params_.replace_after) {  // a higher surface has appeared: start over at it
      c.height_m = static_cast<float>(h);
      c.variance_m2 = static_cast<float>(r);
      c.hits = 1;
      c.above = 0;
    }
    return;
  }
  const double k = c.variance_m2 / s;
  c.height_m = static_cast<float>(c.height_m + k * d);
  c.variance_m2 = static_cast<float>((1.0 - k) * c.variance_m2);
  ++c.hits;
  c.above = 0;
}

std::size_t TerrainMap::fuse(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                             const DepthNoise& noise) {
  require(depth_m.type() == CV_32FC1, "depth must be CV_32FC1 metres");
  require(depth_m.cols == camera.width && depth_m.rows == camera.height,
          "depth is " + std::to_string(depth_m.cols) + "x" + std::to_string(depth_m.rows) + ", the camera " +
              std::to_string(camera.width) + "x" + std::to_string(camera.height));
  const Eigen::Matrix3d R = T_W_C.linear();
  const Eigen::Vector3d t = T_W_C.translation();
  require(R.allFinite() && t.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6,
          "the pose must be finite and its rotation orthonormal");
  require(std::isfinite(noise.k_per_m) && noise.k_per_m >= 0.0, "the depth noise must be finite and not negative");
  const double cell = params_.cell_m, floor2 = params_.min_sigma_m * params_.min_sigma_m;
  ++frame_;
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
      TerrainCell& c = cells_[static_cast<std::size_t>(s)];
      const double dz = ray_W.z();
      double z_sigma = z;
      if (c.known() && std::fabs(dz) > 1e-6) {
        const double z_hat = (c.height_m - t.z()) / dz;
        if (z_hat > 0.0) z_sigma = z_hat;
      }
      const double sigma_z = std::max(params_.min_sigma_m, noise.sigmaAt(z_sigma));
      const double r = std::max(floor2, sigma_z * sigma_z * dz * dz);
      update(c, p.z(), r);
      ++fused;
    }
  }
  return fused;
}

const TerrainCell* TerrainMap::cell(double x_W, double y_W) const {
  if (!std::isfinite(x_W) || !std::isfinite(y_W)) return nullptr;
  const long s = slot(cellIndex(x_W, params_.cell_m), cellIndex(y_W, params_.cell_m));
  return s < 0 ? nullptr : &cells_[static_cast<std::size_t>(s)];
}

Eigen::Vector2d TerrainMap::centre() const {
  const long n = params_.cells;
  return {(ix0_ + n / 2 + 0.5) * params_.cell_m, (iy0_ + n / 2 + 0.5) * params_.cell_m};
}

std::size_t TerrainMap::knownCells() const {
  return static_cast<std::size_t>(std::count_if(cells_.begin(), cells_.end(), [](const TerrainCell& c) { return c.known(); }));
}

}  // namespace autoland
