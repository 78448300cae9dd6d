// Shadows looked up instead of traced (LightSettings::shadow_map_cell_m): the scene seen from the sun by parallel rays,
// one through the centre of each cell of a grid on a plane across the sun's direction, keeping how far toward the
// sun its first hit lies. A surface point is lit when the first hit in its cell is not further toward the sun than
// the point itself (give or take the surface's own rise across the cell). Exact away from shadow edges; a point within
// a cell of an edge (of a shadow, or of its own face) may fall on the other side. The grid is built in tiles of 64 x 64
// cells on first use, each once, so that a mission pays only for the part of the scene its views see, and the result
// does not depend on the order of the looks. Internal to autoland::datasets (EmbreeRenderer).
#pragma once

#include <autoland/datasets/renderer.hpp>

#include <embree3/rtcore.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

namespace autoland::datasets {

class SunShadowMap {
 public:
  // scene: committed, kept alive by the caller; sun: toward the sun; cell_m > 0. Throws std::invalid_argument where
  // the map could grow beyond 250 million cells (a gigabyte).
  SunShadowMap(RTCScene scene, const Eigen::AlignedBox3f& bounds, const Eigen::Vector3f& sun, float cell_m);

  // x: a point on a surface whose face turns toward the sun by cos_sun > 0. Thread-safe.
  bool lit(const Eigen::Vector3f& x, float cos_sun) const {
    const float fa = (x.dot(e1_) - a0_) / cell_, fb = (x.dot(e2_) - b0_) / cell_;
    // Outside the scene's bounds nothing stands toward the sun.
    const float na = static_cast<float>(tiles_a_ * kTile), nb = static_cast<float>(tiles_b_ * kTile);
    if (!(fa >= 0.0f && fb >= 0.0f && fa < na && fb < nb)) return true;
    const int ia = static_cast<int>(fa), ib = static_cast<int>(fb);
    const int ta = ia / kTile, tb = ib / kTile;
    const float first = tile(ta, tb)[(ib - tb * kTile) * kTile + (ia - ta * kTile)];
    // The surface rises toward the sun by tan(its angle to the sun) per metre across: up to a cell's worth between the
    // point and its cell's centre (bounded, so that grazing faces do not see through what stands on them).
    const float tan_sun = std::sqrt(std::max(0.0f, 1.0f - cos_sun * cos_sun)) / cos_sun;
    return first <= x.dot(s_) + 2e-3f + cell_ * std::min(tan_sun, 8.0f);
  }

 private:
  static constexpr int kTile = 64;

  const float* tile(int ta, int tb) const {
    const std::size_t i = static_cast<std::size_t>(tb) * tiles_a_ + ta;
    if (const float* t = ready_[i].load(std::memory_order_acquire)) return t;
    return buildTile(i, ta, tb);
  }
  const float* buildTile(std::size_t i, int ta, int tb) const;

  RTCScene scene_;
  Eigen::Vector3f s_, e1_, e2_;
  float cell_, a0_, b0_, top_;
  int tiles_a_ = 0, tiles_b_ = 0;
  mutable std::vector<std::unique_ptr<float[]>> tiles_;  // built under build_mutex_, then published in ready_
  std::unique_ptr<std::atomic<const float*>[]> ready_;
  mutable std::mutex build_mutex_;
};

// The map that light asks for (null where its shadows are traced, or off). Throws std::invalid_argument where its cell
// is not 0 to 1 m.
std::unique_ptr<SunShadowMap> sunShadowMapFor(const LightSettings& light, RTCScene scene, const Eigen::AlignedBox3f& bounds,
                                              const Eigen::Vector3f& sun);

}  // namespace autoland::datasets
