// A scored landing candidate of one frame, as every detector returns it (docs/conventions.md,
// "Landing sites on disk").
#pragma once

#include <Eigen/Core>

namespace autoland {

struct Candidate {
  int u = 0;                                   // pixel column of the site in its frame
  int v = 0;                                   // pixel row
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // back-projected site in the world frame (m)
  double score = 0.0;                          // in [0, 1], higher is better
  // What the sensor can tell at the range the site was seen from (autoland/core/depth_noise.hpp); all 0 and
  // resolved when the frame came without a depth sigma map (exact depth, or an unknown sensor).
  double sigma_height_m = 0.0;    // sigma of p_W.z: the depth's sigma along the pixel's ray, projected on z_W
  double sigma_flatness_m = 0.0;  // sigma of a depth step between two points of the footprint (sqrt(2) sigma_z)
  bool resolved = true;           // the flatness test resolves the tolerance there (a step the UAV cannot stand)
};

}  // namespace autoland
