// The scene generator: the same seed gives the same bytes, the presets' classes and geometry, closed outward meshes, checked parameters.
#include "scene_files.hpp"

#include "../src/scenes/shapes.hpp"

#include <Eigen/Dense>

namespace autoland::scenes {
namespace {

using namespace test;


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

// The share of footprints (discs of radius_m on a 0.2 m grid within half_m of the origin) on which the top surface
// is a plane within tol_m: the truth's flatness (a least-squares plane through 25 points of the disc).
double flatFootprintShare(const Scene& s, double half_m, double radius_m, double tol_m) {
  const TopSurface top(s);
  int discs = 0, flat = 0;
  for (double cy = -half_m; cy <= half_m + 1e-9; cy += 0.2) {
    for (double cx = -half_m; cx <= half_m + 1e-9; cx += 0.2) {
      Eigen::MatrixXd a(25, 3);
      Eigen::VectorXd z(25);
      int n = 0;
      for (int ring = 0; ring < 3; ++ring) {
        const int k = ring == 0 ? 1 : 12;
        for (int i = 0; i < k; ++i) {
          const double r = radius_m * ring / 2.0, t = 2 * M_PI * i / k;
          const double x = cx + r * std::cos(t), y = cy + r * std::sin(t);
          a.row(n) << x, y, 1.0;
          z(n++) = top.top(static_cast<float>(x), static_cast<float>(y));
        }
      }
      const Eigen::VectorXd plane = a.colPivHouseholderQr().solve(z);
      ++discs;
      if ((a * plane - z).cwiseAbs().maxCoeff() <= tol_m) ++flat;
    }
  }
  return static_cast<double>(flat) / discs;
}

TEST(SceneGenerate, FoliageLeavesNoFootprintSizedPlaneOnACrown) {
  // A crown's hull with a 3 m x 3 m top: a footprint (the truth's 0.26 m radius, the UAV's 0.4 m) is flat on all of
  // it; with the leaf clumps over it, the truth's on few places, the UAV's on none.
  const TriMesh hull = makeBox({3.0, 3.0, 0.6});
  Scene bare, leafy;
  bare.add(SemanticClass::kTrees, "tree_standing", hull, true);
  TriMesh crown = hull;
  crown.append(gen::foliage(hull, 7, gen::kLeafSpacingM));
  leafy.add(SemanticClass::kTrees, "tree_standing", crown, true);
  EXPECT_EQ(flatFootprintShare(bare, 1.1, 0.26, 0.04), 1.0);
  EXPECT_EQ(flatFootprintShare(bare, 1.1, 0.4, 0.04), 1.0);
  EXPECT_LT(flatFootprintShare(leafy, 1.1, 0.26, 0.04), 0.05);
  EXPECT_EQ(flatFootprintShare(leafy, 1.1, 0.4, 0.04), 0.0);  // the detectors' footprint (the UAV's radius)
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
  // Per class: [least, most] triangles of a default block (the trees' crowns with their leaf clumps).
  const std::map<SemanticClass, std::pair<std::size_t, std::size_t>> sane = {
      {SemanticClass::kTerrain, {100'000, 1'000'000}}, {SemanticClass::kTrees, {500, 150'000}},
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

// The paper's comparison sites: each preset has the kinds that make it that site, and every closed part of them is a
// valid outward mesh.
struct SitePreset {
  const char* preset;
  std::vector<const char*> kinds;  // each must be there
  bool houses;                     // any building at all
};

class SitePresets : public ::testing::TestWithParam<SitePreset> {};

TEST_P(SitePresets, HaveTheirKindsAndValidClosedMeshes) {
  const SitePreset& sp = GetParam();
  const Scene s = generateScene(preset(sp.preset));
  std::set<std::string> kinds;
  int houses = 0, bad = 0, checked = 0;
  for (const SceneObject& o : s.objects()) {
    kinds.insert(o.kind);
    houses += o.class_id == static_cast<std::uint8_t>(SemanticClass::kHouses);
    if (!o.closed || o.class_id == static_cast<std::uint8_t>(SemanticClass::kRocks)) continue;  // rocks: the city test
    for (const TriMesh& part : components(s.objectMesh(o))) {
      const MeshValidity v = checkMesh(part);
      ++checked;
      bad += !v.closed || !v.outward_oriented || v.self_intersects || v.degenerate_faces > 0;
    }
  }
  for (const char* k : sp.kinds) EXPECT_TRUE(kinds.count(k)) << sp.preset << ": no " << k;
  EXPECT_EQ(houses > 0, sp.houses) << sp.preset;
  EXPECT_GT(checked, 5);
  EXPECT_EQ(bad, 0) << sp.preset;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, SitePresets,
    ::testing::Values(SitePreset{"open-area", {"soil", "grass", "tree_standing", "bush", "stones"}, false},
                      SitePreset{"road-rubble", {"road", "sidewalk", "rubble_pile", "rubble_field", "bus", "road_debris"}, true},
                      SitePreset{"pancake-street", {"road", "house_pancake_collapse", "debris", "car_upright"}, true},
                      SitePreset{"partial-house", {"house_partial_collapse", "debris", "barrier", "grass_clump"}, true}),
    [](const ::testing::TestParamInfo<SitePreset>& i) {
      std::string n = i.param.preset;
      n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
      return n;
    });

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

}  // namespace
}  // namespace autoland::scenes
