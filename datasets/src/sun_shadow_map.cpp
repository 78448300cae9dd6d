#include "sun_shadow_map.hpp"
#include "embree_packets.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace autoland::datasets {

SunShadowMap::SunShadowMap(RTCScene scene, const Eigen::AlignedBox3f& bounds, const Eigen::Vector3f& sun, float cell_m)
    : scene_(scene), s_(sun.normalized()), cell_(cell_m) {
  e1_ = (std::fabs(s_.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX()).cross(s_).normalized();
  e2_ = s_.cross(e1_);
  float a1 = -std::numeric_limits<float>::infinity(), b1 = a1, top = a1;
  a0_ = b0_ = std::numeric_limits<float>::infinity();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3f x = bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c));
    a0_ = std::min(a0_, x.dot(e1_)), a1 = std::max(a1, x.dot(e1_));
    b0_ = std::min(b0_, x.dot(e2_)), b1 = std::max(b1, x.dot(e2_));
    top = std::max(top, x.dot(s_));
  }
  a0_ -= cell_, b0_ -= cell_;
  top_ = top + 1.0f;
  const double na = std::ceil((a1 - a0_) / cell_) + 2, nb = std::ceil((b1 - b0_) / cell_) + 2;
  // At most a gigabyte of first hits, should the views see every cell.
  if (!(na * nb <= 2.5e8)) {
    throw std::invalid_argument("LightSettings: a shadow map of " + std::to_string(cell_m) + " m cells over this scene would hold " +
                                std::to_string(static_cast<long long>(na * nb)) + " cells (at most 250 million): use larger cells");
  }
  tiles_a_ = static_cast<int>(std::ceil(na / kTile)), tiles_b_ = static_cast<int>(std::ceil(nb / kTile));
  tiles_.resize(static_cast<std::size_t>(tiles_a_) * tiles_b_);
  ready_ = std::make_unique<std::atomic<const float*>[]>(tiles_.size());
  for (std::size_t i = 0; i < tiles_.size(); ++i) ready_[i].store(nullptr, std::memory_order_relaxed);
}

const float* SunShadowMap::buildTile(std::size_t i, int ta, int tb) const {
  const std::lock_guard<std::mutex> lock(build_mutex_);
  if (tiles_[i]) return tiles_[i].get();
  auto out = std::make_unique<float[]>(kTile * kTile);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // parallel rays, side by side
  for (int j = 0; j < kTile; ++j) {
    for (int i0 = 0; i0 < kTile; i0 += 8) {
      alignas(32) int valid[8];
      RTCRayHit8 rh;
      for (int k = 0; k < 8; ++k) {
        valid[k] = -1;
        const float a = a0_ + (static_cast<float>(ta * kTile + i0 + k) + 0.5f) * cell_;
        const float b = b0_ + (static_cast<float>(tb * kTile + j) + 0.5f) * cell_;
        aimHitLane(rh, k, a * e1_ + b * e2_ + top_ * s_, -s_);
      }
      rtcIntersect8(valid, scene_, &ctx, &rh);
      for (int k = 0; k < 8; ++k) {
        out[j * kTile + i0 + k] =
            rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID ? -std::numeric_limits<float>::infinity() : top_ - rh.ray.tfar[k];
      }
    }
  }
  tiles_[i] = std::move(out);
  ready_[i].store(tiles_[i].get(), std::memory_order_release);
  return tiles_[i].get();
}

std::unique_ptr<SunShadowMap> sunShadowMapFor(const LightSettings& light, RTCScene scene, const Eigen::AlignedBox3f& bounds,
                                              const Eigen::Vector3f& sun) {
  if (!(light.shadow_map_cell_m >= 0.0 && light.shadow_map_cell_m <= 1.0)) {
    throw std::invalid_argument("LightSettings: the shadow map's cell must be 0 (shadows traced) to 1 m");
  }
  if (!light.shadows || light.shadow_map_cell_m == 0.0) return nullptr;
  return std::make_unique<SunShadowMap>(scene, bounds, sun, static_cast<float>(light.shadow_map_cell_m));
}

}  // namespace autoland::datasets
