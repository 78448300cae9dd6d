// The procedural looks' texture factor as EmbreeRenderer::render shades it, exposed to the renderer's tests: the
// vector path (AVX2, where the CPU has it) must give the scalar path's value bit for bit, so that a dataset does not
// depend on the CPU that rendered it. Internal to autoland::datasets.
#pragma once

#include <autoland/datasets/renderer.hpp>

#include <Eigen/Core>

#include <limits>

namespace autoland::datasets {

enum class TexturePath { kAuto, kScalar };

// Material m's texture factor (around 1) at x (world frame, metres), band-limited to a pixel footprint of footprint_m,
// octaves coarser than max_cell_m left out.
float proceduralTexture(Material m, const Eigen::Vector3f& x, float footprint_m,
                        float max_cell_m = std::numeric_limits<float>::infinity(), TexturePath path = TexturePath::kAuto);
// Whether kAuto takes the vector path on this CPU.
bool vectorTextureAvailable();

}  // namespace autoland::datasets
