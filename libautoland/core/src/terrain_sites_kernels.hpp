// The inner loops of the terrain-site search (terrain_sites.cpp) over the flat copy of the window: runs of cells
// along rows, unknown cells masked by known = 0 (their height and sigma 0, their envelope -1e30 / +1e30), so that the
// loops have no branch and no NaN. Compiled with -ffinite-math-only -fno-signed-zeros (their inputs are finite by
// construction), which lets the compiler vectorise the max reductions. Internal to autoland::core.
#pragma once

#include <autoland/core/terrain_sites.hpp>

#include <cstddef>

namespace autoland::terrain_kernels {

using Run = TerrainRun;

struct Window {
  const float* h;       // heights (0 unknown)
  const float* sd;      // sigmas (0 unknown)
  const float* known;   // 1 or 0
  const float* env_lo;  // what the cell's top surface is known to stay above (+1e30 unknown)
  const float* env_hi;  // ... to reach (-1e30 unknown)
  const float* shared;  // cells that share its errors (0 unknown)
};

// The weighted normal equations of z = a x + b y + c (x, y in cells): n = [xx xy x; xy yy y; x y 1], b = [xz yz z],
// weights 1 / max(1e-12, sd^2); the known cells' count, summed variance and summed shared count.
struct PlaneSums {
  double n00 = 0, n01 = 0, n02 = 0, n11 = 0, n12 = 0, n22 = 0, b0 = 0, b1 = 0, b2 = 0, sum_var = 0, sum_shared = 0;
  int known = 0;
};
void planeSums(const Window& w, long centre, const Run* runs, std::size_t n_runs, PlaneSums& out);

// Each cell's distance from the plane at (pa x + pb y + pc; x, y in cells) and its bounds: r + zs (sd + spf),
// env_hi - at + zs spf, at - env_lo + zs spf for the upper, r - zu (sd + spf) for the lower.
struct Bounds {
  float value = 0, hi = 0, lo = 0;
  double excess = 0;  // sum of d^2 - sd^2 (the roughness beyond the noise)
  int known = 0;
};
void footprintBounds(const Window& w, long centre, const Run* runs, std::size_t n_runs, float pa, float pb, float pc, float zs,
                     float zu, float spf, Bounds& out);
// The rise above the plane (signed, not its size) and its bounds, for the ring.
void ringBounds(const Window& w, long centre, const Run* runs, std::size_t n_runs, float pa, float pb, float pc, float zs,
                float zu, float spf, Bounds& out);

}  // namespace autoland::terrain_kernels
