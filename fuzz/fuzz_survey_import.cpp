// Airborne lidar as `autoland scene import-survey` reads it: a LAS file (scenes::parseLas, every header field
// checked) gridded to a scene (scenes::surveyScene at 1 m cells) when its points span at most 10^4 cells: the grid
// of a wide cloud costs seconds under the sanitizers (up to its limit of 10^7 cells), which would stall the fuzzer on
// the reader. Input: the file (fuzz/corpus/survey_import).
#include "support.hpp"

#include <autoland/scenes/survey.hpp>

#include <algorithm>
#include <string_view>

using namespace autoland;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expectOneLine([&] {
    const scenes::LasCloud cloud = scenes::parseLas(bytes, "survey.las");
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : cloud.points) {
      x0 = std::min(x0, p.x * cloud.horizontal_unit_m);
      x1 = std::max(x1, p.x * cloud.horizontal_unit_m);
      y0 = std::min(y0, p.y * cloud.horizontal_unit_m);
      y1 = std::max(y1, p.y * cloud.horizontal_unit_m);
    }
    if (!cloud.points.empty() && !((x1 - x0 + 2) * (y1 - y0 + 2) <= 1e4)) return;
    scenes::SurveyOptions o;
    o.cell_m = 1.0;
    scenes::surveyScene(cloud, o);
  });
  return 0;
}
