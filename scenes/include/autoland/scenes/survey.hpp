// Real survey data as scenes: airborne lidar point clouds (LAS 1.2 to 1.4, read from the ASPRS specification)
// gridded to a 2.5D surface mesh with classes from the ASPRS codes (docs/scenes.md, "Survey sites").
#pragma once

#include <autoland/scenes/scene.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace autoland::scenes {

struct LasPoint {
  double x = 0, y = 0, z = 0;      // the file's coordinates (scale and offset applied), in its own units
  std::uint8_t classification = 0;  // the ASPRS code (formats 0 to 5: the low 5 bits)
  std::uint8_t return_number = 0, number_of_returns = 0;
  bool withheld = false;            // the withheld flag: to be ignored, as the specification says
  std::array<std::uint16_t, 3> rgb{};  // formats 2, 3, 7, 8; zero otherwise
};

struct LasCloud {
  int version_major = 1, version_minor = 2;
  int point_format = 0;
  int record_length = 0;
  std::string system_id, software;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones(), offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d header_min = Eigen::Vector3d::Zero(), header_max = Eigen::Vector3d::Zero();
  // Units of the coordinate system the header declares (GeoTIFF keys or OGC WKT): metres per horizontal and per
  // vertical unit, and their names; 1 and "metre (assumed: the file declares no unit)" when it declares none.
  double horizontal_unit_m = 1.0, vertical_unit_m = 1.0;
  std::string horizontal_unit = "metre (assumed: the file declares no unit)", vertical_unit = horizontal_unit;
  bool has_rgb = false;
  std::vector<LasPoint> points;
  // A cloud made from a raster (readElevationRaster): what it was ("GTiff elevation raster, ..."), and its cell (the
  // file's units), the grid's cell when none is given; 0 for a LAS file.
  std::string description;
  double cell_size = 0.0;
};

// A LAS file's bytes (name for the messages). Every header field that the reading depends on is checked against the
// specification and the file's size: the signature, version 1.0 to 1.4, the header size for the version, the VLRs
// within the header's space, the point format (0 to 3, 6 to 8; compressed LAZ and the waveform formats are refused),
// the record length at least the format's, the point count the file can hold, finite non-zero scales. Throws IoError,
// one line naming the file and the field.
LasCloud parseLas(std::string_view bytes, const std::string& name);
LasCloud readLas(const std::filesystem::path& las);

// The ASPRS class codes onto the nine classes (docs/scenes.md): 2 ground, 8 model key points, 12 overlap, 20 ignored
// ground and 21 snow Terrain; 3 low and 4 medium vegetation Flora, 5 high vegetation Trees; 6 building Houses; 10
// rail, 11 road surface and 17 bridge deck Roads; 9 water, 13 to 16 wires and towers, 19 overhead structures Other;
// 0 and 1 (not classified: canopy, roofs or ground, unknown) Other. 7 and 18 (noise) and 22 (temporal exclusion)
// are dropped (-1). classes_json overrides codes: {"codes": {"1": "Houses", "64": "Rocks", "7": "drop"}, "default":
// "Terrain"} ("default" for every code the standard leaves unmapped); a code neither maps is an error.
struct AsprsClassMap {
  std::array<int, 256> to_class{};  // SemanticClass id, or -1: dropped
  static AsprsClassMap standard();
  static AsprsClassMap fromJson(const std::filesystem::path& classes_json);  // standard(), overridden
};

struct SurveyOptions {
  // The grid's cell (metres, 0.05 to 100); none: the smallest of 0.25, 0.5, 1, 2, 4 m with at most 10 % empty cells.
  std::optional<double> cell_m;
  // A square window in the file's own coordinates (its units): x0, y0 (lower corner) and side; none: the whole cloud.
  std::optional<std::array<double, 3>> window;
  std::filesystem::path classes_json;  // AsprsClassMap overrides
  // An elevation raster's companions (readElevationRaster): an orthophoto for colour, a class raster of ASPRS codes.
  std::filesystem::path ortho, class_raster;
  double max_cells = 1e7;  // a grid of more cells is refused (std::invalid_argument; the density's choice skips it)
};

// An elevation raster (a DSM: GeoTIFF, or any raster GDAL reads, band 1 the height) as a cloud of one point at each
// cell's centre that holds a value (nodata and non-finite cells are holes, filled and marked as a LAS cloud's are).
// Units from its coordinate system (a geographic one is refused) and its band's unit type (m, ft, US-ft; none: the
// horizontal unit). ortho: an orthophoto in the same coordinate system (bands 1 to 3 red, green, blue; one band grey),
// sampled at each cell's centre; class_raster: ASPRS codes on the same grid (without one every cell is ground, and the
// truth judges the surface's shape alone). window as SurveyOptions'. IoError, one line naming the file: not a raster,
// no georeferencing, a rotated grid, a window outside it, every cell nodata, a class raster on another grid.
struct RasterOptions {
  std::filesystem::path ortho, class_raster;
  std::optional<std::array<double, 3>> window;
  double max_cells = 2e7;  // a raster (or window) of more cells is refused (IoError)
};
LasCloud readElevationRaster(const std::filesystem::path& dsm, const RasterOptions& options);

// What survey import did, for scene.json's "source" and the command's summary.
struct SurveySummary {
  std::size_t points_read = 0, points_used = 0, points_dropped = 0;  // dropped: noise, withheld, outside the window
  int cells_x = 0, cells_y = 0;
  std::size_t cells_filled = 0;  // cells without a point, filled from their neighbours (objects of kind "survey_filled")
  double cell_m = 0;
  Eigen::Vector3d origin_file = Eigen::Vector3d::Zero();  // the local origin in the file's coordinates
  std::string format, units;  // "LAS 1.2, point format 3"; the horizontal unit's name
  std::string colours;        // where the surface's colours come from
};

// The cloud gridded to a 2.5D surface at cell_m: a vertex at each cell's centre at its highest point (the surface
// the UAV sees from above), two triangles per four neighbouring cells, each triangle of the class most of its
// cells have (ties: its highest cell's). Cells without a point take the mean height of their measured
// neighbours, grown inward, and the triangles with a filled cell are objects of kind "survey_filled"
// (unmeasured: the truth counts them as unknown). A cloud with colours (formats 2, 3, 7, 8) gives the surface a texture
// of one texel a cell, the highest point's colour (filled cells: their neighbours' mean). Coordinates in metres, shifted to a local
// origin: x, y from the grid's lower corner, z from the lowest point used. Throws std::invalid_argument for a bad
// cell or window (one line), IoError when the window holds no point.
Scene surveyScene(const LasCloud& cloud, const SurveyOptions& options, SurveySummary* summary = nullptr);

// `autoland scene import-survey`: readLas (a file that starts "LASF") or readElevationRaster, then surveyScene, with scene.json's "source" (the file, its format, units,
// the local origin in its coordinates, the window, the grid and how many cells were filled).
Scene importSurvey(const std::filesystem::path& file, const SurveyOptions& options, SurveySummary* summary = nullptr);

}  // namespace autoland::scenes
