// Users' meshes into scenes (assimp), with classes from node or material names.
#include <autoland/io/files.hpp>
#include <autoland/scenes/scene.hpp>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>

namespace autoland::scenes {

namespace fs = std::filesystem;

namespace {

struct ClassRule {
  std::regex pattern;
  std::string text;
  std::uint8_t class_id;
};

std::uint8_t classByName(const std::string& name, const std::string& where) {
  for (const ClassInfo& c : kClasses) {
    if (name == c.name) return c.id;
  }
  std::string known;
  for (const ClassInfo& c : kClasses) known += (known.empty() ? "" : ", ") + std::string(c.name);
  throw io::IoError(where + ": unknown class '" + name + "' (known: " + known + ")");
}

struct ClassMap {
  std::vector<ClassRule> rules;
  bool has_default = false;
  std::uint8_t default_class = 0;
};

ClassMap readClassMap(const fs::path& path) {
  const std::string where = path.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(io::readTextFile(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw io::IoError(where + ": not valid JSON (" + e.what() + ")");
  }
  ClassMap map;
  if (!j.is_object() || !j.contains("rules") || !j.at("rules").is_array()) {
    throw io::IoError(where + ": expected {\"rules\": [{\"pattern\": REGEX, \"class\": NAME}, ...]}");
  }
  for (const auto& r : j.at("rules")) {
    if (!r.is_object() || !r.contains("pattern") || !r.contains("class") || !r.at("pattern").is_string() ||
        !r.at("class").is_string()) {
      throw io::IoError(where + ": every rule needs a string 'pattern' and a string 'class'");
    }
    const std::string text = r.at("pattern").get<std::string>();
    try {
      map.rules.push_back({std::regex(text, std::regex::icase | std::regex::ECMAScript), text,
                           classByName(r.at("class").get<std::string>(), where)});
    } catch (const std::regex_error& e) {
      throw io::IoError(where + ": bad pattern '" + text + "' (" + e.what() + ")");
    }
  }
  if (j.contains("default")) {
    if (!j.at("default").is_string()) throw io::IoError(where + ": 'default' must be a class name");
    map.has_default = true;
    map.default_class = classByName(j.at("default").get<std::string>(), where);
  }
  return map;
}

void collect(const aiScene* ai, const aiNode* node, const aiMatrix4x4& parent, const ClassMap& map,
             const fs::path& file, Scene& scene, std::size_t& triangles) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = ai->mMeshes[node->mMeshes[k]];
    TriMesh t;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      t.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      t.triangles.push_back({static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                             static_cast<int>(face.mIndices[2])});
    }
    if (t.triangles.empty()) continue;
    const std::string node_name = node->mName.C_Str();
    aiString mat_name;
    if (mesh->mMaterialIndex < ai->mNumMaterials) ai->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_NAME, mat_name);
    const std::string material = mat_name.C_Str();
    const std::string mesh_name = mesh->mName.C_Str();
    int cls = -1;
    for (const ClassRule& r : map.rules) {
      if (std::regex_search(node_name, r.pattern) || std::regex_search(material, r.pattern) ||
          std::regex_search(mesh_name, r.pattern)) {
        cls = r.class_id;
        break;
      }
    }
    if (cls < 0) {
      if (!map.has_default) {
        throw io::IoError(file.string() + ": node '" + node_name + "' (material '" + material +
                          "') matches no class rule and the class map has no default");
      }
      cls = map.default_class;
    }
    std::string kind = node_name.empty() ? std::string("mesh") : node_name;
    for (char& c : kind) {
      if (c == '/' || c == ' ') c = '_';
    }
    scene.add(static_cast<SemanticClass>(cls), kind, t, false);
    triangles += t.triangles.size();
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(ai, node->mChildren[c], T, map, file, scene, triangles);
}

bool plyHasSemantic(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 64 && std::getline(in, line); ++i) {
    if (line.rfind("end_header", 0) == 0) break;
    if (line.find("property") == 0 && line.find(" semantic") != std::string::npos) return true;
  }
  return false;
}

}  // namespace

Scene importMesh(const fs::path& mesh, const fs::path& classes_json) {
  if (!fs::exists(mesh)) throw io::IoError("mesh " + mesh.string() + " does not exist");
  std::string ext = mesh.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(c));
  if (ext == ".ply" && plyHasSemantic(mesh)) {
    Scene s = readScenePly(mesh);
    if (s.triangleCount() == 0) throw io::IoError(mesh.string() + ": holds no triangles");
    return s;
  }
  if (classes_json.empty()) throw io::IoError("importing " + mesh.string() + " needs a class map (--classes MAP.json)");
  const ClassMap map = readClassMap(classes_json);
  Assimp::Importer importer;
  const aiScene* ai = importer.ReadFile(mesh.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                           aiProcess_SortByPType);
  if (!ai || !ai->mRootNode) {
    throw io::IoError("cannot read mesh " + mesh.string() + ": " + importer.GetErrorString());
  }
  Scene scene;
  scene.params.preset = "import";
  std::size_t triangles = 0;
  collect(ai, ai->mRootNode, aiMatrix4x4(), map, mesh, scene, triangles);
  if (triangles == 0) throw io::IoError(mesh.string() + ": holds no triangles (points or lines only?)");
  return scene;
}

}  // namespace autoland::scenes
