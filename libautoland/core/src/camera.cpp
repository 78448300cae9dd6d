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
  // A focal length beyond 10^7 px (a field of view below 0.006 degrees at 1,000 px) is no camera.
  if (!std::isfinite(fx) || fx <= 0.0 || fx > 1e7) fail("fx", fx);
  if (!std::isfinite(fy) || fy <= 0.0 || fy > 1e7) fail("fy", fy);
  // The principal point may lie outside the image (a cropped sensor), but within ten images of it.
  if (!std::isfinite(cx) || std::fabs(cx) > 10.0 * width) fail("cx", cx);
  if (!std::isfinite(cy) || std::fabs(cy) > 10.0 * height) fail("cy", cy);
}

}  // namespace autoland
