// The scene generator's shapes and draws (generator.cpp): poses, draws in a fixed order, rock chunks, and the foliage
// over a crown's hull. Internal to the scenes library.
#pragma once

#include <autoland/base/rng.hpp>
#include <autoland/scenes/trimesh.hpp>

#include <cstdint>
#include <initializer_list>

namespace autoland::scenes::gen {

using Rng = SplitMix64;

Eigen::Isometry3d pose(const Eigen::Vector3d& t, double yaw = 0.0, double roll = 0.0, double pitch = 0.0);

// The order of draws is part of what a seed means. C++ leaves the order in which a call's arguments (and an
// overloaded operator's operands) are evaluated unspecified, and the first builds drew inside argument lists:
// gcc evaluated them last to first, clang first to last, so a clang build drew other scenes from the same seed.
// Every draw is now sequenced, in the order gcc drew it, so that the seeds keep giving the scenes and datasets
// they gave: draw3 and draw2 draw the last coordinate first unless told kInOrder (a braced list, which C++
// evaluates in order).
enum class DrawOrder { kLastFirst, kInOrder };
struct Range {
  double lo, hi;
};
Eigen::Vector3d draw3(Rng& rng, Range x, Range y, Range z);
Eigen::Vector2d draw2(Rng& rng, Range x, Range y, DrawOrder order = DrawOrder::kLastFirst);

// Power-law sizes between lo and hi: p(s) ~ s^-2.5, many small stones and few blocks.
double rockSize(Rng& rng, double lo, double hi);
// An irregular convex chunk of about `size` across: the hull of points in a squashed ellipsoid.
TriMesh rockChunk(Rng& rng, double size, int points = 18);

// A seed from an object's own numbers, so that a part of it drawn from its own stream leaves the scene's stream (and
// so every other object of the scene) as it was.
std::uint64_t seedFrom(std::initializer_list<double> values);

// Leaf clumps over the upper faces (up to 72 deg) of a crown's (or a bush's) hull, about spacing_m apart: foliage is
// rough at the scale of a UAV's footprint, where the hull alone would offer square metres of rigid plane on top of a
// tree (from 2026-12-24; docs/scenes.md, "Vegetation"). Each clump a small convex chunk, 0.2 to 0.4 m in radius,
// turned at random, centred on the hull's surface or up to 0.7 of its radius out of it.
TriMesh foliage(const TriMesh& hull, std::uint64_t seed, double spacing_m);
inline constexpr double kLeafSpacingM = 0.35;  // the generator's: no 0.4 m footprint flat on a crown (generator_test)

}  // namespace autoland::scenes::gen
