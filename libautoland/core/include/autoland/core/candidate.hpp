// A scored landing candidate of one frame, as every detector returns it (docs/conventions.md,
// "Landing sites on disk").
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace autoland {

// What the evidence says of a site (docs/detector.md, "Sites on the terrain map"). A per-frame detector's candidates
// are kFrame: one frame's score, no claim. A site on the terrain map is resolved-safe when the upper confidence bound
// of every hazard is within the UAV's tolerance, resolved-unsafe when a lower bound exceeds one, unresolved
// otherwise.
enum class SiteState : std::uint8_t { kFrame = 0, kResolvedSafe, kUnresolved, kResolvedUnsafe };
// "frame", "resolved-safe", "unresolved", "resolved-unsafe".
const char* siteStateName(SiteState state);
// The state of a name siteStateName gives; std::invalid_argument naming the choices otherwise.
SiteState siteStateFromName(const std::string& name);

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
  SiteState state = SiteState::kFrame;  // a terrain map's verdict on the site; kFrame from a per-frame detector
};

}  // namespace autoland
