// SplitMix64: a small, fast generator that gives the same numbers on every platform and compiler, for
// everything that must be reproducible from a seed (scenes, analytic worlds, bootstrap resamples).
// Not thread-safe: one generator per thread.
#pragma once

#include <cstdint>

namespace autoland {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  // Skips k draws at once (the state advances by a constant per draw): the generator then gives what it
  // would after k calls of next(), so that parts of one stream can be drawn in parallel.
  void discard(std::uint64_t k) { state_ += k * 0x9E3779B97F4A7C15ull; }
  double uniform(double lo, double hi);  // [lo, hi)
  // A standard normal draw (Box-Muller on two uniforms; std::normal_distribution differs between
  // standard libraries, this does not).
  double gaussian();

 private:
  std::uint64_t state_;
};

}  // namespace autoland
