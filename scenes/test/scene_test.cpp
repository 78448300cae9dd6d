#include <autoland/core/pose.hpp>
#include <autoland/io/files.hpp>
#include <autoland/scenes/scene.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>

namespace autoland::scenes {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("autoland_scene_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  return p;
}

SceneParams preset(const std::string& name, double size = 0.0) {
  SceneParams p = SceneParams::forPreset(name);
  if (size > 0) p.size_m = size;
  return p;
}

const Scene& defaultCityBlock() {
  static const Scene scene = generateScene(preset("city-block"));
  return scene;
}

std::map<std::uint8_t, std::size_t> trianglesPerClass(const Scene& s) {
  std::map<std::uint8_t, std::size_t> out;
  for (std::uint8_t c : s.semantic()) ++out[c];
  return out;
}

// Vertex-connected parts of a mesh.
std::vector<TriMesh> components(const TriMesh& m) {
  std::vector<int> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  for (const auto& t : m.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::map<int, TriMesh> parts;
  std::map<int, std::map<int, int>> local;
  for (const auto& t : m.triangles) {
    const int root = find(t[0]);
    TriMesh& part = parts[root];
    auto& lv = local[root];
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      auto it = lv.find(t[k]);
      if (it == lv.end()) {
        it = lv.emplace(t[k], static_cast<int>(part.vertices.size())).first;
        part.vertices.push_back(m.vertices[t[k]]);
      }
      tri[k] = it->second;
    }
    part.triangles.push_back(tri);
  }
  std::vector<TriMesh> out;
  for (auto& [root, part] : parts) out.push_back(std::move(part));
  return out;
}

TEST(SceneGenerate, SameSeedSameBytesOtherSeedOtherWorld) {
  const SceneParams p = preset("city-block", 60.0);
  const fs::path a = scratch("det_a"), b = scratch("det_b"), c = scratch("det_c");
  writeScene(generateScene(p), a);
  writeScene(generateScene(p), b);
  for (const char* f : {"scene.json", "scene.ply", "scene.glb"}) {
    EXPECT_EQ(io::sha256OfFile(a / f), io::sha256OfFile(b / f)) << f;
  }
  SceneParams q = p;
  q.seed = 2;
  writeScene(generateScene(q), c);
  EXPECT_NE(io::sha256OfFile(a / "scene.ply"), io::sha256OfFile(c / "scene.ply"));
}

TEST(SceneGenerate, CityBlockHasEveryClassButSkyInSaneAmounts) {
  const Scene& s = defaultCityBlock();
  const auto per_class = trianglesPerClass(s);
  // Per class: [least, most] triangles of a default block.
  const std::map<SemanticClass, std::pair<std::size_t, std::size_t>> sane = {
      {SemanticClass::kTerrain, {100'000, 1'000'000}}, {SemanticClass::kTrees, {500, 50'000}},
      {SemanticClass::kFlora, {1'000, 100'000}},       {SemanticClass::kRoads, {5'000, 100'000}},
      {SemanticClass::kRocks, {50'000, 2'000'000}},    {SemanticClass::kHouses, {500, 100'000}},
      {SemanticClass::kCars, {100, 20'000}},           {SemanticClass::kOther, {100, 10'000}}};
  EXPECT_EQ(per_class.count(static_cast<std::uint8_t>(SemanticClass::kSky)), 0u);
  for (const auto& [cls, range] : sane) {
    const auto id = static_cast<std::uint8_t>(cls);
    ASSERT_TRUE(per_class.count(id)) << kClasses[id].name << " missing";
    EXPECT_GE(per_class.at(id), range.first) << kClasses[id].name;
    EXPECT_LE(per_class.at(id), range.second) << kClasses[id].name;
  }
  EXPECT_GE(s.triangleCount(), 500'000u);
  EXPECT_LE(s.triangleCount(), 3'000'000u);
  // Kinds that the issue asks for.
  std::set<std::string> kinds;
  for (const SceneObject& o : s.objects()) kinds.insert(o.kind);
  for (const char* k : {"soil", "grass", "road", "sidewalk", "rubble_pile", "slab", "car_upright", "car_overturned", "bus",
                        "tree_standing", "tree_uprooted", "bush", "grass_clump", "pole", "barrier", "container"}) {
    EXPECT_TRUE(kinds.count(k)) << k;
  }
  EXPECT_TRUE(kinds.count("house_flat") || kinds.count("house_pitched"));
  EXPECT_TRUE(kinds.count("house_partial_collapse") + kinds.count("house_pancake_collapse") >= 1);
  // The ground is 150 m x 150 m; nothing reaches far beyond it (a fallen tree at the edge may).
  Eigen::AlignedBox3f ground;
  for (const SceneObject& o : s.objects()) {
    if (o.class_id != static_cast<std::uint8_t>(SemanticClass::kTerrain)) continue;
    for (const auto& v : s.objectMesh(o).vertices) ground.extend(v.cast<float>());
  }
  EXPECT_NEAR(ground.sizes().x(), 150.0f, 1e-3f);
  EXPECT_NEAR(ground.sizes().y(), 150.0f, 1e-3f);
  const auto b = s.bounds();
  EXPECT_LT(b.sizes().x(), 160.0f);
  EXPECT_LT(b.sizes().y(), 160.0f);
}

TEST(SceneGenerate, NoNaNNoDegenerateTriangles) {
  const Scene& s = defaultCityBlock();
  for (const auto& v : s.vertices()) ASSERT_TRUE(v.allFinite());
  std::size_t degenerate = 0;
  for (const auto& t : s.triangles()) {
    const Eigen::Vector3f& a = s.vertices()[t[0]];
    const float area = 0.5f * (s.vertices()[t[1]] - a).cross(s.vertices()[t[2]] - a).norm();
    degenerate += area < 1e-8f;
  }
  EXPECT_EQ(degenerate, 0u);
  ASSERT_EQ(s.semantic().size(), s.triangleCount());
  ASSERT_EQ(s.instance().size(), s.triangleCount());
}

TEST(SceneGenerate, ClosedObjectsAreConsistentlyOutwardOriented) {
  const Scene& s = defaultCityBlock();
  int checked = 0, bad = 0;
  for (const SceneObject& o : s.objects()) {
    if (!o.closed) continue;
    for (const TriMesh& part : components(s.objectMesh(o))) {
      const MeshValidity v = checkMesh(part);
      ++checked;
      if (!v.closed || !v.outward_oriented || v.self_intersects || v.degenerate_faces > 0) {
        ++bad;
        if (bad < 5) ADD_FAILURE() << o.kind << "_" << o.instance << ": closed " << v.closed << " outward "
                                   << v.outward_oriented << " self-intersects " << v.self_intersects
                                   << " degenerate " << v.degenerate_faces;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(bad, 0);
}

TEST(SceneAnalytic, RampsHaveTheirAnglesWithinATenthOfADegree) {
  const SceneParams p = preset("test-ramps");
  const Scene s = generateScene(p);
  std::vector<double> found;
  for (const SceneObject& o : s.objects()) {
    if (o.kind != "ramp") continue;
    const TriMesh m = s.objectMesh(o);
    double best = -1;
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
      if (n.z() > 0.3 && n.z() < 0.999999) best = radToDeg(std::acos(n.z()));
    }
    found.push_back(best);
  }
  ASSERT_EQ(found.size(), p.ramp_angles_deg.size());
  for (std::size_t i = 0; i < found.size(); ++i) EXPECT_NEAR(found[i], p.ramp_angles_deg[i], 0.1);
}

TEST(SceneAnalytic, FlatRoofAndPoleHaveTheAskedGeometry) {
  SceneParams p = preset("test-flat");
  p.flat_height_m = 7.25;
  p.flat_size_m = 12.0;
  const Scene s = generateScene(p);
  bool saw_roof = false;
  for (const SceneObject& o : s.objects()) {
    if (o.kind != "roof_flat") continue;
    saw_roof = true;
    const TriMesh m = s.objectMesh(o);
    double zmax = -1e9, xmax = -1e9;
    for (const auto& v : m.vertices) {
      zmax = std::max(zmax, v.z());
      xmax = std::max(xmax, v.x());
    }
    EXPECT_NEAR(zmax, 7.25, 1e-3);
    EXPECT_NEAR(xmax, 6.0, 1e-3);
  }
  EXPECT_TRUE(saw_roof);
  const Scene pole = generateScene(preset("test-pole"));
  ASSERT_EQ(pole.objects().size(), 2u);
  const auto b = pole.objectMesh(pole.objects()[1]);
  double zmax = 0, rmax = 0;
  for (const auto& v : b.vertices) {
    zmax = std::max(zmax, v.z());
    rmax = std::max(rmax, std::hypot(v.x(), v.y()));
  }
  EXPECT_NEAR(zmax, 8.0, 1e-3);
  EXPECT_NEAR(rmax, 0.1, 1e-3);
}

fs::path writeClassMap(const fs::path& dir) {
  nlohmann::json j;
  for (const ClassInfo& c : kClasses) j["rules"].push_back({{"pattern", std::string("^") + c.name + "/"}, {"class", c.name}});
  fs::create_directories(dir);
  io::writeFileAtomic(dir / "classes.json", j.dump());
  return dir / "classes.json";
}

TEST(SceneIo, GlbAndPlyRoundTripThroughImport) {
  const Scene s = generateScene(preset("city-block", 40.0));
  const fs::path dir = scratch("roundtrip");
  writeScene(s, dir);
  const fs::path classes = writeClassMap(scratch("classes"));
  const Scene from_glb = importMesh(dir / "scene.glb", classes);
  EXPECT_EQ(from_glb.triangleCount(), s.triangleCount());
  EXPECT_EQ(trianglesPerClass(from_glb), trianglesPerClass(s));
  EXPECT_EQ(from_glb.objects().size(), s.objects().size());
  const Scene from_ply = importMesh(dir / "scene.ply", "");
  EXPECT_EQ(from_ply.triangleCount(), s.triangleCount());
  EXPECT_EQ(trianglesPerClass(from_ply), trianglesPerClass(s));
  EXPECT_EQ(from_ply.instance(), s.instance());
  EXPECT_EQ(from_ply.vertices().size() >= s.vertices().size(), true);
  // scene.json describes the same objects.
  const auto j = nlohmann::json::parse(io::readTextFile(dir / "scene.json"));
  EXPECT_EQ(j.at("format"), "autoland-scene");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("objects").size(), s.objects().size());
  EXPECT_EQ(j.at("triangles").get<std::size_t>(), s.triangleCount());
  EXPECT_EQ(j.at("params").at("size_m"), 40.0);
}

// Height of the highest surface above (x, y), from every triangle (a 1 m grid over their xy boxes).
class TopSurface {
 public:
  explicit TopSurface(const Scene& s) : s_(s) {
    const auto b = s.bounds();
    x0_ = b.min().x();
    y0_ = b.min().y();
    nx_ = static_cast<int>(b.sizes().x()) + 2;
    ny_ = static_cast<int>(b.sizes().y()) + 2;
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (std::uint32_t t = 0; t < s.triangleCount(); ++t) {
      Eigen::AlignedBox2f box;
      for (int k = 0; k < 3; ++k) box.extend(s.vertices()[s.triangles()[t][k]].head<2>());
      for (int j = cell(box.min().y(), y0_); j <= cell(box.max().y(), y0_); ++j) {
        for (int i = cell(box.min().x(), x0_); i <= cell(box.max().x(), x0_); ++i) cells_[j * nx_ + i].push_back(t);
      }
    }
  }
  float top(float x, float y) const {
    float best = -1e9f;
    for (std::uint32_t t : cells_[cell(y, y0_) * nx_ + cell(x, x0_)]) {
      const auto& a = s_.vertices()[s_.triangles()[t][0]];
      const auto& b = s_.vertices()[s_.triangles()[t][1]];
      const auto& c = s_.vertices()[s_.triangles()[t][2]];
      const float d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      if (std::fabs(d) < 1e-12f) continue;
      const float l1 = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / d;
      const float l2 = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / d;
      if (l1 < 0 || l2 < 0 || l1 + l2 > 1) continue;
      best = std::max(best, a.z() + l1 * (b.z() - a.z()) + l2 * (c.z() - a.z()));
    }
    return best;
  }

 private:
  int cell(float v, float v0) const { return std::max(0, static_cast<int>(v - v0)); }
  const Scene& s_;
  float x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

TEST(SceneGenerate, RubbleFieldHasLandableTopsAndManyThatAreNot) {
  const Scene s = generateScene(preset("rubble-field"));
  const TopSurface top(s);
  const float min_cos = static_cast<float>(std::cos(degToRad(15.0)));
  int landable = 0, rough = 0;
  for (const SceneObject& o : s.objects()) {
    if (o.kind != "rubble_pile" && o.kind != "slab") continue;
    for (std::size_t t = o.first_triangle; t < o.first_triangle + o.triangle_count; ++t) {
      const auto& a = s.vertices()[s.triangles()[t][0]];
      const auto& b = s.vertices()[s.triangles()[t][1]];
      const auto& c = s.vertices()[s.triangles()[t][2]];
      const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
      if (n.z() <= 0.2f) continue;  // only faces that look up
      const float la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
      const float area = 0.5f * (b - a).cross(c - a).norm();
      const float inradius = 2.0f * area / (la + lb + lc);
      const Eigen::Vector3f incenter = (la * a + lb * b + lc * c) / (la + lb + lc);
      if (n.z() < min_cos || inradius < 0.26f) {
        ++rough;
        continue;
      }
      // The footprint's centre and ring must be this surface, nothing lying on top of it.
      bool clear = std::fabs(top.top(incenter.x(), incenter.y()) - incenter.z()) < 0.01f;
      landable += clear;
    }
  }
  EXPECT_GE(landable, 3) << "no landable patch on the rubble";
  EXPECT_GT(rough, 50 * std::max(landable, 1));
}

TEST(SceneBadInput, ParametersAndPresetsAreChecked) {
  EXPECT_THROW(SceneParams::forPreset("moon-base"), std::invalid_argument);
  SceneParams p;
  p.size_m = -5;
  EXPECT_THROW(generateScene(p), std::invalid_argument);
  p = SceneParams();
  p.size_m = 1e7;
  EXPECT_THROW(generateScene(p), std::invalid_argument);
  p = SceneParams();
  p.damage_ratio = 1.5;
  EXPECT_THROW(generateScene(p), std::invalid_argument);
  EXPECT_THROW(p.set("wings", 2.0), std::invalid_argument);
}

TEST(SceneBadInput, UnwritableDirectoryLeavesNothing) {
  const fs::path base = scratch("unwritable");
  fs::create_directories(base);
  io::writeFileAtomic(base / "file", std::string("x"));
  EXPECT_THROW(writeScene(generateScene(preset("test-pole")), base / "file" / "scene"), io::IoError);
  EXPECT_FALSE(fs::exists(base / "file" / "scene"));
}

TEST(SceneBadInput, ImportRefusesMissingPointOnlyAndUnmatchedMeshes) {
  const fs::path dir = scratch("import_bad");
  fs::create_directories(dir);
  const fs::path classes = writeClassMap(dir);
  EXPECT_THROW(importMesh(dir / "none.obj", classes), io::IoError);
  io::writeFileAtomic(dir / "points.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n"));
  EXPECT_THROW(importMesh(dir / "points.obj", classes), io::IoError);
  io::writeFileAtomic(dir / "garbage.obj", std::string("\x01\x02 this is not a mesh \xff"));
  EXPECT_THROW(importMesh(dir / "garbage.obj", classes), io::IoError);
  io::writeFileAtomic(dir / "tri.obj", std::string("o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  try {
    importMesh(dir / "tri.obj", classes);
    FAIL() << "a mesh matching no class was accepted";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("matches no class"), std::string::npos) << e.what();
  }
  io::writeFileAtomic(dir / "map2.json", std::string(R"({"rules": [{"pattern": "thing", "class": "Rocks"}]})"));
  const Scene s = importMesh(dir / "tri.obj", dir / "map2.json");
  ASSERT_EQ(s.triangleCount(), 1u);
  EXPECT_EQ(s.semantic()[0], static_cast<std::uint8_t>(SemanticClass::kRocks));
  io::writeFileAtomic(dir / "map3.json", std::string(R"({"rules": [{"pattern": "x", "class": "Lava"}]})"));
  EXPECT_THROW(importMesh(dir / "tri.obj", dir / "map3.json"), io::IoError);
}

}  // namespace
}  // namespace autoland::scenes
