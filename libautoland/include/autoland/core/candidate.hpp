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
};

}  // namespace autoland
