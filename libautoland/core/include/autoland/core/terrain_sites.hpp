// Landing sites on the terrain map (docs/detector.md, "Sites on the terrain map"): for a candidate footprint every
// stride_cells cells of the window, the plane of its known cells (weighted by their inverse variance, as the
// footprint check fits its cells' medians), and the three hazards of eval's truth with their confidence bounds:
//  - slope: of the plane; its sigma from the plane's covariance, widened by the cells that share their errors (a look
//    of fewer pixels than a matcher window per cell: TerrainCell::shared), at most to what 3 independent cells give;
//  - roughness: the largest distance (in z) of a footprint cell from the plane; each cell's bound is its distance
//    plus or minus sigmas times its own sigma (the cell's and the plane's there);
//  - rise: the highest rise of a ring cell above the plane, its bounds the same way.
// A cell's height is the mean of the surface over the cell, where the truth is the top surface at its centre: at a
// wall, a rock's flank or a roof's edge the two differ by up to the height change to the next cell. So a cell's
// upper bound is at least what its 8 neighbours are known to reach (their height less sigmas sigma) and its lower
// bound at most what they are known to stay under.
// A site is resolved-safe when enough of its footprint (min_coverage) and ring (min_ring_coverage) is known and
// every upper bound is within the tolerance (max_slope_deg, roughness_m, clearance_m); resolved-unsafe when a lower
// bound (at unsafe_sigmas) exceeds one; unresolved otherwise. The paper's four costs have map versions, weighted
// by its c1..c4: depth accuracy from the cells' sigma, flatness from the expected roughness (the residuals less
// their noise) and the rise, steepness from the plane's slope, energy from the distance to the UAV. p_safe is the
// chance that every hazard is within its tolerance (each a Gaussian about its estimate with its upper bound's sigma).
// The ranking: the resolved-safe best score first, then the unresolved by their expected score, score x p_safe (the
// most promising to descend to), no resolved-unsafe one; no site within min_separation_m of a better one.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/core/terrain_map.hpp>

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace autoland {

struct TerrainSiteParams {
  double radius_m = 0.31;        // the footprint: eval's truth (UAV radius 0.26 m and its 0.05 m margin)
  double ring_m = 0.30;          // the ring around it checked for obstacles
  double max_slope_deg = 15.0;   // the hazards' tolerances: eval's truth
  double roughness_m = 0.05;
  double clearance_m = 0.50;
  double sigmas = 3.0;           // upper bounds: estimate + sigmas sigma
  double unsafe_sigmas = 4.0;    // lower bounds: estimate - unsafe_sigmas sigma (a maximum over many cells)
  double min_coverage = 0.95;    // share of the footprint's cells known to resolve a site safe
  double min_ring_coverage = 0.9;  // and of the ring's
  double min_listed_coverage = 0.5;  // a footprint less known than this is no site at all
  int stride_cells = 4;          // candidate centres every this many cells
  double min_separation_m = 0.31;  // no site within this of a better one
  int max_sites = 256;           // at most this many sites
  int confirm_looks = 2;         // looks a cell needs to show a hazard when the depth may hold gross errors
  double c1 = 0.05, c2 = 0.40, c3 = 0.40, c4 = 0.15;  // the paper's weights (sim), as the mittal presets set them
  double energy_range_m = 15.0;  // J_EC falls from 1 under the UAV to 0 at this distance

  static const ParamTable<TerrainSiteParams>& table();
  // std::invalid_argument naming the member (out of its range; weights not summing to 1).
  void validate() const;
};

// A hazard's estimate and its confidence bounds.
struct HazardBound {
  double value = 0.0, lo = 0.0, hi = 0.0;
};

struct TerrainSite {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // the footprint's centre, z on its plane
  SiteState state = SiteState::kUnresolved;
  double score = 0.0;          // c1 J_DE + c2 J_FL + c3 J_N + c4 J_EC in [0, 1]
  double p_safe = 0.0;         // the probability that every hazard is within its tolerance (Gaussian bounds)
  HazardBound slope_deg, roughness_m, rise_m;
  double sigma_height_m = 0.0;  // of the plane's height at the centre
  double cell_sigma_m = 0.0;    // the footprint cells' RMS sigma
  double coverage = 0.0, ring_coverage = 0.0;
};

struct TerrainSiteCounts {
  int footprints = 0;  // centres with a footprint known enough to judge
  int resolved_safe = 0, unresolved = 0, resolved_unsafe = 0;
};

// Finds and judges sites on a terrain map. Holds the footprint's and the ring's cell offsets and its scratch: no
// allocation after the first find() (out keeps its capacity). Not thread-safe.
// A site as a detector's candidate: its point, state and sigmas; scored 0.5 + score / 2 when resolved-safe,
// score x p_safe / 2 when unresolved, 0 when resolved-unsafe (so that 0.5 separates what the map resolves safe); u, v its pixel in the
// frame of T_W_C (clamped to the image; the image's corner when behind the camera).
Candidate terrainSiteCandidate(const TerrainSite& site, const PinholeCamera& camera, const Eigen::Isometry3d& T_C_W);
// Every one of `sites` as a candidate, in order, into out (cleared first; no allocation once out has the capacity).
void terrainSiteCandidates(const std::vector<TerrainSite>& sites, const PinholeCamera& camera, const Eigen::Isometry3d& T_C_W,
                           std::vector<Candidate>& out);
// The score that separates resolved-safe candidates from the others.
inline constexpr double kTerrainSafeScore = 0.5;

// A run of a footprint's cells along a row, as TerrainSiteFinder keeps them: the first cell's offset from the centre in
// its flat copy of the window, its cell offset, the run's length.
struct TerrainRun {
  long at = 0;
  int dx = 0, dy = 0, len = 0;
};

namespace terrain_kernels {
struct Window;
}

class TerrainSiteFinder {
 public:
  // For maps of cells of cell_m; std::invalid_argument on bad parameters.
  TerrainSiteFinder(const TerrainSiteParams& params, double cell_m);
  // Searches the map's window; uav_W is the UAV's position (energy). out (cleared) receives the sites, best first;
  // counts, when given, what was judged before the ranking kept max_sites; unsafe, when given, the resolved-unsafe
  // sites (best first, the same separation, at most max_sites). std::invalid_argument on a map of another cell
  // size or a non-finite uav_W.
  void find(const TerrainMap& map, const Eigen::Vector3d& uav_W, std::vector<TerrainSite>& out,
            TerrainSiteCounts* counts = nullptr, std::vector<TerrainSite>* unsafe = nullptr);
  // The one site centred on the cell under (x_W, y_W), judged the same way: what a descent asks of the map over its
  // target. State kUnresolved and coverage below min_listed_coverage where the map knows too little there or
  // (x_W, y_W) is outside its window.
  TerrainSite judge(const TerrainMap& map, double x_W, double y_W, const Eigen::Vector3d& uav_W);
  const TerrainSiteParams& params() const { return params_; }
  // Whether the map's depth may hold gross errors (DetectorFrame::depth_outliers: a stereo matcher's wrong matches).
  // Then a lower bound (a resolved-unsafe call) rests only on cells of confirm_looks looks or more, with the plane
  // through them: one wrong match cannot be told from a hazard. Upper bounds and the ranking use every known cell.
  void setDepthOutliers(bool outliers) { outliers_ = outliers; }
  // Every footprint the last find() judged, ranked as its output (the resolved-unsafe ones only when it was asked
  // for them), before the separation and max_sites: the map's landability at every lattice point.
  const std::vector<TerrainSite>& judged() const { return judged_; }

 private:
  // The window copied flat with a margin of unknown cells as wide as the footprint and its ring, so that a site's
  // cells are fixed offsets from its centre: height, sigma (NaN: unknown) and the envelope of each cell.
  void copyWindow(const TerrainMap& map);
  terrain_kernels::Window window() const;
  bool judgeAt(long col, long row, const Eigen::Vector3d& uav_W, TerrainSite& site) const;
  // The weighted plane of the footprint around a flat index, its covariance, the known cells and their summed variance.
  bool fitPlane(const terrain_kernels::Window& w, long centre, Eigen::Vector3d& plane, Eigen::Matrix3d& cov, int& known,
                double& sum_var) const;
  TerrainSiteParams params_;
  double cell_m_;
  long margin_ = 0;                            // cells of the flat copy's margin
  std::vector<TerrainRun> foot_, ring_;  // the footprint's and the ring's cells
  int foot_cells_ = 0, ring_cells_ = 0;
  std::vector<Eigen::Vector2d> circle_;        // 16 points on the ring's outer circle (the plane's largest sigma)
  std::vector<float> h_, sd_, known_, env_lo_, env_hi_, shared_;  // the flat copy (unknown: 0, 0, 0, +1e30, -1e30, 0)
  std::vector<float> confirmed_;  // with outliers_: 1 where a cell has confirm_looks looks
  bool outliers_ = false;
  // The lower bounds of a would-be resolved-unsafe site from its confirmed cells only (with outliers_).
  void confirmedLowerBounds(long centre, TerrainSite& site) const;
  long stride_ = 0, x0_ = 0, y0_ = 0;          // its row length, the world index of its first column and row
  std::vector<TerrainSite> judged_;            // scratch of find()
};

}  // namespace autoland
