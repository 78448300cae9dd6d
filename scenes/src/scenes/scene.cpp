#include <autoland/base/check.hpp>
#include <autoland/scenes/scene.hpp>

#include <climits>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace autoland::scenes {

std::vector<std::string> SceneParams::presets() {
  return {"city-block", "rubble-field", "open-area", "road-rubble", "pancake-street", "partial-house", "test-flat", "test-ramps", "test-pole"};
}

SceneParams SceneParams::forPreset(const std::string& preset) {
  SceneParams p;
  p.preset = preset;
  if (preset == "city-block") return p;
  if (preset == "rubble-field") {
    p.size_m = 60.0;
    p.damage_ratio = 1.0;
    p.rubble_density = 1.0;
    p.vegetation_density = 0.3;
    p.car_density = 0.0;
    return p;
  }
  if (preset == "open-area" || preset == "road-rubble" || preset == "pancake-street" || preset == "partial-house") {
    p.size_m = preset == "partial-house" ? 50.0 : 60.0;
    p.damage_ratio = preset == "pancake-street" ? 0.5 : 1.0;
    p.vegetation_density = preset == "open-area" || preset == "partial-house" ? 1.0 : 0.5;
    p.car_density = preset == "road-rubble" || preset == "pancake-street" ? 1.0 : 0.0;
    return p;
  }
  if (preset == "test-flat" || preset == "test-ramps" || preset == "test-pole") {
    p.size_m = 40.0;
    p.terrain_relief_m = 0.0;
    p.terrain_cell_m = 2.0;
    return p;
  }
  std::string known;
  for (const auto& n : presets()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown scene preset '" + preset + "' (known: " + known + ")");
}

const ParamTable<SceneParams>& SceneParams::table() {
  using P = SceneParams;
  static const ParamTable<P> t = {
      {"size_m", "m", 20, 1000, "side of the square scene", [](P& p) -> ParamRef { return &p.size_m; }},
      {"damage_ratio", "", 0, 1, "share of buildings that are collapsed", [](P& p) -> ParamRef { return &p.damage_ratio; }},
      {"building_density", "", 0, 4, "buildings per block, relative", [](P& p) -> ParamRef { return &p.building_density; }},
      {"rubble_density", "", 0, 4, "rubble chunks, relative", [](P& p) -> ParamRef { return &p.rubble_density; }},
      {"vegetation_density", "", 0, 4, "trees, bushes and grass clumps, relative", [](P& p) -> ParamRef { return &p.vegetation_density; }},
      {"car_density", "", 0, 4, "cars per 100 m of road, relative", [](P& p) -> ParamRef { return &p.car_density; }},
      {"terrain_relief_m", "m", 0, 20, "peak-to-peak of the ground's gentle relief", [](P& p) -> ParamRef { return &p.terrain_relief_m; }},
      {"terrain_cell_m", "m", 0.1, 10, "ground mesh spacing", [](P& p) -> ParamRef { return &p.terrain_cell_m; }},
      {"flat_size_m", "m", 1, 800, "test-flat: the roof's side (at most 0.8 size_m)", [](P& p) -> ParamRef { return &p.flat_size_m; }},
      {"flat_height_m", "m", 0.1, 100, "test-flat: the roof's height above the ground", [](P& p) -> ParamRef { return &p.flat_height_m; }},
      {"pole_radius_m", "m", 0.01, 5, "test-pole: the pole's radius", [](P& p) -> ParamRef { return &p.pole_radius_m; }},
      {"pole_height_m", "m", 0.1, 100, "test-pole: the pole's height", [](P& p) -> ParamRef { return &p.pole_height_m; }},
      {"ramp_angles_deg", "deg", 0, 60, "test-ramps: 1 to 8 ramp angles", [](P& p) -> ParamRef { return &p.ramp_angles_deg; }},
  };
  return t;
}

void SceneParams::validate() const {
  forPreset(preset);  // throws on an unknown preset
  const std::string who = "scene parameter";
  checkParams(*this, table(), who);
  checkRange(who, "flat_size_m", flat_size_m, 1.0, 0.8 * size_m);
  if (ramp_angles_deg.empty() || ramp_angles_deg.size() > 8) {
    throw std::invalid_argument("scene parameter ramp_angles_deg must list 1 to 8 angles");
  }
  // The ground grid of a square scene must stay a sane size.
  const double cells = size_m / terrain_cell_m;
  if (cells > 4000.0) {
    throw std::invalid_argument("scene parameters size_m / terrain_cell_m = " + std::to_string(cells) +
                                " ground cells a side (at most 4000)");
  }
}

int Scene::add(SemanticClass cls, const std::string& kind, const TriMesh& mesh, bool closed) {
  return add(cls, kind, mesh, closed, -1);
}

int Scene::addTexture(cv::Mat bgr, bool detail) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("a scene texture is an 8-bit, 3-channel image");
  const int k = static_cast<int>(textures_.size());
  textures_.push_back({"textures/" + std::to_string(k) + ".png", std::move(bgr), detail});
  return k;
}

void Scene::setObjectTexture(int instance, int texture) {
  if (instance < 1 || static_cast<std::size_t>(instance) > objects_.size()) {
    throw std::invalid_argument("setObjectTexture: no object has instance " + std::to_string(instance));
  }
  if (texture < -1 || texture >= static_cast<int>(textures_.size())) {
    throw std::invalid_argument("setObjectTexture: no texture " + std::to_string(texture));
  }
  objects_[static_cast<std::size_t>(instance) - 1].texture = texture;
}

int Scene::add(SemanticClass cls, const std::string& kind, const TriMesh& mesh, bool closed, int texture) {
  if (mesh.empty()) return 0;
  if (texture < -1 || texture >= static_cast<int>(textures_.size())) {
    throw std::invalid_argument("Scene::add: no texture " + std::to_string(texture));
  }
  const bool has_uv = mesh.uv.size() == mesh.vertices.size() && !mesh.uv.empty();
  if (texture >= 0 && !has_uv) throw std::invalid_argument("Scene::add: a textured mesh needs a texture coordinate per vertex");
  SceneObject o;
  o.instance = static_cast<int>(objects_.size()) + 1;
  o.class_id = static_cast<std::uint8_t>(cls);
  o.kind = kind;
  o.first_triangle = triangles_.size();
  o.triangle_count = mesh.triangles.size();
  o.closed = closed;
  o.texture = texture;
  // Coordinates for every vertex once any object has them (zeros for the vertices of untextured objects).
  if (has_uv && uv_.size() < vertices_.size()) uv_.resize(vertices_.size(), Eigen::Vector2f::Zero());
  // Only the vertices that triangles use, in the order they are first used: isolated vertices (which
  // CGAL's booleans can leave behind) never reach the files.
  std::vector<std::uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
  for (const auto& t : mesh.triangles) {
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& r = remap[static_cast<std::size_t>(t[k])];
      if (r == UINT32_MAX) {
        r = static_cast<std::uint32_t>(vertices_.size());
        vertices_.push_back(mesh.vertices[static_cast<std::size_t>(t[k])].cast<float>());
        if (has_uv) {
          uv_.push_back(mesh.uv[static_cast<std::size_t>(t[k])].cast<float>());
        } else if (!uv_.empty()) {
          uv_.emplace_back(0.0f, 0.0f);
        }
      }
      tri[k] = r;
    }
    triangles_.push_back(tri);
    semantic_.push_back(o.class_id);
    instance_.push_back(o.instance);
  }
  objects_.push_back(o);
  return o.instance;
}

Eigen::AlignedBox3f Scene::bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& v : vertices_) box.extend(v);
  return box;
}

Eigen::AlignedBox3f Scene::bounds(SemanticClass cls) const {
  Eigen::AlignedBox3f box;
  for (const auto& o : objects_) {
    if (o.class_id != static_cast<std::uint8_t>(cls)) continue;
    for (std::size_t t = o.first_triangle; t < o.first_triangle + o.triangle_count; ++t) {
      for (int c = 0; c < 3; ++c) box.extend(vertices_[triangles_[t][c]]);
    }
  }
  return box;
}

TriMesh Scene::objectMesh(const SceneObject& object) const {
  TriMesh m;
  std::vector<int> remap(vertices_.size(), -1);
  for (std::size_t i = object.first_triangle; i < object.first_triangle + object.triangle_count; ++i) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = triangles_[i][k];
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(m.vertices.size());
        m.vertices.push_back(vertices_[v].cast<double>());
      }
      t[k] = remap[v];
    }
    m.triangles.push_back(t);
  }
  return m;
}

}  // namespace autoland::scenes
