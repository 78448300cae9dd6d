// Airborne lidar as `autoland scene import-survey` reads it: a LAS file (scenes::parseLas, every header field
// checked) gridded to a scene (scenes::surveyScene at 1 m cells) with at most 10^4 cells (a wider cloud is refused
// with its one line): the grid of a wide cloud costs seconds under the sanitizers (up to the command's limit of 10^7
// cells), which would stall the fuzzer on the reader. Input: the file (fuzz/corpus/survey_import).
#include "support.hpp"

#include <autoland/scenes/survey.hpp>

#include <string_view>

using namespace autoland;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expectOneLine([&] {
    const scenes::LasCloud cloud = scenes::parseLas(bytes, "survey.las");
    scenes::SurveyOptions o;
    o.cell_m = 1.0;
    o.max_cells = 1e4;
    scenes::surveyScene(cloud, o);
  });
  return 0;
}
