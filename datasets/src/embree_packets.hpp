// Lanes of Embree's 8-wide ray packets, as the renderer and its sun's shadow map cast them. Internal to
// autoland::datasets.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>

#include <limits>

namespace autoland::datasets {

// Lane k of an intersection packet: from o along d, unbounded, no hit yet.
inline void aimHitLane(RTCRayHit8& rh, int k, const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
  rh.ray.org_x[k] = o.x();
  rh.ray.org_y[k] = o.y();
  rh.ray.org_z[k] = o.z();
  rh.ray.dir_x[k] = d.x();
  rh.ray.dir_y[k] = d.y();
  rh.ray.dir_z[k] = d.z();
  rh.ray.tnear[k] = 0.0f;
  rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
  rh.ray.time[k] = 0.0f;
  rh.ray.mask[k] = 0xFFFFFFFFu;
  rh.ray.id[k] = static_cast<unsigned>(k);
  rh.ray.flags[k] = 0;
  rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace autoland::datasets
