// Hinzmann's obstacle hazard h_o: the clearance between the sampled scene points that stand above a site's
// plane and its approach (straight to h_a above the site, then down), and the footprint's radius test.
// Internal to autoland::baselines: hinzmann.cpp uses the index, the tests compare it with the brute force
// it replaced, and they build the sites they compare with the detector's own footprint plane.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace autoland::baselines::detail {

// One site's approach and the plane of its footprint. Obstacles are the points farther than reff from the
// site horizontally and more than obstacle_above_m above the plane (mean, unit normal n).
struct ApproachQuery {
  Eigen::Vector3d uav, above, site;
  Eigen::Vector3d mean, n;
  double reff = 0.0;
  double obstacle_above_m = 0.0;
};

// std::hypot(dx, dy) <= r, the same answer, with hypot called only near the rim: the footprint search
// asks this of every pixel in its window. dx^2 + dy^2 and r^2 (normal numbers for any r above 1e-150) are
// a few ulps off at most and hypot one, so only within 1e-9 of the rim can the squares disagree with it.
inline bool hypotAtMost(double dx, double dy, double r) {
  const double d2 = dx * dx + dy * dy, r2 = r * r;
  if (d2 < r2 * (1.0 - 1e-9)) return true;
  if (d2 > r2 * (1.0 + 1e-9)) return false;
  return std::hypot(dx, dy) <= r;
}

// A footprint's PCA plane (step 5): the points' mean, the unit normal (z up) of least variance, its slope from
// the vertical and the RMS distance of the points from the plane.
struct FootprintPlane {
  Eigen::Vector3d mean, n;
  double slope_rad = 0.0;
  double rms_m = 0.0;
};
FootprintPlane footprintPlane(const std::vector<Eigen::Vector3d>& pts);

double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// h_o = 1 when the clearance is under reff, falling linearly to 0 at reff + d_c.
double obstacleHazard(double clearance, double reff, double d_c_m);

// The least clearance whose h_o is exactly 0: farther obstacles cannot change h_o.
double obstacleCutoff(double reff, double d_c_m);

// The smallest distance from an obstacle among `samples` to either leg of the approach, every point
// tried (infinity when there is none): process()'s loop before the index.
double approachClearanceBruteForce(const std::vector<Eigen::Vector3d>& samples, const ApproachQuery& q);

// The same clearance from a k-d tree over the samples. Below `cutoff` it is the brute force's double
// exactly (the same points through the same expressions); otherwise it is at least cutoff, possibly
// infinity. With cutoff = obstacleCutoff(reff, d_c) both give the same h_o.
class ApproachObstacleIndex {
 public:
  explicit ApproachObstacleIndex(std::vector<Eigen::Vector3d> samples);
  double clearance(const ApproachQuery& q, double cutoff) const;

 private:
  // A node holds points_[begin, end) and their bounding box; an inner node's children are `left` and
  // left + 1, a leaf has left < 0.
  struct Node {
    Eigen::Vector3d lo, hi;
    int begin = 0, end = 0, left = -1;
  };
  void split(int node);

  std::vector<Eigen::Vector3d> points_;  // the samples in tree order
  std::vector<Node> nodes_;              // nodes_[0] is the root
  double scale_ = 0.0;                   // the largest coordinate magnitude among the samples
};

}  // namespace autoland::baselines::detail
