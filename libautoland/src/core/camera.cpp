#include <autoland/core/camera.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace autoland {

void PinholeCamera::validate() const {
  auto fail = [](const std::string& what, double value) {
    throw std::invalid_argument("PinholeCamera::validate: " + what + " = " + std::to_string(value));
  };
  if (width <= 0 || width > 100000) fail("width", width);
  if (height <= 0 || height > 100000) fail("height", height);
  if (!std::isfinite(fx) || fx <= 0.0) fail("fx", fx);
  if (!std::isfinite(fy) || fy <= 0.0) fail("fy", fy);
  if (!std::isfinite(cx)) fail("cx", cx);
  if (!std::isfinite(cy)) fail("cy", cy);
}

}  // namespace autoland
