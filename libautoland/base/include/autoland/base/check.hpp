// Parameter checks shared by every params struct: one message shape, naming who, the member and the value.
#pragma once

#include <stdexcept>
#include <string>

namespace autoland {

// Throws std::invalid_argument "<who>: <name> = <value> is outside [lo, hi]" unless lo <= value <= hi
// (NaN is outside).
inline void checkRange(const std::string& who, const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(who + ": " + name + " = " + std::to_string(value) + " is outside [" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "]");
  }
}

// Throws std::invalid_argument "<who>: <name> = <value> must be > 0" unless value > 0 (+inf passes, NaN not).
inline void checkPositive(const std::string& who, const char* name, double value) {
  if (!(value > 0.0)) throw std::invalid_argument(who + ": " + name + " = " + std::to_string(value) + " must be > 0");
}

}  // namespace autoland
