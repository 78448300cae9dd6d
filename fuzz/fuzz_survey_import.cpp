// Surveys as `autoland scene import-survey` reads them, gridded to a scene (scenes::surveyScene at 1 m cells) with at
// most 10^4 cells (a wider site is refused with its one line): the grid of a wide cloud costs seconds under the
// sanitizers (up to the command's limit of 10^7 cells), which would stall the fuzzer on the reader. Input: one byte
// choosing the reader, then the file (fuzz/corpus/survey_import): even, a LAS file (scenes::parseLas, every header
// field checked); odd, an elevation raster as GDAL opens it (scenes::readElevationRaster, a GeoTIFF, at most 10^4
// cells).
#include "support.hpp"

#include <autoland/scenes/survey.hpp>

#include <string_view>

using namespace autoland;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool raster = data[0] % 2 == 1;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  fuzz::expectOneLine([&] {
    scenes::LasCloud cloud;
    if (raster) {
      const auto file = fuzz::scratch() / "dsm.tif";
      fuzz::writeBytes(file, data + 1, size - 1);
      scenes::RasterOptions r;
      r.max_cells = 1e4;
      cloud = scenes::readElevationRaster(file, r);
    } else {
      cloud = scenes::parseLas(bytes, "survey.las");
    }
    scenes::SurveyOptions o;
    o.cell_m = 1.0;
    o.max_cells = 1e4;
    scenes::surveyScene(cloud, o);
  });
  return 0;
}
