// The scene's files: scene.json read back, scene.glb (+Y up, as glTF wants) and scene.ply (z up) through another program's reader, an unwritable folder.
#include "scene_files.hpp"

namespace autoland::scenes {
namespace {

using namespace test;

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

// A textured square and an untextured box: the texture's image, its coordinates and the objects that use it come back
// from the scene directory; a texture file that is not there is one error naming it.
TEST(SceneTextures, ComeBackFromTheSceneDirectoryAndAMissingImageIsRefused) {
  Scene scene;
  TriMesh square;
  for (int i = 0; i < 4; ++i) {
    square.vertices.emplace_back((i & 1) ? 4.0 : 0.0, (i & 2) ? 4.0 : 0.0, 0.0);
    square.uv.emplace_back((i & 1) ? 1.0 : 0.0, (i & 2) ? 0.5 : 0.0);
  }
  square.triangles = {{0, 1, 3}, {0, 3, 2}};
  cv::Mat image(5, 7, CV_8UC3);
  cv::randu(image, 0, 256);
  const int t = scene.addTexture(image);
  scene.add(SemanticClass::kRocks, "box", makeBoxMinMax({5, 5, 0.5}, {6, 6, 1}), true);
  scene.add(SemanticClass::kTerrain, "ground", square, false, t);
  const fs::path dir = scratch("textures");
  writeScene(scene, dir);
  Scene back = readScenePly(dir / "scene.ply");
  const SceneRecipe recipe = readSceneRecipe(dir / "scene.json");
  ASSERT_EQ(recipe.textures.size(), 1u);
  EXPECT_EQ(recipe.textures[0].file, "textures/0.png");
  EXPECT_FALSE(recipe.textures[0].detail);
  loadSceneTextures(back, recipe, dir);
  ASSERT_EQ(back.textures().size(), 1u);
  EXPECT_EQ(cv::norm(back.textures()[0].image, image, cv::NORM_INF), 0.0);
  ASSERT_EQ(back.objects().size(), 2u);
  EXPECT_EQ(back.objects()[0].texture, -1);
  EXPECT_EQ(back.objects()[1].texture, 0);
  ASSERT_EQ(back.uv().size(), back.vertices().size());
  for (std::size_t v = 0; v < back.vertices().size(); ++v) {
    if (back.vertices()[v].z() != 0.0f) continue;  // the square's corners
    EXPECT_FLOAT_EQ(back.uv()[v].x(), back.vertices()[v].x() / 4.0f);
    EXPECT_FLOAT_EQ(back.uv()[v].y(), back.vertices()[v].y() / 8.0f);
  }
  fs::remove(dir / "textures" / "0.png");
  Scene again = readScenePly(dir / "scene.ply");
  try {
    loadSceneTextures(again, recipe, dir);
    FAIL() << "a missing texture was not refused";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("textures/0.png"), std::string::npos) << e.what();
  }
}

TEST(SceneBadInput, UnwritableDirectoryLeavesNothing) {
  const fs::path base = scratch("unwritable");
  fs::create_directories(base);
  writeFileAtomic(base / "file", std::string("x"));
  EXPECT_THROW(writeScene(generateScene(preset("test-pole")), base / "file" / "scene"), IoError);
  EXPECT_FALSE(fs::exists(base / "file" / "scene"));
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
  const nlohmann::json g = glbJsonChunk(dir / "scene.glb");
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

}  // namespace
}  // namespace autoland::scenes
