#include <autoland/core/pose.hpp>
#include <autoland/base/files.hpp>
#include <autoland/io/hash.hpp>
#include <autoland/scenes/scene.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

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

TEST(SceneRecipe, ReadsBackWhatWriteSceneWroteAndRefusesForeignAndNewerFiles) {
  SceneParams p = SceneParams::forPreset("test-ramps");
  p.seed = 7;
  p.ramp_angles_deg = {5, 12.5};
  p.pole_height_m = 3.5;
  const Scene scene = generateScene(p);
  const fs::path dir = scratch("recipe");
  writeScene(scene, dir);
  const SceneRecipe r = readSceneRecipe(dir / "scene.json");
  EXPECT_EQ(r.version, kSceneFormatVersion);
  EXPECT_EQ(r.params.preset, "test-ramps");
  EXPECT_EQ(r.params.seed, 7u);
  EXPECT_EQ(r.params.ramp_angles_deg, p.ramp_angles_deg);
  EXPECT_EQ(r.params.pole_height_m, 3.5);
  EXPECT_EQ(listParams(r.params, SceneParams::table()), listParams(p, SceneParams::table()));
  ASSERT_EQ(r.objects.size(), scene.objects().size());
  for (std::size_t i = 0; i < r.objects.size(); ++i) {
    EXPECT_EQ(r.objects[i].instance, scene.objects()[i].instance);
    EXPECT_EQ(r.objects[i].class_id, scene.objects()[i].class_id);
    EXPECT_EQ(r.objects[i].kind, scene.objects()[i].kind);
  }
  std::string text = readTextFile(dir / "scene.json");
  text.replace(text.find("\"version\": 1"), 12, "\"version\": 4");
  writeFileAtomic(dir / "newer.json", text);
  EXPECT_THROW(readSceneRecipe(dir / "newer.json"), IoError);
  writeFileAtomic(dir / "foreign.json", std::string(R"({"format": "autoland-analytic-world", "version": 1})"));
  EXPECT_THROW(readSceneRecipe(dir / "foreign.json"), IoError);
  writeFileAtomic(dir / "bad_param.json", std::string(R"({"format": "autoland-scene", "version": 1, "preset": "city-block",
    "seed": 1, "params": {"wings": 2}})"));
  EXPECT_THROW(readSceneRecipe(dir / "bad_param.json"), IoError);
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
  writeFileAtomic(dir / "classes.json", j.dump());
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
  const auto j = nlohmann::json::parse(readTextFile(dir / "scene.json"));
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
  EXPECT_THROW(setParam(p, SceneParams::table(), "wings", 2.0, "test"), std::invalid_argument);
}

TEST(SceneBadInput, UnwritableDirectoryLeavesNothing) {
  const fs::path base = scratch("unwritable");
  fs::create_directories(base);
  writeFileAtomic(base / "file", std::string("x"));
  EXPECT_THROW(writeScene(generateScene(preset("test-pole")), base / "file" / "scene"), IoError);
  EXPECT_FALSE(fs::exists(base / "file" / "scene"));
}

TEST(SceneBadInput, ImportRefusesMissingPointOnlyAndUnmatchedMeshes) {
  const fs::path dir = scratch("import_bad");
  fs::create_directories(dir);
  const fs::path classes = writeClassMap(dir);
  EXPECT_THROW(importMesh(dir / "none.obj", classes), IoError);
  writeFileAtomic(dir / "points.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n"));
  EXPECT_THROW(importMesh(dir / "points.obj", classes), IoError);
  writeFileAtomic(dir / "garbage.obj", std::string("\x01\x02 this is not a mesh \xff"));
  EXPECT_THROW(importMesh(dir / "garbage.obj", classes), IoError);
  writeFileAtomic(dir / "tri.obj", std::string("o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  try {
    importMesh(dir / "tri.obj", classes);
    FAIL() << "a mesh matching no class was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("matches no class"), std::string::npos) << e.what();
  }
  writeFileAtomic(dir / "map2.json", std::string(R"({"rules": [{"pattern": "thing", "class": "Rocks"}]})"));
  const Scene s = importMesh(dir / "tri.obj", dir / "map2.json");
  ASSERT_EQ(s.triangleCount(), 1u);
  EXPECT_EQ(s.semantic()[0], static_cast<std::uint8_t>(SemanticClass::kRocks));
  writeFileAtomic(dir / "map3.json", std::string(R"({"rules": [{"pattern": "x", "class": "Lava"}]})"));
  EXPECT_THROW(importMesh(dir / "tri.obj", dir / "map3.json"), IoError);
}

// ---- Axes: glTF 2.0 is +Y up, autoland is +Z up ----------------------------------------------------

// A binary glTF 2.0 file (specification, "GLB File Format Specification"): a 12-byte header (magic
// "glTF", version 2, total length), a JSON chunk padded with spaces and a BIN chunk padded with zeros,
// each chunk's length a multiple of 4.
std::string makeGlb(const nlohmann::json& gltf, std::string bin) {
  std::string json = gltf.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  while (bin.size() % 4 != 0) bin.push_back('\0');
  std::string out;
  auto u32 = [&out](std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);  // little-endian host (x86-64, aarch64)
    out.append(b, 4);
  };
  const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(json.size()) + 8 + static_cast<std::uint32_t>(bin.size());
  u32(0x46546C67u);  // "glTF"
  u32(2);
  u32(total);
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534Au);  // "JSON"
  out += json;
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942u);  // "BIN\0"
  out += bin;
  return out;
}

// The JSON chunk of a GLB file, after checking its header.
nlohmann::json glbJson(const fs::path& file) {
  const std::string b = readTextFile(file);
  auto u32 = [&b](std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);
    return v;
  };
  EXPECT_GE(b.size(), 20u);
  if (b.size() < 20) return {};
  EXPECT_EQ(u32(0), 0x46546C67u) << "magic";
  EXPECT_EQ(u32(4), 2u) << "version";
  EXPECT_EQ(u32(8), b.size()) << "length";
  const std::uint32_t json_len = u32(12);
  EXPECT_EQ(u32(16), 0x4E4F534Au) << "first chunk is JSON";
  EXPECT_LE(20u + json_len, b.size());
  return nlohmann::json::parse(b.substr(20, json_len));
}

// Appends raw values to a BIN buffer, 4-byte aligned; returns the byte offset.
template <class T>
std::size_t appendBin(std::string& bin, const std::vector<T>& values) {
  while (bin.size() % 4 != 0) bin.push_back('\0');
  const std::size_t at = bin.size();
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  return at;
}

double signedVolume(const TriMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

Eigen::AlignedBox3d boundsOf(const TriMesh& m) {
  Eigen::AlignedBox3d b;
  for (const auto& v : m.vertices) b.extend(v);
  return b;
}

// A hand-written glTF 2.0 world, y up: a 40 m ground square at y = 0 (uint16 indices) and a 4 m box
// standing on it (uint32 indices), the box's node translated to z = 7 (glTF), i.e. autoland y = -7.
fs::path writeHandGlb(const fs::path& dir) {
  std::vector<float> ground = {-20, 0, -20, 20, 0, -20, 20, 0, 20, -20, 0, 20};
  std::vector<std::uint16_t> ground_idx = {0, 2, 1, 0, 3, 2};  // counter-clockwise seen from +y
  std::vector<float> box;
  for (int i = 0; i < 8; ++i) {
    box.push_back((i & 1) ? 2.0f : -2.0f);
    box.push_back((i & 2) ? 4.0f : 0.0f);
    box.push_back((i & 4) ? 2.0f : -2.0f);
  }
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<std::uint32_t> box_idx;
  for (const auto& q : quads) {
    for (int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) box_idx.push_back(static_cast<std::uint32_t>(k));
  }
  TriMesh check;  // the box as written must be outward oriented (in glTF axes already)
  for (int i = 0; i < 8; ++i) check.vertices.emplace_back(box[3 * i], box[3 * i + 1], box[3 * i + 2]);
  for (std::size_t t = 0; t < box_idx.size(); t += 3) {
    check.triangles.push_back({int(box_idx[t]), int(box_idx[t + 1]), int(box_idx[t + 2])});
  }
  EXPECT_NEAR(signedVolume(check), 64.0, 1e-9);

  std::string bin;
  const std::size_t o_gp = appendBin(bin, ground), o_gi = appendBin(bin, ground_idx);
  const std::size_t o_bp = appendBin(bin, box), o_bi = appendBin(bin, box_idx);
  using nlohmann::json;
  auto view = [](std::size_t offset, std::size_t length, int target) {
    return json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}};
  };
  json g;
  g["asset"] = {{"version", "2.0"}, {"generator", "autoland scene_test (by hand)"}};
  g["scene"] = 0;
  g["scenes"] = json::array({{{"nodes", {0, 1}}}});
  g["nodes"] = json::array({{{"name", "ground_node"}, {"mesh", 0}},
                            {{"name", "box_node"}, {"mesh", 1}, {"translation", {0.0, 0.0, 7.0}}}});
  g["meshes"] = json::array({{{"name", "ground"}, {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"mode", 4}}}}},
                             {{"name", "box"}, {"primitives", {{{"attributes", {{"POSITION", 2}}}, {"indices", 3}, {"mode", 4}}}}}});
  g["buffers"] = json::array({{{"byteLength", bin.size()}}});
  g["bufferViews"] = json::array({view(o_gp, ground.size() * 4, 34962), view(o_gi, ground_idx.size() * 2, 34963),
                                  view(o_bp, box.size() * 4, 34962), view(o_bi, box_idx.size() * 4, 34963)});
  g["accessors"] = json::array(
      {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {-20.0, 0.0, -20.0}}, {"max", {20.0, 0.0, 20.0}}},
       {{"bufferView", 1}, {"componentType", 5123}, {"count", ground_idx.size()}, {"type", "SCALAR"}},
       {{"bufferView", 2}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"}, {"min", {-2.0, 0.0, -2.0}}, {"max", {2.0, 4.0, 2.0}}},
       {{"bufferView", 3}, {"componentType", 5125}, {"count", box_idx.size()}, {"type", "SCALAR"}}});
  fs::create_directories(dir);
  writeFileAtomic(dir / "hand.glb", makeGlb(g, bin));
  writeFileAtomic(dir / "hand_classes.json",
                      std::string(R"({"rules": [{"pattern": "ground", "class": "Terrain"}, {"pattern": "box", "class": "Houses"}]})"));
  return dir / "hand.glb";
}

TEST(SceneAxes, HandWrittenYUpGlbImportsZUp) {
  const fs::path dir = scratch("hand_glb");
  const fs::path glb = writeHandGlb(dir);
  const Scene s = importMesh(glb, dir / "hand_classes.json");
  ASSERT_EQ(s.objects().size(), 2u);
  bool saw_ground = false, saw_box = false;
  for (const SceneObject& o : s.objects()) {
    const TriMesh m = s.objectMesh(o);
    const Eigen::AlignedBox3d b = boundsOf(m);
    if (o.class_id == static_cast<std::uint8_t>(SemanticClass::kTerrain)) {
      saw_ground = true;
      EXPECT_EQ(m.triangles.size(), 2u);
      EXPECT_NEAR(b.min().z(), 0.0, 1e-6);
      EXPECT_LT(b.sizes().z(), 1e-6) << "the ground must be level (z up)";
      EXPECT_NEAR(b.min().x(), -20.0, 1e-5);
      EXPECT_NEAR(b.max().x(), 20.0, 1e-5);
      EXPECT_NEAR(b.min().y(), -20.0, 1e-5);
      EXPECT_NEAR(b.max().y(), 20.0, 1e-5);
      for (const auto& t : m.triangles) {  // faces up
        EXPECT_GT((m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).z(), 0.0);
      }
    } else {
      saw_box = true;
      EXPECT_EQ(o.class_id, static_cast<std::uint8_t>(SemanticClass::kHouses));
      EXPECT_EQ(m.triangles.size(), 12u);
      EXPECT_NEAR(b.min().z(), 0.0, 1e-5);
      EXPECT_NEAR(b.max().z(), 4.0, 1e-5);
      EXPECT_NEAR(b.min().x(), -2.0, 1e-5);
      EXPECT_NEAR(b.max().x(), 2.0, 1e-5);
      EXPECT_NEAR(b.min().y(), -9.0, 1e-5);  // glTF z in [5, 9] is autoland y in [-9, -5]
      EXPECT_NEAR(b.max().y(), -5.0, 1e-5);
      EXPECT_NEAR(signedVolume(m), 64.0, 1e-4) << "a rotation keeps the box outward oriented";
    }
  }
  EXPECT_TRUE(saw_ground);
  EXPECT_TRUE(saw_box);
  // Told the file is z up, nothing is turned: the box stands along y.
  const Scene raw = importMesh(glb, dir / "hand_classes.json", UpAxis::kZ);
  EXPECT_NEAR(raw.bounds().max().y(), 4.0, 1e-5);
  EXPECT_NEAR(raw.bounds().max().z(), 20.0, 1e-5);
}

TEST(SceneAxes, SceneGlbIsYUpWithAccessorBoundsInGltfAxes) {
  SceneParams p = preset("test-flat");
  p.flat_height_m = 6.5;
  const Scene s = generateScene(p);
  const fs::path dir = scratch("glb_axes");
  writeScene(s, dir);
  const nlohmann::json g = glbJson(dir / "scene.glb");
  ASSERT_TRUE(g.is_object());
  EXPECT_EQ(g.at("asset").at("version"), "2.0");
  // The vertices carry the conversion; no node rotates or scales them.
  for (const auto& n : g.value("nodes", nlohmann::json::array())) {
    EXPECT_FALSE(n.contains("rotation") && n.at("rotation") != nlohmann::json({0.0, 0.0, 0.0, 1.0})) << n.dump();
    if (n.contains("matrix")) {
      const auto m = n.at("matrix").get<std::vector<double>>();
      for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i], (i % 5 == 0) ? 1.0 : 0.0, 1e-12) << n.dump();
    }
  }
  Eigen::AlignedBox3d gltf;
  int positions = 0;
  for (const auto& mesh : g.at("meshes")) {
    for (const auto& prim : mesh.at("primitives")) {
      const auto& acc = g.at("accessors").at(prim.at("attributes").at("POSITION").get<std::size_t>());
      ASSERT_TRUE(acc.contains("min") && acc.contains("max")) << "POSITION accessors need min and max";
      gltf.extend(Eigen::Vector3d(acc["min"][0], acc["min"][1], acc["min"][2]));
      gltf.extend(Eigen::Vector3d(acc["max"][0], acc["max"][1], acc["max"][2]));
      ++positions;
    }
  }
  EXPECT_EQ(positions, static_cast<int>(s.objects().size()));
  const Eigen::AlignedBox3f b = s.bounds();
  EXPECT_NEAR(gltf.min().x(), b.min().x(), 1e-4);
  EXPECT_NEAR(gltf.max().x(), b.max().x(), 1e-4);
  EXPECT_NEAR(gltf.min().y(), b.min().z(), 1e-4) << "glTF y is autoland z";
  EXPECT_NEAR(gltf.max().y(), b.max().z(), 1e-4) << "glTF y is autoland z";
  EXPECT_NEAR(gltf.min().z(), -b.max().y(), 1e-4) << "glTF z is autoland -y";
  EXPECT_NEAR(gltf.max().z(), -b.min().y(), 1e-4) << "glTF z is autoland -y";
  EXPECT_NEAR(gltf.max().y(), 6.5, 1e-4) << "the roof is the highest point, up in glTF";
}

TEST(SceneAxes, GlbRoundTripKeepsHeights) {
  const Scene s = generateScene(preset("test-ramps"));
  const fs::path dir = scratch("glb_heights");
  writeScene(s, dir);
  const fs::path classes = writeClassMap(scratch("classes_heights"));
  const Scene back = importMesh(dir / "scene.glb", classes);
  ASSERT_EQ(back.objects().size(), s.objects().size());
  for (std::size_t i = 0; i < s.objects().size(); ++i) {
    const TriMesh a = s.objectMesh(s.objects()[i]), b = back.objectMesh(back.objects()[i]);
    EXPECT_EQ(back.objects()[i].class_id, s.objects()[i].class_id);
    ASSERT_EQ(b.triangles.size(), a.triangles.size());
    const Eigen::AlignedBox3d ba = boundsOf(a), bb = boundsOf(b);
    EXPECT_LT((ba.min() - bb.min()).cwiseAbs().maxCoeff(), 1e-4) << s.objects()[i].kind;
    EXPECT_LT((ba.max() - bb.max()).cwiseAbs().maxCoeff(), 1e-4) << s.objects()[i].kind;
    EXPECT_NEAR(signedVolume(b), signedVolume(a), 1e-3 * (1.0 + std::fabs(signedVolume(a)))) << "winding kept";
  }
  // Triangle by triangle: the same heights.
  double worst = 0;
  for (std::size_t t = 0; t < s.triangleCount(); ++t) {
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, double(std::fabs(s.vertices()[s.triangles()[t][k]].z() - back.vertices()[back.triangles()[t][k]].z())));
    }
  }
  EXPECT_LT(worst, 1e-4);
  // scene.ply is z up as it is; an explicit y turns it like any y-up file.
  const Scene ply = importMesh(dir / "scene.ply", "");
  EXPECT_LT((ply.bounds().max() - s.bounds().max()).cwiseAbs().maxCoeff(), 1e-5f);
  const Scene ply_y = importMesh(dir / "scene.ply", "", UpAxis::kY);
  EXPECT_NEAR(ply_y.bounds().max().z(), s.bounds().max().y(), 1e-4);
  EXPECT_NEAR(ply_y.bounds().min().y(), -s.bounds().max().z(), 1e-4);
}

TEST(SceneAxes, FilesWithoutUpAxisFollowAssimpYUpAndPlyIsZUp) {
  const fs::path dir = scratch("up_default");
  fs::create_directories(dir);
  writeFileAtomic(dir / "map.json", std::string(R"({"rules": [], "default": "Rocks"})"));
  writeFileAtomic(dir / "tri.obj", std::string("o thing\nv 0 3 0\nv 1 3 0\nv 0 3 1\nf 1 2 3\n"));
  const Scene obj = importMesh(dir / "tri.obj", dir / "map.json");
  EXPECT_NEAR(obj.bounds().min().z(), 3.0, 1e-6);
  EXPECT_NEAR(obj.bounds().max().y(), 0.0, 1e-6);
  EXPECT_NEAR(obj.bounds().min().y(), -1.0, 1e-6);
  EXPECT_NEAR(importMesh(dir / "tri.obj", dir / "map.json", UpAxis::kZ).bounds().min().y(), 3.0, 1e-6);
  writeFileAtomic(dir / "tri.ply", std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                                   "end_header\n0 0 5\n1 0 5\n0 1 5\n3 0 1 2\n"));
  EXPECT_NEAR(importMesh(dir / "tri.ply", dir / "map.json").bounds().min().z(), 5.0, 1e-6);
  EXPECT_NEAR(importMesh(dir / "tri.ply", dir / "map.json", UpAxis::kY).bounds().min().y(), -5.0, 1e-6);
}

// ---- Hostile meshes --------------------------------------------------------------------------------

std::string asciiPly(const std::vector<std::array<float, 3>>& v, const std::vector<std::vector<int>>& faces, bool semantic) {
  std::ostringstream o;
  o << "ply\nformat ascii 1.0\nelement vertex " << v.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
    << "element face " << faces.size() << "\nproperty list uchar int vertex_indices\n";
  if (semantic) o << "property uchar semantic\nproperty int instance\n";
  o << "end_header\n";
  for (const auto& p : v) o << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& f : faces) {
    o << f.size();
    for (int i : f) o << " " << i;
    if (semantic) o << " 4 1";
    o << "\n";
  }
  return o.str();
}

std::string binaryPly(const std::vector<std::array<float, 3>>& v, const std::vector<std::vector<int>>& faces, bool semantic) {
  std::ostringstream o;
  o << "ply\nformat binary_little_endian 1.0\nelement vertex " << v.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n"
    << "element face " << faces.size() << "\nproperty list uchar int vertex_indices\n";
  if (semantic) o << "property uchar semantic\nproperty int instance\n";
  o << "end_header\n";
  std::string s = o.str();
  auto raw = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  for (const auto& p : v) raw(p.data(), 12);
  for (const auto& f : faces) {
    const auto n = static_cast<std::uint8_t>(f.size());
    raw(&n, 1);
    for (int i : f) raw(&i, 4);
    if (semantic) {
      const std::uint8_t cls = 4;
      const std::int32_t inst = 1;
      raw(&cls, 1);
      raw(&inst, 4);
    }
  }
  return s;
}

// importMesh must throw IoError with one line that names the file.
void expectRefused(const fs::path& file, const fs::path& classes, const std::string& what) {
  try {
    const Scene s = importMesh(file, classes);
    ADD_FAILURE() << what << ": accepted (" << s.triangleCount() << " triangles)";
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << what << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << what << ": " << msg;
  }
}

TEST(SceneBadInput, HostilePlyIsRefusedNotACrash) {
  const fs::path dir = scratch("hostile_ply");
  fs::create_directories(dir);
  writeFileAtomic(dir / "map.json", std::string(R"({"rules": [], "default": "Rocks"})"));
  const fs::path map = dir / "map.json";
  const std::vector<std::array<float, 3>> tri = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<std::array<float, 3>> with_nan = {{{0, 0, 0}}, {{nan, 0, 0}}, {{0, 1, 0}}};
  for (bool semantic : {true, false}) {
    const std::string kind = semantic ? "semantic" : "plain";
    auto write = [&](const std::string& name, const std::string& bytes) {
      const fs::path f = dir / (kind + "_" + name + ".ply");
      writeFileAtomic(f, bytes);
      return f;
    };
    expectRefused(write("index_past_end", asciiPly(tri, {{0, 1, 99}}, semantic)), map, kind + " index past the end");
    expectRefused(write("index_huge", binaryPly(tri, {{0, 1, 2}, {2, 1, 1 << 30}}, semantic)), map, kind + " huge index");
    expectRefused(write("index_negative", binaryPly(tri, {{0, -1, 2}}, semantic)), map, kind + " negative index");
    expectRefused(write("nan", binaryPly(with_nan, {{0, 1, 2}}, semantic)), map, kind + " NaN vertex");
    expectRefused(write("two_vertex_face", asciiPly(tri, {{0, 1}}, semantic)), map, kind + " face of two vertices");
    expectRefused(write("empty_face", asciiPly(tri, {{}}, semantic)), map, kind + " face of no vertices");
    // A sane file of the same kind still reads.
    const Scene ok = importMesh(write("sane", binaryPly(tri, {{0, 1, 2}}, semantic)), map);
    EXPECT_EQ(ok.triangleCount(), 1u) << kind;
  }
  // Vertex types other than CGAL's reader takes (it took a uchar z through a null pointer; fuzz_mesh_import).
  for (const char* decl : {"property float x\nproperty float y\nproperty uchar z\n", "property double x\nproperty double y\nproperty double z\n",
                           "property float x\nproperty float y\nproperty float z\nproperty float red\n"}) {
    const std::string text = std::string("ply\nformat ascii 1.0\nelement vertex 3\n") + decl +
                             "element face 1\nproperty list uchar int vertex_indices\nproperty uchar semantic\nend_header\n" +
                             (std::string(decl).find("red") != std::string::npos ? "0 0 0 1\n1 0 0 1\n0 1 0 1\n" : "0 0 0\n1 0 0\n0 1 0\n") +
                             "3 0 1 2 4\n";
    const fs::path f = dir / "vertex_types.ply";
    writeFileAtomic(f, text);
    EXPECT_THROW(readScenePly(f), IoError) << decl;
  }
  // Elements other than vertex then face (an edge element made CGAL read an uninitialised flag;
  // fuzz_mesh_import), and a face list of another name.
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\nproperty uchar semantic\n";
  for (const std::string& elements :
       {"element vertex 3\n" + xyz + "element edge 1\nproperty list uchar int vertex_indices\n" + face,
        "element vertex 3\n" + xyz + "element vertex 0\n" + xyz + face, face + "element vertex 3\n" + xyz,
        "element vertex 3\n" + xyz + "element face 1\nproperty list uchar int corners\nproperty uchar semantic\n"}) {
    const fs::path f = dir / "elements.ply";
    writeFileAtomic(f, "ply\nformat ascii 1.0\n" + elements + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 4\n");
    EXPECT_THROW(readScenePly(f), IoError) << elements;
  }
  // Control characters and bytes outside ASCII in the header (assimp read on forever past a vertical tab before
  // end_header; fuzz_mesh_import); a comment may hold UTF-8.
  for (const std::string& header : {std::string("\v\vend_header"), std::string("property float z\x01\nend_header"),
                                    std::string("property float z\xc3\xa9\nend_header")}) {
    const fs::path f = dir / "controls.ply";
    writeFileAtomic(f, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n" +
                           std::string(header.rfind("\v", 0) == 0 ? "property float z\n" : "") + header +
                           "\n0 0 0\n1 0 0\n0 1 0\n");
    EXPECT_THROW(readScenePly(f), IoError) << header;
    EXPECT_THROW(importMesh(f, map), IoError) << header;
  }
  writeFileAtomic(dir / "utf8_comment.ply", std::string("ply\nformat ascii 1.0\ncomment cr\xc3\xa9\xc3\xa9\nelement vertex 3\n") +
                                             "property float x\nproperty float y\nproperty float z\nelement face 1\n" +
                                             "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(importMesh(dir / "utf8_comment.ply", map).triangleCount(), 1u);
  // readScenePly itself (the datasets' and eval's reader) refuses too.
  EXPECT_THROW(readScenePly(dir / "semantic_index_past_end.ply"), IoError);
  EXPECT_THROW(readScenePly(dir / "semantic_nan.ply"), IoError);
}

// The body is checked against the header before assimp or CGAL read it: assimp's ascii reader took a list's
// count from whatever number a line held, and a 269-byte file asked for 2 GiB (fuzz_mesh_import).
TEST(SceneBadInput, PlyBodyMustHoldWhatItsHeaderDeclares) {
  const fs::path dir = scratch("ply_body");
  fs::create_directories(dir);
  writeFileAtomic(dir / "map.json", std::string(R"({"rules": [], "default": "Rocks"})"));
  const fs::path map = dir / "map.json";
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
  struct Case {
    std::string what, bytes, says;
  };
  const std::string le = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                         "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  std::string vertex_bytes(36, '\0');
  const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::vector<Case> cases = {
      {"a count far past its type (the finding)", head + verts + "77777777 0 1 2\n",
       "line 13, element face 0 (of 1): '77777777' of vertex_indices is no uchar in the type's range"},
      {"a count past the line", head + verts + "4 0 1 2\n", "list vertex_indices claims 4 items, the line holds 3"},
      {"a word that is no number", head + verts + "3 0 $clr.diffuse 2\n", "'$clr.diffuse' of vertex_indices is no int"},
      {"a NUL in the body", head + verts + std::string("3 0 1\0 2\n", 9), "a byte 0"},
      {"a face on two lines", head + verts + "3 0 1\n2\n", "claims 3 items, the line holds 2"},
      {"a vertex on two lines", head + "0 0\n0\n1 0 0\n0 1 0\n3 0 1 2\n", "fewer numbers than its properties"},
      {"two vertices on one line", head + "0 0 0 1 0 0\n0 1 0\n" + "3 0 1 2\n", "more numbers than its properties"},
      {"a NaN coordinate", head + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "is no float (a finite number)"},
      {"an index past the vertices", head + verts + "3 0 1 3\n", "refers to vertex 3 but the file declares 3"},
      {"a file that ends early", head + verts, "line 13, element face 0 (of 1): the file ends before it"},
      {"an element without properties that claims instances",
       "ply\nformat ascii 1.0\nelement nothing 1000000000000\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n" + verts,
       "element nothing claims instances but has no property"},
      {"a binary list claiming 2^31 items", le + vertex_bytes + u32(1u << 31) + u32(0) + u32(1) + u32(2),
       "list vertex_indices claims 2147483648 items, more than the file's 12 bytes left"},
      {"a binary vertex table past the file",
       "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n" + vertex_bytes,
       "element vertex declares 4000000000 instances of 12 bytes, more than the file's 36 bytes left"},
      {"a binary index past the vertices", le + vertex_bytes + u32(3) + u32(0) + u32(1) + u32(7), "refers to vertex 7"},
  };
  for (const Case& c : cases) {
    const fs::path f = dir / "body.ply";
    writeFileAtomic(f, c.bytes);
    for (const bool scene_reader : {false, true}) {
      try {
        scene_reader ? (void)readScenePly(f) : (void)importMesh(f, map);
        ADD_FAILURE() << c.what << ": accepted";
      } catch (const IoError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.find('\n'), std::string::npos) << c.what << ": " << msg;
        // readScenePly may refuse the layout first (no semantic property); the body's message is importMesh's.
        if (!scene_reader) {
          EXPECT_NE(msg.find(c.says), std::string::npos) << c.what << ": " << msg;
        }
      }
    }
  }
  // What real writers emit still reads: CRLF, spaces at a line's end, "+1" and "1e0", a tab, a big-endian file,
  // and something after the last element.
  writeFileAtomic(dir / "crlf.ply", "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                                    "property float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
                                    "end_header\r\n0 0 0 \r\n+1 0 0\r\n0 1e0\t0\r\n3 0 1 2\r\n\r\n");
  EXPECT_EQ(importMesh(dir / "crlf.ply", map).triangleCount(), 1u);
  std::string be = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const auto be_float = [](float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    std::string out(4, '\0');
    for (int k = 0; k < 4; ++k) out[k] = static_cast<char>(u >> (24 - 8 * k));
    return out;
  };
  for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) be += be_float(v);
  be += std::string("\x03\0\0\0\0\0\0\0\x01\0\0\0\x02", 13);
  writeFileAtomic(dir / "be.ply", be);
  EXPECT_EQ(importMesh(dir / "be.ply", map).triangleCount(), 1u);
}

// A file goes to assimp only when an importer of its extension recognises it: otherwise assimp offered it to every
// importer, and a mesh.glb holding "GeometryNode" went to the OpenGEX importer, which read past its buffer
// (fuzz_mesh_import).
TEST(SceneBadInput, AFileIsReadOnlyByAnImporterOfItsExtension) {
  const fs::path dir = scratch("importer_of_extension");
  fs::create_directories(dir);
  writeFileAtomic(dir / "map.json", std::string(R"({"rules": [], "default": "Rocks"})"));
  const std::string opengex = std::string("Source\x98\x93\xab\xa8", 10) + std::string(1, '\0') + "geometrynode ";
  for (const char* name : {"mesh.glb", "mesh.gltf", "mesh.stl"}) {
    writeFileAtomic(dir / name, opengex);
    try {
      importMesh(dir / name, dir / "map.json");
      ADD_FAILURE() << name << ": accepted";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("no assimp importer of ." + fs::path(name).extension().string().substr(1)), std::string::npos)
          << e.what();
    }
  }
  // The same words in a file of an extension assimp does not read, or of none.
  for (const char* name : {"mesh.xyz", "mesh"}) {
    writeFileAtomic(dir / name, opengex);
    try {
      importMesh(dir / name, dir / "map.json");
      ADD_FAILURE() << name << ": accepted";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("assimp reads no"), std::string::npos) << e.what();
    }
  }
  // An OBJ is still an OBJ.
  writeFileAtomic(dir / "tri.obj", std::string("o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(importMesh(dir / "tri.obj", dir / "map.json").triangleCount(), 1u);
}

TEST(SceneBadInput, GlbWithIndexPastItsVerticesIsRefused) {
  std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::vector<std::uint16_t> idx = {0, 2, 99, 0};
  std::string bin;
  const std::size_t op = appendBin(bin, pos), oi = appendBin(bin, idx);
  using nlohmann::json;
  json g;
  g["asset"] = {{"version", "2.0"}};
  g["scene"] = 0;
  g["scenes"] = json::array({{{"nodes", {0}}}});
  g["nodes"] = json::array({{{"name", "bad"}, {"mesh", 0}}});
  g["meshes"] = json::array({{{"name", "bad"}, {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}});
  g["buffers"] = json::array({{{"byteLength", bin.size()}}});
  g["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", op}, {"byteLength", 36}},
                                  {{"buffer", 0}, {"byteOffset", oi}, {"byteLength", 6}}});
  g["accessors"] = json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                 {"min", {0.0, 0.0, 0.0}}, {"max", {1.0, 0.0, 1.0}}},
                                {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}});
  const fs::path dir = scratch("hostile_glb");
  fs::create_directories(dir);
  writeFileAtomic(dir / "bad.glb", makeGlb(g, bin));
  writeFileAtomic(dir / "map.json", std::string(R"({"rules": [], "default": "Rocks"})"));
  EXPECT_THROW(importMesh(dir / "bad.glb", dir / "map.json"), IoError);
}

// libstdc++'s regex compiler overflowed a long on a 19-digit repeat count (UBSan; fuzz_json_files).
TEST(SceneBadInput, ClassMapPatternWithHugeNumbersIsRefused) {
  const fs::path dir = scratch("huge_pattern");
  const fs::path glb = writeHandGlb(dir);
  const std::string long_pattern(1001, 'a');  // the compiler recursed once a character (a stack overflow at 27,000)
  for (const std::string& pattern : {std::string("a{7777777777777777777}"), std::string("(a)\\\\7777777777777777777"),
                                    std::string("b{1,12345678}"), long_pattern}) {
    writeFileAtomic(dir / "map.json", std::string(R"({"rules": [{"pattern": ")") + pattern + R"(", "class": "Houses"}]})");
    EXPECT_THROW(importMesh(glb, dir / "map.json"), IoError) << pattern;
  }
  writeFileAtomic(dir / "map.json", std::string(R"({"rules": [{"pattern": "roof_12345678|x{1,3}", "class": "Houses"}], "default": "Terrain"})"));
  EXPECT_NO_THROW(importMesh(glb, dir / "map.json")) << "long digit runs outside a repeat count are names";
}

// The chunk table checked before assimp reads it (glb_header.cpp): assimp allocated whatever the JSON chunk claimed.
TEST(SceneBadInput, GlbWithLyingChunkTableIsRefusedBeforeAssimpReadsIt) {
  const fs::path dir = scratch("hostile_glb_chunks");
  const fs::path good = writeHandGlb(dir);
  const fs::path map = dir / "hand_classes.json";
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 28u);
  EXPECT_EQ(importMesh(good, map).objects().size(), 2u) << "the hand-written glb passes the check";
  auto u32at = [](std::string b, std::size_t at, std::uint32_t v) {
    std::memcpy(&b[at], &v, 4);
    return b;
  };
  const std::uint32_t json_length = [&] {
    std::uint32_t v;
    std::memcpy(&v, &bytes[12], 4);
    return v;
  }();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"json_4gib", u32at(bytes, 12, 0xFF000024u)},
      {"bin_past_end", u32at(bytes, 20 + json_length, 0x7FFFFFF0u)},
      {"length_past_file", u32at(bytes, 8, static_cast<std::uint32_t>(bytes.size() + 4))},
      {"version_1", u32at(bytes, 4, 1)},
      {"first_chunk_bin", u32at(bytes, 16, 0x004E4942u)},
      {"header_only", bytes.substr(0, 12)},
      {"cut_in_chunk_header", u32at(bytes.substr(0, 16), 8, 16)},
  };
  for (const auto& [name, b] : cases) {
    for (const char* ext : {".glb", ".gltf", ".obj"}) {  // assimp reads the magic whatever the name
      const fs::path f = dir / (name + ext);
      writeFileAtomic(f, b);
      try {
        importMesh(f, map);
        ADD_FAILURE() << name << ext << " was imported";
      } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("binary glTF"), std::string::npos) << name << ext << ": " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace autoland::scenes
