// Exploration (docs/planning.md section 5): the mission box as a dense grid that mirrors the OctoMap's
// cells, the unmapped-volume metric, the receding-horizon next-best-view planner (Bircher et al., ICRA
// 2016) and the lawn-mower baseline. Plain value types and functions over the grid; not thread-safe.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/base/rng.hpp>
#include <autoland/core/camera.hpp>
#include <autoland/plan/occupancy.hpp>

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace autoland::plan {

// The box's cells at the OctoMap's resolution and alignment (cell centres at (k + 1/2) res), each with
// the map's state, kept current from the map's change tracking. Cells outside the box are not held.
class ExplorationGrid {
 public:
  ExplorationGrid(const Eigen::AlignedBox3d& box, double resolution_m);

  // Applies the cells the map changed since the last call (the map must track changes).
  void update(OccupancyMap& map);
  void set(const Eigen::Vector3d& p_W, OccupancyMap::Cell c);  // for hand-made grids in tests
  // With tracking on, the indices of the cells whose state changed, since the last takeChanged() (frontier exploration
  // follows them); off by default.
  void trackChanges(bool on) { track_ = on; }
  std::vector<long> takeChanged() { return std::exchange(changed_, {}); }
  bool measured(long i) const { return measured_[static_cast<std::size_t>(i)] != 0; }

  // The cells the metric counts (for a mission: the air above the scene's top surface, which a camera can
  // see); default every cell. measured(centre) is called once per cell.
  void setMeasured(const std::function<bool(const Eigen::Vector3d&)>& measured);
  double measuredVolume() const { return static_cast<double>(measured_count_) * cellVolume(); }
  double unknownVolume() const { return static_cast<double>(measured_unknown_) * cellVolume(); }  // U(t)
  double knownVolume() const { return measuredVolume() - unknownVolume(); }

  const Eigen::AlignedBox3d& box() const { return box_; }
  double resolution() const { return res_; }
  double cellVolume() const { return res_ * res_ * res_; }
  const Eigen::Vector3i& dims() const { return dims_; }
  // Index of the cell holding p, or -1 outside.
  long index(const Eigen::Vector3d& p_W) const;
  long index(int ix, int iy, int iz) const {
    return (static_cast<long>(iz) * dims_.y() + iy) * dims_.x() + ix;
  }
  Eigen::Vector3d centre(int ix, int iy, int iz) const {
    return origin_ + res_ * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5);
  }
  bool cellOf(const Eigen::Vector3d& p_W, Eigen::Vector3i* ijk) const;
  OccupancyMap::Cell state(long i) const { return static_cast<OccupancyMap::Cell>(state_[static_cast<std::size_t>(i)]); }
  OccupancyMap::Cell state(const Eigen::Vector3d& p_W) const;

  // The flight check of exploration with a downward camera (docs/planning.md section 5): invalid when
  // a cell within rho + res sqrt(3)/2 of p is occupied, outside the box, or unknown with no free cell
  // observed below it in its column (the nearest known cell under it is occupied, or there is none).
  // Unknown space above observed free air counts as free: a downward camera sees the air below the UAV,
  // never the air at its own height, and an obstacle rising into that air shows as occupied cells in its
  // column first.
  bool flightValid(const Eigen::Vector3d& p_W, double rho_m) const;
  bool flightSegmentValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double rho_m) const;

 private:
  Eigen::AlignedBox3d box_;
  double res_;
  Eigen::Vector3d origin_;
  Eigen::Vector3i dims_;
  std::vector<std::uint8_t> state_;     // OccupancyMap::Cell
  std::vector<std::uint8_t> measured_;  // 1 = counted by the metric
  long measured_count_ = 0, measured_unknown_ = 0;
  bool track_ = false;
  std::vector<long> changed_;
};

// Bircher et al. (ICRA 2016) and their nbvplanner: lambda 0.5 per m, N_init 15 nodes, N_cut 200 nodes,
// camera FOV 90 x 60 deg, extension range 1 m (indoors). Ours for outdoor scale, stated in
// docs/mission.md: a 3 m extension range, a 20 m gain range, the mission camera's own FOV.
struct NbvParams {
  double lambda_per_m = 0.5;       // gain discount exp(-lambda c)
  int n_init = 15;                 // nodes before a branch may be chosen
  int n_cut = 200;                 // with this many nodes and no gain, exploration is finished
  int max_samples = 3000;          // sample attempts per replan (a bound on the planning time)
  double extension_m = 3.0;        // longest edge
  double gain_range_m = 20.0;      // unknown cells further than this from a node give no gain
  int gain_stride = 2;             // gain counted on every stride-th cell per axis, each weighing stride^3
  double min_gain_m3 = 2.0;        // a node seeing less unknown volume gains nothing (ends the exploration)
  double rho_m = 0.9;              // UAV radius 0.4 + margin 0.5, as the landing planner's
  double min_height_m = 4.0;       // the tree keeps this far above the box's floor
  static const ParamTable<NbvParams>& table();
  void validate() const;
};

// A camera carried at a fixed mount tilt, turned by the UAV's yaw (conventions: tilt from nadir).
struct MountedCamera {
  PinholeCamera camera;
  double tilt_rad = 0.0;
  Eigen::Isometry3d pose(const Eigen::Vector3d& p_W, double yaw_rad) const;
};

struct NbvNode {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  int parent = -1;
  double cost_m = 0.0;   // path length from the root
  double gain_m3 = 0.0;  // G: unknown volume visible from the node
  double value = 0.0;    // g(n) = g(parent) + G(n) exp(-lambda c(n))
};

struct NbvResult {
  bool finished = false;            // N_cut nodes and no gain anywhere (or no valid node at all)
  std::optional<NbvNode> next;      // the first node of the best branch (fly the edge to it)
  std::vector<NbvNode> tree;        // the tree of this replan (node 0 = the root)
  std::vector<int> best_branch;     // node indices, root first
  int samples = 0;
};

// The unknown volume of the grid inside the camera's frustum from (p, yaw), within range, whose ray from
// the camera centre meets no occupied cell (Bircher's gain with unknown weight 1, free and occupied 0).
double nbvGain(const ExplorationGrid& grid, const MountedCamera& cam, const Eigen::Vector3d& p, double yaw,
               const NbvParams& params);

// One receding-horizon step: an RRT from (p, yaw) in the valid flight space of the box; returns the best
// branch's first node. `carry` (the previous best branch after its first node) seeds the tree when its
// edges are still valid.
NbvResult planNextBestView(const ExplorationGrid& grid, const MountedCamera& cam, const Eigen::Vector3d& p, double yaw,
                           const NbvParams& params, SplitMix64& rng, const std::vector<NbvNode>& carry = {});

// Boustrophedon over the box's x-y at altitude z: rows along x, spaced w (1 - overlap) with the footprint
// width w = 2 h tan(FOV_h / 2) at height h above the ground; the first row spacing / 2 inside the edge.
struct LawnmowerPlan {
  std::vector<Eigen::Vector3d> waypoints;  // row ends in flight order
  double spacing_m = 0.0;
  int rows = 0;
  double length_m = 0.0;                   // rows x row length + (rows - 1) x spacing
};
LawnmowerPlan planLawnmower(const Eigen::AlignedBox2d& area, double z_W, double height_above_ground_m,
                            double fov_h_rad, double overlap);

// A straight rest-to-rest leg flown with a trapezoid speed profile within v_max and a_max; the yaw turns
// at most yaw_rate_max on the way (the leg lasts long enough for both).
struct Leg {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double yaw_a = 0.0, yaw_b = 0.0;
  double v_max = 2.0, a_max = 2.0;
  double T = 0.0;
  static Leg make(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double yaw_a, double yaw_b, double v_max,
                  double a_max, double yaw_rate_max);
  // Position, speed and yaw at t in [0, T].
  void state(double t, Eigen::Vector3d* p, double* speed, double* yaw) const;
};

double wrapAngle(double a);

}  // namespace autoland::plan
