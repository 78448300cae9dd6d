// Elevation rasters (a DSM as GeoTIFF, or any raster GDAL reads) as survey clouds: one point at each valid cell's
// centre, with an orthophoto's colour and a class raster's ASPRS code where given. GDAL's C API, here only.
#include <autoland/scenes/survey.hpp>

#include <autoland/base/errors.hpp>

#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace autoland::scenes {
namespace fs = std::filesystem;

namespace {

// One dataset open, closed on scope exit; GDAL's messages go to IoError instead of stderr.
struct Raster {
  GDALDatasetH ds = nullptr;
  std::string name;
  double gt[6] = {0, 1, 0, 0, 0, 1};
  int width = 0, height = 0, bands = 0;
  ~Raster() {
    if (ds) GDALClose(ds);
  }
};

std::unique_ptr<Raster> openRaster(const fs::path& file, const char* what) {
  static std::once_flag registered;
  std::call_once(registered, [] {
    // PROJ, under GDAL, prints its own errors to stderr (a GeoTIFF naming a unit PROJ's database lacks): silenced
    // unless the user set PROJ_DEBUG; what matters reaches the IoError through GDAL.
    setenv("PROJ_DEBUG", "0", 0);
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);  // GDAL's messages come back in the IoError
  });
  if (!fs::exists(file)) throw IoError(file.string() + ": no such file");
  auto r = std::make_unique<Raster>();
  r->name = file.string();
  CPLErrorReset();
  r->ds = GDALOpenEx(r->name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  if (!r->ds) {
    throw IoError(r->name + ": not a raster GDAL reads (" + std::string(CPLGetLastErrorMsg()).substr(0, 160) + ")");
  }
  r->width = GDALGetRasterXSize(r->ds);
  r->height = GDALGetRasterYSize(r->ds);
  r->bands = GDALGetRasterCount(r->ds);
  if (r->bands < 1 || r->width < 1 || r->height < 1) throw IoError(r->name + ": the " + what + " has no raster band");
  if (GDALGetGeoTransform(r->ds, r->gt) != CE_None) {
    throw IoError(r->name + ": the " + what + " has no georeferencing (no geotransform: a world file or GeoTIFF tags)");
  }
  if (r->gt[2] != 0.0 || r->gt[4] != 0.0) {
    throw IoError(r->name + ": the " + what + " is rotated (its geotransform has rotation terms; gdalwarp it north up)");
  }
  if (!(std::isfinite(r->gt[0]) && std::isfinite(r->gt[3]) && std::fabs(r->gt[1]) > 0.0 && std::fabs(r->gt[5]) > 0.0 &&
        std::isfinite(r->gt[1]) && std::isfinite(r->gt[5]))) {
    throw IoError(r->name + ": the " + what + "'s geotransform is not finite or has a zero cell size");
  }
  return r;
}

// A band's cells in [x0, x0 + w) x [y0, y0 + h) as doubles.
std::vector<double> readBand(const Raster& r, int band, int x0, int y0, int w, int h) {
  std::vector<double> v(static_cast<std::size_t>(w) * h);
  CPLErrorReset();
  if (GDALRasterIO(GDALGetRasterBand(r.ds, band), GF_Read, x0, y0, w, h, v.data(), w, h, GDT_Float64, 0, 0) != CE_None) {
    throw IoError(r.name + ": cannot read band " + std::to_string(band) + " (" + std::string(CPLGetLastErrorMsg()).substr(0, 160) + ")");
  }
  return v;
}

// Metres per unit of a unit's name (a band's unit type or a spatial reference's linear unit); 0 when unknown.
double unitMetres(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (name == "m" || name == "metre" || name == "meter" || name == "metres" || name == "meters") return 1.0;
  if (name == "ft" || name == "foot" || name == "feet" || name == "international foot") return 0.3048;
  if (name == "us-ft" || name == "ftus" || name == "us survey foot" || name == "foot_us") return 1200.0 / 3937.0;
  return 0.0;
}

// The horizontal unit from the raster's spatial reference; a geographic one (degrees) is refused.
void horizontalUnits(const Raster& r, LasCloud& c) {
  OGRSpatialReferenceH srs = GDALGetSpatialRef(r.ds);
  if (!srs) return;  // none declared: metres assumed, as LasCloud's default says
  if (OSRIsGeographic(srs)) {
    throw IoError(r.name + ": the raster is in geographic coordinates (degrees); reproject it to a projected system (gdalwarp -t_srs)");
  }
  char* unit = nullptr;
  const double metres = OSRGetLinearUnits(srs, &unit);
  if (!(metres > 0.0) || !std::isfinite(metres)) throw IoError(r.name + ": its coordinate system's linear unit is not usable");
  c.horizontal_unit_m = metres;
  c.horizontal_unit = unit ? unit : "unnamed unit";
  c.vertical_unit_m = metres;
  c.vertical_unit = c.horizontal_unit;
}

// The cells of r that a window (the file's units) covers, clipped to the raster; the whole raster without one.
struct CellRange {
  int x0 = 0, y0 = 0, w = 0, h = 0;
};
CellRange cellRange(const Raster& r, const std::optional<std::array<double, 3>>& window) {
  CellRange c{0, 0, r.width, r.height};
  if (!window) return c;
  const auto& w = *window;
  // Columns and rows whose centres lie in the window (either axis may run backwards).
  const double ca = ((w[0] - r.gt[0]) / r.gt[1]) - 0.5, cb = ((w[0] + w[2] - r.gt[0]) / r.gt[1]) - 0.5;
  const double ra = ((w[1] - r.gt[3]) / r.gt[5]) - 0.5, rb = ((w[1] + w[2] - r.gt[3]) / r.gt[5]) - 0.5;
  const double c0 = std::ceil(std::min(ca, cb)), c1 = std::floor(std::max(ca, cb)), r0 = std::ceil(std::min(ra, rb)),
               r1 = std::floor(std::max(ra, rb));
  const double x0 = std::max(0.0, c0), x1 = std::min(r.width - 1.0, c1), y0 = std::max(0.0, r0), y1 = std::min(r.height - 1.0, r1);
  if (!(x1 >= x0 && y1 >= y0)) throw IoError(r.name + ": the window lies outside the raster");
  return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0) + 1, static_cast<int>(y1 - y0) + 1};
}

// The orthophoto's colour at each point (nearest cell, the same coordinate system as the DSM); black outside it.
void colourPoints(const fs::path& ortho, LasCloud& cloud) {
  const auto r = openRaster(ortho, "orthophoto");
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const LasPoint& p : cloud.points) {
    lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  }
  const auto col = [&](double x) { return static_cast<long>(std::floor((x - r->gt[0]) / r->gt[1])); };
  const auto row = [&](double y) { return static_cast<long>(std::floor((y - r->gt[3]) / r->gt[5])); };
  const long c0 = std::max(0L, std::min(col(lo_x), col(hi_x))), c1 = std::min<long>(r->width - 1, std::max(col(lo_x), col(hi_x)));
  const long r0 = std::max(0L, std::min(row(lo_y), row(hi_y))), r1 = std::min<long>(r->height - 1, std::max(row(lo_y), row(hi_y)));
  if (c1 < c0 || r1 < r0) throw IoError(r->name + ": the orthophoto does not cover the elevation raster");
  const int w = static_cast<int>(c1 - c0 + 1), h = static_cast<int>(r1 - r0 + 1);
  if (static_cast<double>(w) * h > 1e8) throw IoError(r->name + ": the orthophoto's part over the site exceeds 10^8 cells (a --window narrows it)");
  std::vector<std::vector<double>> bands;
  for (int b = 1; b <= std::min(3, r->bands); ++b) bands.push_back(readBand(*r, b, static_cast<int>(c0), static_cast<int>(r0), w, h));
  double brightest = 0;
  for (const auto& b : bands) {
    for (const double v : b) brightest = std::max(brightest, std::isfinite(v) ? v : 0.0);
  }
  const double scale = brightest > 255.0 ? 65535.0 / std::max(brightest, 65535.0) : 1.0;  // 8-bit values stay 8-bit
  for (LasPoint& p : cloud.points) {
    const long c = col(p.x) - c0, rr = row(p.y) - r0;
    if (c < 0 || rr < 0 || c >= w || rr >= h) continue;
    for (int k = 0; k < 3; ++k) {
      const double v = bands[std::min<std::size_t>(static_cast<std::size_t>(k), bands.size() - 1)][static_cast<std::size_t>(rr) * w + c];
      p.rgb[k] = static_cast<std::uint16_t>(std::clamp(std::isfinite(v) ? v * scale : 0.0, 0.0, 65535.0));
    }
  }
  cloud.has_rgb = true;
}

}  // namespace

LasCloud readElevationRaster(const fs::path& dsm, const RasterOptions& o) {
  const auto r = openRaster(dsm, "elevation raster");
  LasCloud cloud;
  horizontalUnits(*r, cloud);
  GDALRasterBandH band = GDALGetRasterBand(r->ds, 1);
  if (const char* unit = GDALGetRasterUnitType(band); unit && *unit) {
    const double m = unitMetres(unit);
    if (m == 0.0) throw IoError(r->name + ": its heights' unit '" + std::string(unit).substr(0, 40) + "' is not one this reads (m, ft, US-ft)");
    cloud.vertical_unit_m = m;
    cloud.vertical_unit = unit;
  }
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  const CellRange range = cellRange(*r, o.window);
  if (static_cast<double>(range.w) * range.h > o.max_cells) {
    throw IoError(r->name + ": " + std::to_string(range.w) + " x " + std::to_string(range.h) + " cells is over " +
                  std::to_string(static_cast<long long>(o.max_cells)) + " (a --window narrows it)");
  }
  const std::vector<double> z = readBand(*r, 1, range.x0, range.y0, range.w, range.h);
  std::vector<double> codes;
  if (!o.class_raster.empty()) {
    const auto c = openRaster(o.class_raster, "class raster");
    for (int k = 0; k < 6; ++k) {
      if (std::fabs(c->gt[k] - r->gt[k]) > 1e-9 * std::max(1.0, std::fabs(r->gt[k])) || c->width != r->width || c->height != r->height) {
        throw IoError(c->name + ": the class raster's grid is not the elevation raster's (the same size and geotransform are needed)");
      }
    }
    codes = readBand(*c, 1, range.x0, range.y0, range.w, range.h);
  }
  for (int y = 0; y < range.h; ++y) {
    for (int x = 0; x < range.w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * range.w + x;
      if (!std::isfinite(z[i]) || (has_nodata && z[i] == nodata)) continue;  // no measurement: a hole to fill
      LasPoint p;
      p.x = r->gt[0] + (range.x0 + x + 0.5) * r->gt[1];
      p.y = r->gt[3] + (range.y0 + y + 0.5) * r->gt[5];
      p.z = z[i];
      // The class raster's ASPRS code (a cell it does not classify: 1, unclassified); without one, ground.
      p.classification = 2;
      if (!codes.empty()) p.classification = std::isfinite(codes[i]) && codes[i] >= 0 && codes[i] <= 255 ? static_cast<std::uint8_t>(codes[i]) : 1;
      cloud.points.push_back(p);
    }
  }
  if (cloud.points.empty()) throw IoError(r->name + ": every cell " + std::string(o.window ? "in the window " : "") + "is nodata");
  if (!o.ortho.empty()) colourPoints(o.ortho, cloud);
  const char* driver = GDALGetDriverShortName(GDALGetDatasetDriver(r->ds));
  cloud.description = std::string(driver ? driver : "raster") + " elevation raster, " + std::to_string(r->width) + " x " +
                      std::to_string(r->height) + " cells of " + std::to_string(std::fabs(r->gt[1])).substr(0, 6) + " " +
                      cloud.horizontal_unit;
  cloud.cell_size = std::fabs(r->gt[1]);
  return cloud;
}

}  // namespace autoland::scenes
