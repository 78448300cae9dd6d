// Occupancy for planning (docs/planning.md section 3): an OctoMap built from depth frames, and the
// inflated point and motion checks. Not thread-safe for integrate(); the queries are const.
#pragma once

#include <autoland/core/camera.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <memory>
#include <utility>
#include <vector>

namespace autoland::plan {

class OccupancyMap {
 public:
  explicit OccupancyMap(double resolution_m = 0.5);
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  // Rays from the camera to every valid pixel (every `stride`-th in both directions) within max_range_m:
  // the end points occupied, the cells on the way free.
  void integrate(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                 double max_range_m = 40.0, int stride = 4);
  void setOccupied(const Eigen::Vector3d& p_W);  // for hand-made maps
  void setFree(const Eigen::Vector3d& p_W);
  // Every cell whose centre lies within radius_m of c set to free at OctoMap's clamping minimum: the volume a
  // UAV occupied is known to be empty (nbvplanner and voxblox clear it the same way). A downward camera never
  // sees the space around the UAV itself, so without this a start at a camera's own position is "unknown".
  void clearSphere(const Eigen::Vector3d& c_W, double radius_m);

  // Change tracking (OctoMap's change detection): after trackChanges(true), takeChanges returns the centre and
  // the present state of every cell created or flipped since the last call, and forgets them.
  enum class Cell { kFree, kOccupied, kUnknown };
  void trackChanges(bool on);
  std::vector<std::pair<Eigen::Vector3d, Cell>> takeChanges();

  double resolution() const;
  bool empty() const;
  // Inside the range OctoMap's keys can address at this resolution (+-2^15 cells about the origin).
  bool representable(const Eigen::Vector3d& p_W) const;
  Eigen::AlignedBox3d bounds() const;  // metric extent of the known cells

  Cell cell(const Eigen::Vector3d& p_W) const;
  // The cell's occupancy probability (OctoMap's log-odds, clamped to [0.12, 0.97]); NaN where unknown. A surface seen
  // in many frames sits at the upper clamp; a stereo mismatch hit once at the sensor's hit probability (0.7).
  double occupancy(const Eigen::Vector3d& p_W) const;

  // Invalid when an occupied voxel centre (or, with unknown_blocked, an unknown one) lies within
  // rho + res sqrt(3) / 2 of p.
  bool pointValid(const Eigen::Vector3d& p_W, double rho_m, bool unknown_blocked) const;
  // Every step of at most res / 2 along the segment is valid.
  bool segmentValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double rho_m, bool unknown_blocked) const;
  // Centres of the occupied leaves (for pictures).
  std::vector<Eigen::Vector3d> occupiedCentres() const;
  // Distance from p to the nearest occupied voxel centre within `search_m` (infinity when none).
  double distanceToOccupied(const Eigen::Vector3d& p_W, double search_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autoland::plan
