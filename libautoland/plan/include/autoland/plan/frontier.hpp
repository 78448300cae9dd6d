// Frontier exploration that keeps moving (docs/planning.md section 5, docs/mission.md): frontier cells kept
// incrementally from the exploration grid's changes, clustered by the tile of the camera's footprint they fall in, a
// viewpoint per cluster, a tour over the viewpoints from the UAV (exact for a few, nearest neighbour and 2-opt for
// many), and a bounded-acceleration follower that flies toward the tour's first viewpoint without stopping, replanned
// every period. After FUEL (Zhou et al., RA-L 2021) in its structure; its B-spline trajectory optimisation and
// viewpoint refinement are not here. Plain value types and functions; not thread-safe. Usable onboard (no I/O).
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/plan/exploration.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace autoland::plan {

struct FrontierParams {
  double tile_m = 0.0;          // the clusters' tile; 0: half the camera's ground footprint at the flight height (its narrow side)
  int min_cluster_cells = 20;   // a tile with fewer frontier cells is no cluster (air under an overhang, a few cells)
  double replan_s = 0.2;        // the tour is planned again this often while flying
  int exact_tour_max = 8;       // up to this many clusters the tour is exact (Held-Karp), else nearest neighbour + 2-opt
  double reached_m = 1.5;       // a viewpoint this close (horizontally) counts as a visit
  int visits = 1;               // a cluster still there after this many visits is dropped (its cells cannot be seen)
  double rest_s = 3.0;          // after a visit the cluster waits this long before the tour may take it again
  double blind_m = 0.0;         // frontier cells within this of the flight height are left out (the frustum is narrow there)
  int commit = 0;               // 1: the tour keeps the viewpoint it flies to while that cluster is there (no dithering)
  // The landing objective (MissionJob::objective): a look from low over the most promising unresolved site.
  double site_min_value = 0.05;  // a proposal's expected value (its score; a terrain map's score x p_safe / 2) at least this
  int site_looks = 3;            // frames hovered at a site's look point (a terrain map fuses each)
  double site_seen_m = 3.0;      // a proposal this close (horizontally) to a site already looked at is not looked at again
  static const ParamTable<FrontierParams>& table();
  void validate() const;
};

struct FrontierCluster {
  std::int64_t tile = 0;           // the tile's key
  int cells = 0;                   // frontier cells in it
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();  // at the flight height above the centroid, inside the box
};

// The frontier: measured cells (ExplorationGrid::setMeasured's) that are unknown and have a free face neighbour, at or
// below max_z: a downward camera sees the air near its own height only from close by (its frustum is narrow there),
// so cells above max_z (for a mission: within a tile of the flight height) are no frontier a tour can serve.
class FrontierMap {
 public:
  // Every cell of the grid examined once; then update() looks only at the cells the grid changed.
  FrontierMap(const ExplorationGrid& grid, double tile_m, double max_z = std::numeric_limits<double>::infinity());
  // The grid's changes since the last call (ExplorationGrid::takeChanged), each cell and its six neighbours.
  void update(const ExplorationGrid& grid, const std::vector<long>& changed);
  // Tiles with at least min_cells frontier cells, their viewpoints at fly_z inside the box's x-y shrunk by margin_m.
  std::vector<FrontierCluster> clusters(const ExplorationGrid& grid, int min_cells, double fly_z, double margin_m) const;
  std::size_t frontierCells() const { return frontier_.size(); }

 private:
  void examine(const ExplorationGrid& grid, long i);
  std::int64_t tileOf(const Eigen::Vector3d& p) const;
  double tile_m_, max_z_;
  std::unordered_set<long> frontier_;
  struct Tile {
    int cells = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  };
  std::unordered_map<std::int64_t, Tile> tiles_;
};

// The order to visit the points from start (an open path, not returning), shortest in total straight-line length:
// exact up to exact_max points (Held-Karp), else nearest neighbour improved by 2-opt. Indices into points.
std::vector<int> planTour(const Eigen::Vector3d& start, const std::vector<Eigen::Vector3d>& points, int exact_max);

// A landing site worth a lower look: where it is and what resolving it is expected to be worth (its expected score).
struct SiteProposal {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double value = 0.0;
};

// The proposal to look at next from `from`: the highest value per second of flight to it, value / (1 + d / v_mps),
// among those worth at least min_value and farther than seen_m (horizontally) from every point in looked; -1 when
// none is.
int pickProposal(const Eigen::Vector3d& from, const std::vector<SiteProposal>& proposals, const std::vector<Eigen::Vector3d>& looked,
                 double min_value, double v_mps, double seen_m);

// A point mass flown toward a target within the speed and acceleration limits, the yaw turned toward the motion within
// the yaw-rate limit: each step accelerates (at most a_max) toward the velocity that reaches the target soonest
// without overshooting it when stop is set (speed sqrt(2 a_max d)), at v_max along the way otherwise.
struct Follower {
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  void step(double dt_s, const Eigen::Vector3d& target, bool stop, double v_max, double a_max, double yaw_rate_max);
};

}  // namespace autoland::plan
