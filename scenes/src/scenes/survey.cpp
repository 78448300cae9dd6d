// Survey point clouds gridded to a 2.5D scene: ASPRS classes, the grid, holes filled, colours as a texture.
#include <autoland/scenes/survey.hpp>

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace autoland::scenes {
namespace fs = std::filesystem;

AsprsClassMap AsprsClassMap::standard() {
  AsprsClassMap m;
  m.to_class.fill(-2);  // not mapped
  const auto set = [&](std::initializer_list<int> codes, int cls) {
    for (int k : codes) m.to_class[k] = cls;
  };
  set({2, 8, 12, 20, 21}, static_cast<int>(SemanticClass::kTerrain));
  set({0, 1}, static_cast<int>(SemanticClass::kOther));  // not classified: what it is is not known
  set({3, 4}, static_cast<int>(SemanticClass::kFlora));
  set({5}, static_cast<int>(SemanticClass::kTrees));
  set({6}, static_cast<int>(SemanticClass::kHouses));
  set({10, 11, 17}, static_cast<int>(SemanticClass::kRoads));
  set({9, 13, 14, 15, 16, 19}, static_cast<int>(SemanticClass::kOther));
  set({7, 18, 22}, -1);  // noise, temporal exclusion
  return m;
}

AsprsClassMap AsprsClassMap::fromJson(const fs::path& classes_json) {
  AsprsClassMap m = standard();
  if (classes_json.empty()) return m;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readTextFile(classes_json));
  } catch (const nlohmann::json::exception& e) {
    throw IoError(classes_json.string() + ": not JSON (" + e.what() + ")");
  }
  const auto classId = [&](const nlohmann::json& v) {
    if (!v.is_string()) throw IoError(classes_json.string() + ": a class must be a name such as \"Terrain\" or \"drop\"");
    const std::string s = v.get<std::string>();
    if (s == "drop") return -1;
    for (const ClassInfo& c : kClasses) {
      if (s == c.name && c.id != static_cast<std::uint8_t>(SemanticClass::kSky)) return static_cast<int>(c.id);
    }
    throw IoError(classes_json.string() + ": unknown class '" + s + "'");
  };
  if (!j.is_object()) throw IoError(classes_json.string() + ": must be an object {\"codes\": {...}, \"default\": ...}");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() != "codes" && it.key() != "default") throw IoError(classes_json.string() + ": unknown key '" + it.key() + "'");
  }
  if (j.contains("default")) {
    const int d = classId(j.at("default"));
    for (int& t : m.to_class) {
      if (t == -2) t = d;
    }
  }
  if (j.contains("codes")) {
    if (!j.at("codes").is_object()) throw IoError(classes_json.string() + ": \"codes\" must be an object {\"CODE\": \"Class\"}");
    for (auto it = j.at("codes").begin(); it != j.at("codes").end(); ++it) {
      char* end = nullptr;
      const long code = std::strtol(it.key().c_str(), &end, 10);
      if (it.key().empty() || *end != '\0' || code < 0 || code > 255) {
        throw IoError(classes_json.string() + ": code '" + it.key() + "' is not 0 to 255");
      }
      m.to_class[static_cast<std::size_t>(code)] = classId(it.value());
    }
  }
  return m;
}

namespace {

struct Grid {
  int nx = 0, ny = 0;
  std::vector<float> z;         // the highest point's height (metres), NaN: no point
  std::vector<int> cls;         // its class
  std::vector<unsigned char> filled;
  std::vector<Eigen::Vector3f> rgb;  // the highest point's colour (8-bit scale), or empty: the cloud has none
  std::size_t measured = 0;
  float& zAt(int x, int y) { return z[static_cast<std::size_t>(y) * nx + x]; }
};

// The points (metres, relative to the grid's corner) in nx x ny cells of cell_m: the highest per cell.
Grid gridOf(const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& cls, const std::vector<Eigen::Vector3f>& rgb, int nx,
            int ny, double cell_m) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.z.assign(static_cast<std::size_t>(g.nx) * g.ny, std::numeric_limits<float>::quiet_NaN());
  g.cls.assign(g.z.size(), 0);
  g.filled.assign(g.z.size(), 0);
  if (!rgb.empty()) g.rgb.assign(g.z.size(), Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int x = std::clamp(static_cast<int>(std::floor(pts[i].x() / cell_m)), 0, g.nx - 1);
    const int y = std::clamp(static_cast<int>(std::floor(pts[i].y() / cell_m)), 0, g.ny - 1);
    float& z = g.zAt(x, y);
    if (std::isnan(z)) ++g.measured;
    if (std::isnan(z) || pts[i].z() > z) {
      z = static_cast<float>(pts[i].z());
      g.cls[static_cast<std::size_t>(y) * g.nx + x] = cls[i];
      if (!rgb.empty()) g.rgb[static_cast<std::size_t>(y) * g.nx + x] = rgb[i];
    }
  }
  return g;
}

// The grid over the points at cell_m: a window's own square, else the points' extent with a cell centred on the
// lowest x and y (points on a regular spacing of cell_m then fall one to a cell). corner: the grid's lower corner
// (metres, the file's frame). cells: nx x ny, counted in floating point (a cloud or window kilometres wide at a fine
// cell has more than an int holds; nx and ny are meaningful only when cells is within a grid's limit).
struct GridFrame {
  Eigen::Vector2d corner;
  int nx = 0, ny = 0;
  double cells = 0;
};
GridFrame frameFor(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const std::optional<std::array<double, 3>>& window,
                   double unit_m, double cell_m) {
  GridFrame f;
  double nx = 0, ny = 0;
  if (window) {
    f.corner = Eigen::Vector2d((*window)[0], (*window)[1]) * unit_m;
    nx = ny = std::max(2.0, std::ceil((*window)[2] * unit_m / cell_m - 1e-9));
  } else {
    f.corner = lo - Eigen::Vector2d::Constant(0.5 * cell_m);
    nx = std::max(2.0, std::floor((hi.x() - lo.x()) / cell_m + 0.5) + 1);
    ny = std::max(2.0, std::floor((hi.y() - lo.y()) / cell_m + 0.5) + 1);
  }
  f.cells = nx * ny;
  if (!(f.cells <= 1e9)) return f;  // too many (or not finite): nx, ny stay 0
  f.nx = static_cast<int>(nx);
  f.ny = static_cast<int>(ny);
  return f;
}

// Empty cells take the mean height of their known 8-neighbours and the class most of those have, ring by ring
// inward from the measured cells (a ring's cells use only the cells known before it), each marked filled. Each cell
// is visited once per ring it borders: linear in the grid.
void fillHoles(Grid& g) {
  const auto index = [&](int x, int y) { return static_cast<std::size_t>(y) * g.nx + x; };
  std::vector<std::size_t> ring;
  std::vector<unsigned char> queued(g.z.size(), 0);
  const auto enqueueNeighbours = [&](std::size_t i, std::vector<std::size_t>& next) {
    const int x = static_cast<int>(i % g.nx), y = static_cast<int>(i / g.nx);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= g.nx || yy >= g.ny) continue;
        const std::size_t j = index(xx, yy);
        if (std::isnan(g.z[j]) && !queued[j]) {
          queued[j] = 1;
          next.push_back(j);
        }
      }
    }
  };
  for (std::size_t i = 0; i < g.z.size(); ++i) {
    if (!std::isnan(g.z[i])) enqueueNeighbours(i, ring);
  }
  while (!ring.empty()) {
    std::vector<std::pair<float, int>> fills(ring.size());
    std::vector<Eigen::Vector3f> colours(g.rgb.empty() ? 0 : ring.size(), Eigen::Vector3f::Zero());
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const int x = static_cast<int>(ring[k] % g.nx), y = static_cast<int>(ring[k] / g.nx);
      double sum = 0;
      int n = 0;
      std::map<int, int> votes;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= g.nx || yy >= g.ny) continue;
          const std::size_t j = index(xx, yy);
          if (std::isnan(g.z[j])) continue;
          sum += g.z[j];
          ++n;
          ++votes[g.cls[j]];
          if (!colours.empty()) colours[k] += g.rgb[j];
        }
      }
      int best = 0, most = -1;
      for (const auto& [c, v] : votes) {
        if (v > most) {
          best = c;
          most = v;
        }
      }
      fills[k] = {static_cast<float>(sum / std::max(1, n)), best};
      if (!colours.empty()) colours[k] /= static_cast<float>(std::max(1, n));
    }
    std::vector<std::size_t> next;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      g.z[ring[k]] = fills[k].first;
      g.cls[ring[k]] = fills[k].second;
      g.filled[ring[k]] = 1;
      if (!colours.empty()) g.rgb[ring[k]] = colours[k];
    }
    for (const std::size_t i : ring) enqueueNeighbours(i, next);
    ring.swap(next);
  }
}

// The grid's surface into the scene: two triangles a quad of cell centres, counter-clockwise seen from above, each of
// the class most of its cells have (ties: its highest cell's); one object per class and measured or filled.
void addSurface(const Grid& g, double cell, Scene& scene) {
  // The colours as a texture of a texel a cell, north up (row 0 the grid's last row), each vertex at its texel's centre.
  int texture = -1;
  if (!g.rgb.empty()) {
    cv::Mat image(g.ny, g.nx, CV_8UC3);
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        const Eigen::Vector3f& c = g.rgb[static_cast<std::size_t>(y) * g.nx + x];
        image.at<cv::Vec3b>(g.ny - 1 - y, x) = cv::Vec3b(cv::saturate_cast<unsigned char>(c.z()), cv::saturate_cast<unsigned char>(c.y()),
                                                         cv::saturate_cast<unsigned char>(c.x()));
      }
    }
    texture = scene.addTexture(image, true);  // a cell's colour: the grain below it from the class's look
  }
  std::map<std::pair<int, bool>, TriMesh> meshes;
  std::map<std::pair<int, bool>, std::unordered_map<std::size_t, int>> local;
  const auto vertex = [&](TriMesh& m, std::unordered_map<std::size_t, int>& lv, int x, int y) {
    const std::size_t i = static_cast<std::size_t>(y) * g.nx + x;
    auto it = lv.find(i);
    if (it != lv.end()) return it->second;
    const int k = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back((x + 0.5) * cell, (y + 0.5) * cell, g.z[i]);
    if (texture >= 0) m.uv.emplace_back((x + 0.5) / g.nx, (y + 0.5) / g.ny);
    lv.emplace(i, k);
    return k;
  };
  for (int y = 0; y + 1 < g.ny; ++y) {
    for (int x = 0; x + 1 < g.nx; ++x) {
      const std::array<std::array<int, 2>, 3> tris[2] = {{{{{x, y}}, {{x + 1, y}}, {{x + 1, y + 1}}}},
                                                         {{{{x, y}}, {{x + 1, y + 1}}, {{x, y + 1}}}}};
      for (const auto& t : tris) {
        std::map<int, int> votes;
        int filled = 0, top = -1;
        float top_z = -std::numeric_limits<float>::infinity();
        for (const auto& c : t) {
          const std::size_t i = static_cast<std::size_t>(c[1]) * g.nx + c[0];
          ++votes[g.cls[i]];
          filled += g.filled[i];
          if (g.z[i] > top_z) {
            top_z = g.z[i];
            top = g.cls[i];
          }
        }
        int best = top, most = votes[top];
        for (const auto& [c, v] : votes) {
          if (v > most) {
            best = c;
            most = v;
          }
        }
        const std::pair<int, bool> key{best, filled > 0};
        TriMesh& m = meshes[key];
        auto& lv = local[key];
        const int a = vertex(m, lv, t[0][0], t[0][1]), b = vertex(m, lv, t[1][0], t[1][1]), c = vertex(m, lv, t[2][0], t[2][1]);
        m.triangles.push_back({a, b, c});
      }
    }
  }
  for (const auto& [key, mesh] : meshes) {
    scene.add(static_cast<SemanticClass>(key.first), key.second ? "survey_filled" : "survey", mesh, false, texture);
  }
}

}  // namespace

Scene surveyScene(const LasCloud& cloud, const SurveyOptions& o, SurveySummary* summary) {
  if (o.cell_m && !(*o.cell_m >= 0.05 && *o.cell_m <= 100.0)) {
    throw std::invalid_argument("--cell must be 0.05 to 100 m (without it: chosen from the point density)");
  }
  if (o.window) {
    const auto& w = *o.window;
    if (!std::isfinite(w[0]) || !std::isfinite(w[1]) || !std::isfinite(w[2]) || w[2] <= 0.0) {
      throw std::invalid_argument("--window X0,Y0,SIZE needs finite corners and a positive size");
    }
  }
  const AsprsClassMap map = AsprsClassMap::fromJson(o.classes_json);
  SurveySummary s;
  s.points_read = cloud.points.size();
  // The points kept: not noise, not withheld, inside the window; in metres.
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> cls;
  std::vector<Eigen::Vector3f> rgb;
  // LAS colours are 16-bit; many writers store 8-bit values in them: read as such when no channel exceeds 255.
  std::uint16_t brightest = 0;
  for (const LasPoint& p : cloud.points) brightest = std::max({brightest, p.rgb[0], p.rgb[1], p.rgb[2]});
  const bool coloured = cloud.has_rgb && brightest > 0;
  const float to8 = brightest > 255 ? 255.0f / 65535.0f : 1.0f;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const LasPoint& p : cloud.points) {
    if (p.withheld) continue;
    const int c = map.to_class[p.classification];
    if (c == -2) {
      throw IoError("ASPRS class " + std::to_string(p.classification) + " has no class here: name it in --classes ({\"codes\": {\"" +
                    std::to_string(p.classification) + "\": \"Terrain\"}})");
    }
    if (c < 0) continue;
    if (o.window) {
      const auto& w = *o.window;
      if (p.x < w[0] || p.y < w[1] || p.x >= w[0] + w[2] || p.y >= w[1] + w[2]) continue;
    }
    pts.emplace_back(p.x * cloud.horizontal_unit_m, p.y * cloud.horizontal_unit_m, p.z * cloud.vertical_unit_m);
    cls.push_back(c);
    if (coloured) rgb.emplace_back(to8 * p.rgb[0], to8 * p.rgb[1], to8 * p.rgb[2]);
    lo = lo.cwiseMin(pts.back());
    hi = hi.cwiseMax(pts.back());
  }
  s.points_used = pts.size();
  s.points_dropped = s.points_read - s.points_used;
  if (pts.size() < 3) {
    throw IoError(o.window ? "the window holds " + std::to_string(pts.size()) + " of the cloud's points (too few for a surface)"
                           : "the cloud holds " + std::to_string(pts.size()) + " usable points (too few for a surface)");
  }
  // The grid at a cell size, when it has at most max_cells cells.
  const auto gridAt = [&](double cell, GridFrame& frame_out, Grid& g) {
    const GridFrame f = frameFor(lo.head<2>(), hi.head<2>(), o.window, cloud.horizontal_unit_m, cell);
    if (!(f.cells <= std::min(o.max_cells, 1e9))) return false;
    std::vector<Eigen::Vector3d> rel = pts;
    for (auto& p : rel) p -= Eigen::Vector3d(f.corner.x(), f.corner.y(), lo.z());
    g = gridOf(rel, cls, rgb, f.nx, f.ny, cell);
    frame_out = f;
    return true;
  };
  // A raster's own cell when none is given; else the density's choice.
  const double raster_cell = std::clamp(cloud.cell_size * cloud.horizontal_unit_m, 0.05, 100.0);
  const std::vector<double> cells = o.cell_m              ? std::vector<double>{*o.cell_m}
                                    : cloud.cell_size > 0 ? std::vector<double>{raster_cell}
                                                          : std::vector<double>{0.25, 0.5, 1.0, 2.0, 4.0};
  double cell = 0.0;
  GridFrame frame;
  Grid g;
  bool gridded = false;
  for (const double c : cells) {
    if (!gridAt(c, frame, g)) continue;
    cell = c;
    gridded = true;
    if (o.cell_m || static_cast<double>(g.measured) >= 0.9 * static_cast<double>(g.z.size())) break;
  }
  if (!gridded) {
    throw std::invalid_argument("--cell is too fine for this extent (over " + std::to_string(static_cast<long long>(o.max_cells)) +
                                " cells; a --window narrows it)");
  }
  const Eigen::Vector2d corner = frame.corner;
  const Eigen::Vector2d extent(frame.nx * cell, frame.ny * cell);
  fillHoles(g);
  s.cells_x = g.nx;
  s.cells_y = g.ny;
  s.cell_m = cell;
  s.cells_filled = static_cast<std::size_t>(std::count(g.filled.begin(), g.filled.end(), 1));
  s.origin_file = Eigen::Vector3d(corner.x() / cloud.horizontal_unit_m, corner.y() / cloud.horizontal_unit_m, lo.z() / cloud.vertical_unit_m);
  Scene scene;
  scene.params.preset = "survey";
  scene.params.size_m = std::max(extent.x(), extent.y());
  addSurface(g, cell, scene);
  s.format = !cloud.description.empty() ? cloud.description
                                         : "LAS " + std::to_string(cloud.version_major) + "." + std::to_string(cloud.version_minor) +
                                               ", point format " + std::to_string(cloud.point_format);
  s.units = cloud.horizontal_unit;
  s.colours = !coloured ? "none (the procedural look of each class)"
                        : std::string("the points' RGB (") + (brightest > 255 ? "16-bit" : "8-bit values in 16-bit fields") +
                              "), a texel a cell: textures/0.png";
  if (summary) *summary = s;
  return scene;
}

namespace {

bool startsWithLasf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[4] = {};
  return in.read(head, 4) && std::string(head, 4) == "LASF";
}

}  // namespace

Scene importSurvey(const fs::path& file, const SurveyOptions& options, SurveySummary* summary) {
  if (!fs::exists(file)) throw IoError(file.string() + ": no such file");
  const bool las = startsWithLasf(file);
  if (las && (!options.ortho.empty() || !options.class_raster.empty())) {
    throw std::invalid_argument("--ortho and --class-raster go with an elevation raster; a LAS file has its own colours and classes");
  }
  const LasCloud cloud = las ? readLas(file) : readElevationRaster(file, RasterOptions{options.ortho, options.class_raster, options.window});
  SurveySummary s;
  Scene scene = surveyScene(cloud, options, &s);
  nlohmann::ordered_json src;
  src["file"] = fs::absolute(file).lexically_normal().string();
  src["format"] = s.format;
  src["software"] = cloud.software;
  src["horizontal_unit"] = cloud.horizontal_unit;
  src["horizontal_unit_m"] = cloud.horizontal_unit_m;
  src["vertical_unit"] = cloud.vertical_unit;
  src["vertical_unit_m"] = cloud.vertical_unit_m;
  src["origin_file_units"] = {s.origin_file.x(), s.origin_file.y(), s.origin_file.z()};
  if (options.window) src["window_file_units"] = *options.window;
  src["cell_m"] = s.cell_m;
  src["cells"] = {s.cells_x, s.cells_y};
  src["cells_filled"] = s.cells_filled;
  src["colours"] = s.colours;
  if (!options.ortho.empty()) src["ortho"] = fs::absolute(options.ortho).lexically_normal().string();
  if (!options.class_raster.empty()) src["class_raster"] = fs::absolute(options.class_raster).lexically_normal().string();
  src["points_read"] = s.points_read;
  src["points_used"] = s.points_used;
  scene.source_json = src.dump();
  if (summary) *summary = s;
  return scene;
}

}  // namespace autoland::scenes
