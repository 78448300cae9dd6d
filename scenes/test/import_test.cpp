// Users' meshes through assimp: what is imported, what is refused (hostile PLY and glTF, class maps), before assimp reads it.
#include "scene_files.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cstdlib>

namespace autoland::scenes {
namespace {

using namespace test;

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

// A PLY another program classified per face (a 2.5D mesh from a lidar survey: Terrain, Trees, Houses), all its faces
// of instance 0: every face keeps its class, the instance split into one object per class, and the split is counted.
TEST(SceneImport, APlyInstanceSpanningThreeClassesKeepsEveryFacesClass) {
  const fs::path dir = scratch("ply_three_classes");
  fs::create_directories(dir);
  const std::string header =
      "ply\nformat ascii 1.0\ncomment written by hand from the PLY specification\nelement vertex 5\n"
      "property float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\n"
      "property uchar semantic\nproperty int instance\nend_header\n";
  const std::string body = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
                           "3 0 1 4 0 0\n3 1 2 4 1 0\n3 2 3 4 0 0\n3 3 0 4 6 0\n";  // Terrain, Trees, Terrain, Houses
  writeFileAtomic(dir / "survey.ply", header + body);
  int split = -1;
  const Scene s = importMesh(dir / "survey.ply", {}, UpAxis::kAuto, &split);
  EXPECT_EQ(split, 1);
  ASSERT_EQ(s.objects().size(), 3u);
  std::map<std::uint8_t, int> faces;
  for (std::uint32_t t = 0; t < s.triangleCount(); ++t) ++faces[s.semantic()[t]];
  EXPECT_EQ(faces, (std::map<std::uint8_t, int>{{static_cast<std::uint8_t>(SemanticClass::kTerrain), 2},
                                                 {static_cast<std::uint8_t>(SemanticClass::kTrees), 1},
                                                 {static_cast<std::uint8_t>(SemanticClass::kHouses), 1}}));
  for (const auto& o : s.objects()) {  // one class an object, as its faces say
    for (std::uint32_t t = 0; t < s.triangleCount(); ++t) {
      if (s.instance()[t] == o.instance) {
        EXPECT_EQ(s.semantic()[t], o.class_id);
      }
    }
  }
  int again = -1;
  readScenePly(dir / "survey.ply", &again);
  EXPECT_EQ(again, 1);
}

// A textured quad in OBJ written by hand from the format (vt, usemtl, an MTL with map_Kd) and a texture of odd size:
// each vertex's texture coordinate and the image come in; the same file written again by assimp's own exporter (the
// `assimp` tool, Debian's assimp-utils) as OBJ, as glb beside its image and as glb with the image inside imports alike;
// a map_Kd naming no file is refused with one line naming it.
TEST(SceneImport, AnObjWithATextureKeepsItsImageAndCoordinates) {
  const fs::path dir = scratch("textured_obj");
  fs::create_directories(dir);
  cv::Mat image(23, 37, CV_8UC3);
  cv::randu(image, 0, 256);
  ASSERT_TRUE(cv::imwrite((dir / "ground photo.png").string(), image));
  writeFileAtomic(dir / "site.mtl", std::string("newmtl ground\nKd 1 1 1\nmap_Kd ground photo.png\n"));
  // A 4 m square at z = 0 in a z-up file; u along x, v along y over half the image.
  const std::string obj = "mtllib site.mtl\no ground\nv 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\n"
                          "vt 0 0\nvt 1 0\nvt 1 0.5\nvt 0 0.5\nusemtl ground\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
  writeFileAtomic(dir / "site.obj", obj);
  writeFileAtomic(dir / "map.json", std::string(R"({"rules": [], "default": "Terrain"})"));
  const auto check = [&](const fs::path& file) {
    const Scene s = importMesh(file, dir / "map.json", UpAxis::kZ);
    ASSERT_EQ(s.textures().size(), 1u) << file;
    EXPECT_EQ(cv::norm(s.textures()[0].image, image, cv::NORM_INF), 0.0) << file;
    ASSERT_EQ(s.objects().size(), 1u);
    EXPECT_EQ(s.objects()[0].texture, 0);
    ASSERT_EQ(s.uv().size(), s.vertices().size());
    ASSERT_EQ(s.vertices().size(), 4u);
    for (std::size_t v = 0; v < 4; ++v) {
      EXPECT_FLOAT_EQ(s.uv()[v].x(), s.vertices()[v].x() / 4.0f) << file;
      EXPECT_FLOAT_EQ(s.uv()[v].y(), s.vertices()[v].y() / 8.0f) << file;
    }
  };
  check(dir / "site.obj");
  const std::string command = "cd '" + dir.string() + "' && assimp export site.obj by-assimp.obj > assimp.log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "assimp's exporter (Debian's assimp-utils; scripts/install-deps.sh --tests): "
                                              << readTextFile(dir / "assimp.log");
  check(dir / "by-assimp.obj");
  // glTF (binary), its image a file beside it; z kept up (the check reads x and y), glTF's v down turned by assimp.
  const std::string glb = "cd '" + dir.string() + "' && assimp export site.obj by-assimp.glb -fglb2 > assimp.log 2>&1";
  ASSERT_EQ(std::system(glb.c_str()), 0) << readTextFile(dir / "assimp.log");
  check(dir / "by-assimp.glb");
  // The image embedded in the glb (assimp's -embtex), read with no file beside it.
  const std::string embedded = "cd '" + dir.string() + "' && assimp export site.obj embedded.glb -fglb2 -embtex > assimp.log 2>&1";
  ASSERT_EQ(std::system(embedded.c_str()), 0) << readTextFile(dir / "assimp.log");
  fs::create_directories(dir / "alone");
  fs::rename(dir / "embedded.glb", dir / "alone" / "embedded.glb");
  check(dir / "alone" / "embedded.glb");
  writeFileAtomic(dir / "missing.mtl", std::string("newmtl ground\nmap_Kd no-such-photo.png\n"));
  std::string broken = obj;
  broken.replace(broken.find("site.mtl"), 8, "missing.mtl");
  writeFileAtomic(dir / "missing.obj", broken);
  try {
    importMesh(dir / "missing.obj", dir / "map.json", UpAxis::kZ);
    FAIL() << "a texture that does not exist was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-photo.png"), std::string::npos) << e.what();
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
  // A property declared twice in one element, of two types (CGAL's reader took the first by name through a null
  // pointer; fuzz_mesh_import): refused by the header check, for scene.ply and for assimp alike.
  const std::string twice = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 1\nproperty list uchar int vertex_indices\nproperty uchar semantic\nproperty uchar instance\n"
                            "property int instance\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 4 1 1\n";
  writeFileAtomic(dir / "twice.ply", twice);
  EXPECT_THROW(readScenePly(dir / "twice.ply"), IoError);
  expectRefused(dir / "twice.ply", map, "a property declared twice");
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

// A glTF's JSON checked before assimp reads it (glb_header.cpp): an image's mimeType that is no media type (assimp's
// import of an embedded image read at address 1 past a missing '/': fuzz_mesh_import), in a glb and in a .gltf, and
// JSON that is not UTF-8, are one line each; "image/png" passes the check.
TEST(SceneBadInput, GltfImageWhoseMimeTypeIsNoMediaTypeIsRefused) {
  const fs::path dir = scratch("gltf_mimetype");
  const fs::path map = dir / "hand_classes.json";
  std::string bytes;
  {
    std::ifstream in(writeHandGlb(dir), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::uint32_t json_length = 0, bin_length = 0;
  std::memcpy(&json_length, &bytes[12], 4);
  std::memcpy(&bin_length, &bytes[20 + json_length], 4);
  const nlohmann::json g = nlohmann::json::parse(bytes.substr(20, json_length));
  const std::string bin = bytes.substr(28 + json_length, bin_length);
  const auto withImage = [&](const nlohmann::json& mime) {
    nlohmann::json h = g;
    h["images"] = nlohmann::json::array({{{"bufferView", 0}, {"mimeType", mime}}});
    return h;
  };
  const auto refusal = [&](const fs::path& f) {
    try {
      importMesh(f, map);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("imported");
  };
  writeFileAtomic(dir / "png.glb", makeGlb(withImage("png"), bin));
  writeFileAtomic(dir / "number.glb", makeGlb(withImage(7), bin));
  writeFileAtomic(dir / "png.gltf", withImage("jpeg").dump());
  for (const char* f : {"png.glb", "number.glb", "png.gltf"}) {
    const std::string why = refusal(dir / f);
    EXPECT_NE(why.find("mimeType"), std::string::npos) << f << ": " << why;
    EXPECT_EQ(why.find('\n'), std::string::npos) << f;
  }
  writeFileAtomic(dir / "latin1.gltf", std::string("{\"asset\": {\"version\": \"2.0\", \"generator\": \"caf\xe9\"}}"));
  EXPECT_NE(refusal(dir / "latin1.gltf").find("does not parse"), std::string::npos) << refusal(dir / "latin1.gltf");
  writeFileAtomic(dir / "media.glb", makeGlb(withImage("image/png"), bin));
  EXPECT_EQ(refusal(dir / "media.glb").find("mimeType"), std::string::npos) << refusal(dir / "media.glb");
}

}  // namespace
}  // namespace autoland::scenes
