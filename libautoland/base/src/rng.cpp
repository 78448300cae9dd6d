#include <autoland/base/rng.hpp>

#include <cmath>

namespace autoland {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SplitMix64::uniform(double lo, double hi) {
  // 53 random bits into [0, 1): exact in double on every platform.
  const double u = static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

double SplitMix64::gaussian() {
  const double u1 = 1.0 - uniform(0.0, 1.0);  // (0, 1]: log is finite
  const double u2 = uniform(0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace autoland
