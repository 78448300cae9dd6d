// A terrain map of the ground below the UAV: a world-fixed grid of square
// cells in a window that moves with the UAV (bounded memory: cells^2 cells), each holding the height of the surface in
// it and the variance of that estimate, fused from every depth pixel that falls in it with that pixel's own variance.
// A pixel's height variance is its depth's (a sigma map, or DepthNoise: sigma_z = k z^2; at least min_sigma_m)
// carried along its ray onto the world's z (at least min_sigma_m^2: a grazing ray's height is no better than the
// floor). Each cell is a scalar Kalman filter fed once a frame: the pixels of one frame in a cell share their
// errors (a stereo matcher's window, the frame's pose), so they make one look, the mean of the pixels that pass the
// gate, with the mean pixel variance divided by the number of independent groups among them (pixels / pixels_per_look,
// at least 1) plus the pose's variance; a look of fewer pixels than a group shares its error with its neighbours
// (TerrainCell::shared), which a plane through many cells must not average away. A pixel further than gate_sigma of the estimate is an outlier and is
// dropped, except that a frame whose pixels in a cell are mostly outliers above the estimate counts towards a
// higher surface (a person, a vehicle, a slab that moved): replace_after such frames in a row restart the cell at it.
// A lower surface never replaces a higher one. Heights are in the frame the poses are given in (the estimated frame
// on a UAV). Not thread-safe; no allocation after construction.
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
  double pixels_per_look = 25.0; // pixels of one frame whose errors are one (a 5 x 5 matching window)
  double pose_sigma_m = 0.0;     // the pose's height error within a look, added to every look's variance
  // std::invalid_argument naming the parameter: cell_m in [0.005, 5] m, cells in [2, 4096], gate_sigma > 0,
  // replace_after >= 1, min_sigma_m > 0, max_range_m > 0, pixels_per_look >= 1, pose_sigma_m >= 0, all finite.
  void validate() const;
};

struct TerrainCell {
  float height_m = 0.0f;      // the estimate (meaningful when hits > 0)
  float variance_m2 = 0.0f;   // its variance
  std::uint32_t hits = 0;     // looks (frames) fused (0: unknown)
  std::uint16_t above = 0;    // frames in a row whose pixels here were mostly outliers above the estimate
  // Cells whose errors are this one's: a look of n < pixels_per_look pixels shares its matcher window's error with about
  // pixels_per_look / n cells around it (weighted over the looks as the height is); 1 when a cell holds a window or more.
  std::uint16_t shared = 1;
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
  // The same with each pixel's sigma_z from a sigma map (CV_32FC1 of the depth's size, metres; 0 or NaN: the floor),
  // as DetectorFrame::depth_sigma_m carries it; an empty map is exact depth.
  std::size_t fuse(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                   const cv::Mat& depth_sigma_m);

  // Keeps the window on the view: recentres it on the frame's median ground point (the valid pixels of a grid of
  // about 32 x 32, back-projected) when that lies more than a quarter of the window from its centre, or when the map
  // is empty; on the camera's x-y without a valid pixel. Call before fuse(); a depth of another type leaves the
  // window as it is (fuse() refuses it).
  void follow(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C);

  // What fuse() refuses, refused here without touching the map (std::invalid_argument): a depth of another type or
  // size than the camera's, a pose not finite or not a rotation, a sigma map (when not empty) of another type or size.
  // For a caller that must refuse a frame before it changes anything else.
  void checkFrame(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                  const cv::Mat& depth_sigma_m = cv::Mat()) const;

  // The cell under (x_W, y_W), or nullptr outside the window.
  const TerrainCell* cell(double x_W, double y_W) const;
  // The window's centre cell's world x-y, and its side in metres.
  Eigen::Vector2d centre() const;
  double sideM() const { return params_.cell_m * params_.cells; }
  std::size_t knownCells() const;
  // The world index of a coordinate (floor(x / cell_m)), the window's first column and row, and the cell of a world
  // index (nullptr outside the window): for walking the window cell by cell.
  long indexOf(double x_W) const;
  long firstColumn() const { return ix0_; }
  long firstRow() const { return iy0_; }
  const TerrainCell* cellAt(long ix, long iy) const;
  const TerrainMapParams& params() const { return params_; }
  void clear();

 private:
  // Storage slot of world cell (ix, iy), -1 outside the window.
  long slot(long ix, long iy) const;
  void clearColumn(long ix);
  void clearRow(long iy);
  // One frame's pixels in one cell, before they make a look.
  struct Look {
    double sum_h = 0.0, sum_r = 0.0;        // of the pixels within the gate
    double sum_h_up = 0.0, sum_r_up = 0.0;  // of the outliers above the estimate
    std::uint32_t n = 0, n_up = 0;
  };
  // sigma_at(u, v, z): the pixel's sigma_z at depth z.
  template <class SigmaAt>
  std::size_t fuseWith(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, SigmaAt sigma_at);
  void endLook(TerrainCell& c, Look& look) const;

  TerrainMapParams params_;
  std::vector<TerrainCell> cells_;
  std::vector<Look> looks_;            // per cell, zero between frames
  std::vector<std::uint32_t> touched_; // the cells with pixels in the frame being fused
  std::vector<double> ground_x_, ground_y_;  // follow()'s sample of ground points
  long ix0_ = 0, iy0_ = 0;  // the world index of the window's first column and row
};

// A sequence's rule for pose jumps, the map detector's and the stream's alike: a camera that moves more than max_jump_m
// between two frames (a relocalisation, the next survey position) resets the map rather than smear its surfaces across
// the jump. Call it after TerrainMap::checkFrame, so that a refused frame changes nothing.
class MapJumpGuard {
 public:
  // std::invalid_argument naming `who` unless max_jump_m is positive and finite.
  MapJumpGuard(double max_jump_m, const char* who);
  // The next frame's camera position: true, and counted, when it is more than max_jump_m from the last one's.
  bool jumped(const Eigen::Vector3d& camera_W);
  void reset() {
    has_last_ = false;
    resets_ = 0;
  }
  int resets() const { return resets_; }

 private:
  double max_jump_m_;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  bool has_last_ = false;
  int resets_ = 0;
};

}  // namespace autoland
