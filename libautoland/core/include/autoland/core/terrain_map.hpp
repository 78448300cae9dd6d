// A terrain map of the ground below the UAV: a world-fixed grid of square
// cells in a window that moves with the UAV (bounded memory: cells^2 cells), each holding the height of the surface in
// it and the variance of that estimate, fused from every depth pixel that falls in it with that pixel's own variance.
// A pixel's height variance is its depth's (DepthNoise: sigma_z = k z^2, at least min_sigma_m) carried along its
// ray onto the world's z (at least min_sigma_m^2: a grazing ray's height is no better than the floor). Each cell is a scalar Kalman filter: a measurement within gate_sigma of the estimate
// updates it; one beyond is an outlier and is dropped, except that outliers above the estimate in replace_after frames
// in a row mean that a higher surface has appeared (a person, a vehicle, a slab that moved) and restart the cell at it.
// Heights are in the frame the poses are given in (the estimated frame on a UAV). Not thread-safe; no allocation
// after construction.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/depth_noise.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace autoland {

struct TerrainMapParams {
  double cell_m = 0.05;          // a cell's side: the UAV's scale
  int cells = 400;               // the window's side in cells (20 m at 5 cm)
  double gate_sigma = 3.0;       // a measurement further than this many sigma of the innovation is an outlier
  int replace_after = 3;         // frames in a row with an outlier above the estimate that restart the cell there
  double min_sigma_m = 0.002;    // the floor of a pixel's depth sigma (exact depth has none of its own)
  double max_range_m = 60.0;     // pixels beyond are not fused
  // std::invalid_argument naming the parameter: cell_m in [0.005, 5] m, cells in [2, 4096], gate_sigma > 0,
  // replace_after >= 1, min_sigma_m > 0, max_range_m > 0, all finite.
  void validate() const;
};

struct TerrainCell {
  float height_m = 0.0f;      // the estimate (meaningful when hits > 0)
  float variance_m2 = 0.0f;   // its variance
  std::uint32_t hits = 0;     // measurements fused (0: unknown)
  std::uint16_t above = 0;    // frames in a row with an outlier above the estimate
  std::uint32_t above_frame = 0;  // the last frame counted in `above`
  bool known() const { return hits > 0; }
};

class TerrainMap {
 public:
  explicit TerrainMap(const TerrainMapParams& params = TerrainMapParams());

  // Centres the window on (x_W, y_W). Cells that stay in it keep their estimates (they are world-fixed); cells that
  // leave it are forgotten, so that ground seen again later starts unknown. std::invalid_argument on a non-finite
  // centre (the map as it was).
  void recentre(double x_W, double y_W);

  // Fuses every valid pixel of a depth image (CV_32FC1 metres: NaN, infinite, zero, negative and beyond max_range_m
  // are skipped) seen by camera from T_W_C, with the depth's noise. Returns how many pixels were fused.
  // std::invalid_argument, the map as it was, on a depth of another type or size than the camera's, or a pose that is
  // not finite or not a rotation.
  std::size_t fuse(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, const DepthNoise& noise);

  // The cell under (x_W, y_W), or nullptr outside the window.
  const TerrainCell* cell(double x_W, double y_W) const;
  // The window's centre cell's world x-y, and its side in metres.
  Eigen::Vector2d centre() const;
  double sideM() const { return params_.cell_m * params_.cells; }
  std::size_t knownCells() const;
  const TerrainMapParams& params() const { return params_; }
  void clear();

 private:
  // Storage slot of world cell (ix, iy), -1 outside the window.
  long slot(long ix, long iy) const;
  void clearColumn(long ix);
  void clearRow(long iy);
  void update(TerrainCell& c, double h, double r) const;
  std::uint32_t frame_ = 0;  // fuse() calls so far

  TerrainMapParams params_;
  std::vector<TerrainCell> cells_;
  long ix0_ = 0, iy0_ = 0;  // the world index of the window's first column and row
};

}  // namespace autoland
