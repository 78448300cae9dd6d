// What the scenes' tests share: scratch folders, presets, a class map, and files of other programs' kinds written by hand
// (glTF binaries, PLY in ASCII and binary), with the measures the tests take of meshes.
#pragma once

#include <autoland/core/pose.hpp>
#include <autoland/base/files.hpp>
#include <autoland/io/hash.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/testing/scratch.hpp>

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
#include <unistd.h>

namespace autoland::scenes::test {

namespace fs = std::filesystem;

inline fs::path scratch(const std::string& name) { return testing::scratchDir("scene_test", name); }

inline SceneParams preset(const std::string& name, double size = 0.0) {
  SceneParams p = SceneParams::forPreset(name);
  if (size > 0) p.size_m = size;
  return p;
}

inline const Scene& defaultCityBlock() {
  static const Scene scene = generateScene(preset("city-block"));
  return scene;
}

std::map<std::uint8_t, std::size_t> trianglesPerClass(const Scene& s) {
  std::map<std::uint8_t, std::size_t> out;
  for (std::uint8_t c : s.semantic()) ++out[c];
  return out;
}

// Vertex-connected parts of a mesh.
inline std::vector<TriMesh> components(const TriMesh& m) {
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


inline fs::path writeClassMap(const fs::path& dir) {
  nlohmann::json j;
  for (const ClassInfo& c : kClasses) j["rules"].push_back({{"pattern", std::string("^") + c.name + "/"}, {"class", c.name}});
  fs::create_directories(dir);
  writeFileAtomic(dir / "classes.json", j.dump());
  return dir / "classes.json";
}


// A binary glTF 2.0 file (specification, "GLB File Format Specification"): a 12-byte header (magic
// "glTF", version 2, total length), a JSON chunk padded with spaces and a BIN chunk padded with zeros,
// each chunk's length a multiple of 4.
inline std::string makeGlb(const nlohmann::json& gltf, std::string bin) {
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
inline nlohmann::json glbJsonChunk(const fs::path& file) {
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
inline std::size_t appendBin(std::string& bin, const std::vector<T>& values) {
  while (bin.size() % 4 != 0) bin.push_back('\0');
  const std::size_t at = bin.size();
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  return at;
}

inline double signedVolume(const TriMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

inline Eigen::AlignedBox3d boundsOf(const TriMesh& m) {
  Eigen::AlignedBox3d b;
  for (const auto& v : m.vertices) b.extend(v);
  return b;
}

// A hand-written glTF 2.0 world, y up: a 40 m ground square at y = 0 (uint16 indices) and a 4 m box
// standing on it (uint32 indices), the box's node translated to z = 7 (glTF), i.e. autoland y = -7.
inline fs::path writeHandGlb(const fs::path& dir) {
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


inline std::string asciiPly(const std::vector<std::array<float, 3>>& v, const std::vector<std::vector<int>>& faces, bool semantic) {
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

inline std::string binaryPly(const std::vector<std::array<float, 3>>& v, const std::vector<std::vector<int>>& faces, bool semantic) {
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
inline void expectRefused(const fs::path& file, const fs::path& classes, const std::string& what) {
  try {
    const Scene s = importMesh(file, classes);
    ADD_FAILURE() << what << ": accepted (" << s.triangleCount() << " triangles)";
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << what << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << what << ": " << msg;
  }
}


}  // namespace autoland::scenes::test
