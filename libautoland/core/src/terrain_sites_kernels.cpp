#include "terrain_sites_kernels.hpp"

#include <algorithm>
#include <cmath>

namespace autoland::terrain_kernels {

void planeSums(const Window& w, long centre, const Run* runs, std::size_t n_runs, PlaneSums& out) {
  out = PlaneSums();
  for (std::size_t r = 0; r < n_runs; ++r) {
    const Run& run = runs[r];
    const float* h = w.h + centre + run.at;
    const float* sd = w.sd + centre + run.at;
    const float* k = w.known + centre + run.at;
    const float* m = w.shared + centre + run.at;
    float w0 = 0, wx = 0, wxx = 0, wz = 0, wxz = 0, v = 0, kn = 0, sh = 0;
    for (int j = 0; j < run.len; ++j) {
      const float var = std::max(1e-12f, sd[j] * sd[j]), wt = k[j] / var, x = static_cast<float>(run.dx + j);
      w0 += wt;
      wx += wt * x;
      wxx += wt * x * x;
      wz += wt * h[j];
      wxz += wt * x * h[j];
      v += k[j] * var;
      kn += k[j];
      sh += m[j];
    }
    const double y = run.dy;
    out.n00 += wxx;
    out.n01 += wx * y;
    out.n02 += wx;
    out.n11 += w0 * y * y;
    out.n12 += w0 * y;
    out.n22 += w0;
    out.b0 += wxz;
    out.b1 += wz * y;
    out.b2 += wz;
    out.sum_var += v;
    out.sum_shared += sh;
    out.known += static_cast<int>(kn + 0.5f);
  }
}

void footprintBounds(const Window& w, long centre, const Run* runs, std::size_t n_runs, float pa, float pb, float pc, float zs,
                     float zu, float spf, Bounds& out) {
  out = Bounds();
  float value = 0, hi = 0, lo = 0;
  for (std::size_t r = 0; r < n_runs; ++r) {
    const Run& run = runs[r];
    const long i0 = centre + run.at;
    const float *h = w.h + i0, *sd = w.sd + i0, *k = w.known + i0, *eh = w.env_hi + i0, *el = w.env_lo + i0;
    const float row_at = pb * run.dy + pc;
    float ex = 0, kn = 0;
    for (int j = 0; j < run.len; ++j) {
      const float at = pa * (run.dx + j) + row_at, d = h[j] - at, rr = std::fabs(d), s = sd[j] + spf;
      value = std::max(value, k[j] * rr);
      hi = std::max(hi, k[j] * (rr + zs * s));
      hi = std::max(hi, eh[j] - at + zs * spf);
      hi = std::max(hi, at - el[j] + zs * spf);
      lo = std::max(lo, k[j] * (rr - zu * s));
      ex += k[j] * (d * d - sd[j] * sd[j]);
      kn += k[j];
    }
    out.excess += ex;
    out.known += static_cast<int>(kn + 0.5f);
  }
  out.value = value;
  out.hi = hi;
  out.lo = lo;
}

void ringBounds(const Window& w, long centre, const Run* runs, std::size_t n_runs, float pa, float pb, float pc, float zs,
                float zu, float spf, Bounds& out) {
  out = Bounds();
  float value = 0, hi = 0, lo = 0;
  for (std::size_t r = 0; r < n_runs; ++r) {
    const Run& run = runs[r];
    const long i0 = centre + run.at;
    const float *h = w.h + i0, *sd = w.sd + i0, *k = w.known + i0, *eh = w.env_hi + i0;
    const float row_at = pb * run.dy + pc;
    float kn = 0;
    for (int j = 0; j < run.len; ++j) {
      const float at = pa * (run.dx + j) + row_at, up = h[j] - at, s = sd[j] + spf;
      value = std::max(value, k[j] * up);
      hi = std::max(hi, k[j] * (up + zs * s));
      hi = std::max(hi, eh[j] - at + zs * spf);
      lo = std::max(lo, k[j] * (up - zu * s));
      kn += k[j];
    }
    out.known += static_cast<int>(kn + 0.5f);
  }
  out.value = value;
  out.hi = hi;
  out.lo = lo;
}

}  // namespace autoland::terrain_kernels
