// Users' meshes into scenes (assimp), with classes from node or material names.
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/scenes/scene.hpp>
#include "glb_header.hpp"
#include "ply_header.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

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
  throw IoError(where + ": unknown class '" + name + "' (known: " + known + ")");
}

struct ClassMap {
  std::vector<ClassRule> rules;
  bool has_default = false;
  std::uint8_t default_class = 0;
};

namespace {

// libstdc++'s regex compiler multiplies a back-reference's or a repeat count's digits in a long without a check
// (signed overflow, found by fuzz_json_files): a number of more than 6 digits after '\\' or inside braces is
// refused before std::regex sees it.
// Its compiler also recurses once an atom: a 27,000-character pattern overflowed the stack (fuzz_json_files), so a
// pattern is at most 1,000 characters.
std::string patternNumberProblem(const std::string& text) {
  if (text.size() > 1000) return "a pattern of " + std::to_string(text.size()) + " characters; at most 1000";
  bool in_braces = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '{') in_braces = true;
    if (c == '}') in_braces = false;
    const bool after_backslash = c == '\\' && i + 1 < text.size();
    if (!in_braces && !after_backslash) continue;
    std::size_t j = after_backslash ? i + 1 : i;
    if (!after_backslash && !std::isdigit(static_cast<unsigned char>(c))) continue;
    std::size_t digits = 0;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j, ++digits;
    if (digits > 6) return "a number of " + std::to_string(digits) + " digits in a back-reference or repeat count";
    if (after_backslash) ++i;  // the escaped character is not a brace
  }
  return {};
}

}  // namespace

ClassMap readClassMap(const fs::path& path) {
  const std::string where = path.string();
  const nlohmann::json j = readJsonFile(path);
  ClassMap map;
  if (!j.is_object() || !j.contains("rules") || !j.at("rules").is_array()) {
    throw IoError(where + ": expected {\"rules\": [{\"pattern\": REGEX, \"class\": NAME}, ...]}");
  }
  for (const auto& r : j.at("rules")) {
    if (!r.is_object() || !r.contains("pattern") || !r.contains("class") || !r.at("pattern").is_string() ||
        !r.at("class").is_string()) {
      throw IoError(where + ": every rule needs a string 'pattern' and a string 'class'");
    }
    const std::string text = r.at("pattern").get<std::string>();
    if (const std::string problem = patternNumberProblem(text); !problem.empty()) {
      throw IoError(where + ": bad pattern '" + text + "' (" + problem + ")");
    }
    try {
      map.rules.push_back({std::regex(text, std::regex::icase | std::regex::ECMAScript), text,
                           classByName(r.at("class").get<std::string>(), where)});
    } catch (const std::regex_error& e) {
      throw IoError(where + ": bad pattern '" + text + "' (" + e.what() + ")");
    }
  }
  if (j.contains("default")) {
    if (!j.at("default").is_string()) throw IoError(where + ": 'default' must be a class name");
    map.has_default = true;
    map.default_class = classByName(j.at("default").get<std::string>(), where);
  }
  return map;
}

// The rotation that takes the file's up axis to autoland's +z (det +1, so triangle winding is kept).
Eigen::Matrix3d upRotation(int axis, int sign) {
  Eigen::Matrix3d R;
  if (axis == 2 && sign > 0) R = Eigen::Matrix3d::Identity();                       // z up
  else if (axis == 2) R << 1, 0, 0, 0, -1, 0, 0, 0, -1;                             // -z up
  else if (axis == 1 && sign > 0) R << 1, 0, 0, 0, 0, -1, 0, 1, 0;                  // y up: (x, -z, y)
  else if (axis == 1) R << 1, 0, 0, 0, 0, 1, 0, -1, 0;                              // -y up: (x, z, -y)
  else if (sign > 0) R << 0, 0, -1, 0, 1, 0, 1, 0, 0;                               // x up: (-z, y, x)
  else R << 0, 0, 1, 0, 1, 0, -1, 0, 0;                                             // -x up: (z, y, -x)
  return R;
}

// The image of a material's base colour (glTF) or diffuse (OBJ's map_Kd) texture as a scene texture, loaded once per
// path: embedded in the file (glb; compressed or raw texels) or a file beside the mesh. -1 when the material has
// none. IoError (one line) when the image named is not there or is not an image.
int materialTexture(const aiScene* ai, unsigned material, const fs::path& file, Scene& scene, std::map<std::string, int>& cache) {
  if (material >= ai->mNumMaterials || !ai->mMaterials || !ai->mMaterials[material]) return -1;
  const aiMaterial* m = ai->mMaterials[material];
  aiString path;
  if (m->GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS && m->GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS) {
    return -1;
  }
  std::string name = path.C_Str();
  if (name.empty()) return -1;
  if (const auto it = cache.find(name); it != cache.end()) return it->second;
  cv::Mat image;
  if (const aiTexture* embedded = ai->GetEmbeddedTexture(name.c_str())) {
    if (embedded->mHeight == 0) {  // a compressed image (PNG, JPEG) of mWidth bytes
      const cv::Mat bytes(1, static_cast<int>(std::min<unsigned>(embedded->mWidth, 1u << 30)), CV_8UC1, embedded->pcData);
      image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    } else if (static_cast<double>(embedded->mWidth) * embedded->mHeight <= double(1 << 28)) {
      const cv::Mat bgra(static_cast<int>(embedded->mHeight), static_cast<int>(embedded->mWidth), CV_8UC4, embedded->pcData);
      cv::cvtColor(bgra, image, cv::COLOR_BGRA2BGR);  // aiTexel is b, g, r, a
    }
    if (image.empty()) throw IoError(file.string() + ": the embedded texture '" + name.substr(0, 80) + "' is not a readable image");
  } else {
    for (char& c : name) {
      if (c == '\\') c = '/';  // written on Windows
    }
    const fs::path image_path = fs::path(name).is_absolute() ? fs::path(name) : file.parent_path() / name;
    std::error_code ec;
    if (!fs::is_regular_file(image_path, ec)) {
      throw IoError(file.string() + ": the texture " + image_path.string().substr(0, 200) + " does not exist");
    }
    image = cv::imread(image_path.string(), cv::IMREAD_COLOR);
    if (image.empty()) throw IoError(file.string() + ": the texture " + image_path.string().substr(0, 200) + " is not a readable image");
  }
  const int k = scene.addTexture(image);
  cache.emplace(path.C_Str(), k);
  return k;
}

void collect(const aiScene* ai, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Matrix3d& up,
             const ClassMap& map, const fs::path& file, Scene& scene, std::size_t& triangles, std::map<std::string, int>& textures) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    if (node->mMeshes[k] >= ai->mNumMeshes) throw IoError(file.string() + ": a node refers to a mesh that does not exist");
    const aiMesh* mesh = ai->mMeshes[node->mMeshes[k]];
    TriMesh t;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      const Eigen::Vector3d q = up * Eigen::Vector3d(p.x, p.y, p.z);
      if (!q.allFinite()) {
        throw IoError(file.string() + ": vertex " + std::to_string(v) + " of mesh '" + mesh->mName.C_Str() +
                          "' is not finite after its node's transform");
      }
      t.vertices.push_back(q);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (unsigned c = 0; c < 3; ++c) {
        if (face.mIndices[c] >= mesh->mNumVertices) {
          throw IoError(file.string() + ": face " + std::to_string(f) + " refers to vertex " +
                            std::to_string(face.mIndices[c]) + " but there are only " + std::to_string(mesh->mNumVertices));
        }
      }
      t.triangles.push_back({static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                             static_cast<int>(face.mIndices[2])});
    }
    if (t.triangles.empty()) continue;
    // Its texture, where it has one and coordinates to sample it at.
    int texture = -1;
    if (mesh->mTextureCoords[0] && mesh->mNumUVComponents[0] >= 2) {
      texture = materialTexture(ai, mesh->mMaterialIndex, file, scene, textures);
      if (texture >= 0) {
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
          const aiVector3D& c = mesh->mTextureCoords[0][v];
          if (!std::isfinite(c.x) || !std::isfinite(c.y)) {
            throw IoError(file.string() + ": texture coordinate " + std::to_string(v) + " of mesh '" + mesh->mName.C_Str() + "' is not finite");
          }
          t.uv.emplace_back(c.x, c.y);
        }
      }
    }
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
        throw IoError(file.string() + ": node '" + node_name + "' (material '" + material +
                          "') matches no class rule and the class map has no default");
      }
      cls = map.default_class;
    }
    std::string kind = node_name.empty() ? std::string("mesh") : node_name;
    for (char& c : kind) {
      if (c == '/' || c == ' ') c = '_';
    }
    scene.add(static_cast<SemanticClass>(cls), kind, t, false, texture);
    triangles += t.triangles.size();
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(ai, node->mChildren[c], T, up, map, file, scene, triangles, textures);
}

// What the importer produced, checked before any post-processing step reads it (those index vertex
// arrays with the faces' indices unchecked): every face index in range, every vertex finite. Returns
// the first problem, or an empty string.
std::string aiSceneProblem(const aiScene* ai) {
  if (ai->mNumMeshes > 0 && !ai->mMeshes) return "no mesh table";
  for (unsigned m = 0; m < ai->mNumMeshes; ++m) {
    const aiMesh* mesh = ai->mMeshes[m];
    if (!mesh) return "mesh " + std::to_string(m) + " is missing";
    const std::string name = "mesh " + std::to_string(m) + " ('" + mesh->mName.C_Str() + "')";
    if (mesh->mNumVertices > 0 && !mesh->mVertices) return name + " has no vertex positions";
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return name + ": vertex " + std::to_string(v) + " has a non-finite coordinate";
      }
    }
    if (mesh->mNumFaces > 0 && !mesh->mFaces) return name + " has no face table";
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices) return name + ": face " + std::to_string(f) + " has no vertices";
      for (unsigned c = 0; c < face.mNumIndices; ++c) {
        if (face.mIndices[c] >= mesh->mNumVertices) {
          return name + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(face.mIndices[c]) +
                 " but there are only " + std::to_string(mesh->mNumVertices);
        }
      }
    }
  }
  return {};
}

// A number from the scene's metadata, whatever numeric type the importer stored it as.
bool metaNumber(const aiMetadata* meta, const char* key, double& out) {
  if (!meta) return false;
  for (unsigned i = 0; i < meta->mNumProperties; ++i) {
    if (std::string(meta->mKeys[i].C_Str()) != key) continue;
    const aiMetadataEntry& e = meta->mValues[i];
    if (!e.mData) return false;
    switch (e.mType) {
      case AI_INT32: out = *static_cast<const std::int32_t*>(e.mData); return true;
      case AI_UINT64: out = static_cast<double>(*static_cast<const std::uint64_t*>(e.mData)); return true;
      case AI_FLOAT: out = *static_cast<const float*>(e.mData); return true;
      case AI_DOUBLE: out = *static_cast<const double*>(e.mData); return true;
      default: return false;
    }
  }
  return false;
}

// The file's up axis (0 x, 1 y, 2 z) and its sign, when it is not given: z for PLY (autoland's own
// format), y for glTF (the specification), otherwise the metadata "UpAxis"/"UpAxisSign" (as assimp's
// FBX importer sets them) and, without them, assimp's own convention, y up.
std::pair<int, int> autoUpAxis(const std::string& ext, const aiScene* ai) {
  if (ext == ".ply") return {2, 1};
  if (ext == ".gltf" || ext == ".glb") return {1, 1};
  double axis = 1, sign = 1;
  if (metaNumber(ai->mMetaData, "UpAxis", axis) && (axis == 0 || axis == 1 || axis == 2)) {
    if (!metaNumber(ai->mMetaData, "UpAxisSign", sign)) sign = 1;
    return {static_cast<int>(axis), sign < 0 ? -1 : 1};
  }
  return {1, 1};
}

// assimp's ReadFile asks the importers of the file's extension whether the file is theirs, and when none says yes
// it offers the file to every importer it has, each of which looks for its own keywords in the content: a
// 24-byte mesh.glb holding the word "GeometryNode" went to the OpenGEX importer, whose parser ran strlen past
// its unterminated copy of the file (ASan; found by fuzz_mesh_import). So a file is read only when an importer
// of its extension recognises it, and assimp never goes fishing; IoError in one line otherwise.
void checkAnImporterOfTheExtensionClaims(const Assimp::Importer& importer, const fs::path& mesh, const std::string& ext) {
  const std::string bare = ext.size() > 1 ? ext.substr(1) : "";
  bool known = false;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* desc = importer.GetImporterInfo(i);
    if (!desc || !desc->mFileExtensions) continue;
    std::istringstream words(desc->mFileExtensions);
    for (std::string w; words >> w;) {
      if (w != bare || bare.empty()) continue;
      known = true;
      if (importer.GetImporter(i)->CanRead(mesh.string(), importer.GetIOHandler(), false)) return;
    }
  }
  if (!known) throw IoError("cannot read mesh " + mesh.string() + ": assimp reads no '" + ext.substr(0, 20) + "' files (name it by its format)");
  throw IoError("cannot read mesh " + mesh.string() + ": not a " + ext + " file (no assimp importer of " + ext + " recognises it)");
}

// A copy of a scene with every vertex rotated (classes, kinds and object order kept).
Scene rotated(const Scene& s, const Eigen::Matrix3d& R) {
  Scene out;
  out.params = s.params;
  for (const SceneObject& o : s.objects()) {
    TriMesh m = s.objectMesh(o);
    for (auto& v : m.vertices) v = R * v;
    out.add(static_cast<SemanticClass>(o.class_id), o.kind, m, o.closed);
  }
  return out;
}

}  // namespace

Scene importMesh(const fs::path& mesh, const fs::path& classes_json, UpAxis up, int* instances_split) {
  if (!fs::exists(mesh)) throw IoError("mesh " + mesh.string() + " does not exist");
  std::string ext = mesh.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // assimp reads any file that starts with "ply" as a PLY, and trusts its header and its lists' counts.
  const bool is_ply = ext == ".ply" || looksLikePly(mesh);
  const PlyHeader ply = is_ply ? checkPlyFile(mesh) : PlyHeader{};
  // assimp's glTF importers read any file that starts with "glTF" as binary glTF, and trust its chunk lengths.
  const bool glb = looksLikeGlb(mesh);
  if (glb) checkGlbHeader(mesh);
  if (ext == ".ply" && ply.semantic) {
    Scene s = readScenePly(mesh, instances_split);  // autoland's own axes: z up
    if (s.triangleCount() == 0) throw IoError(mesh.string() + ": holds no triangles");
    if (up == UpAxis::kY) s = rotated(s, upRotation(1, 1));
    return s;
  }
  if (classes_json.empty()) throw IoError("importing " + mesh.string() + " needs a class map (--classes MAP.json)");
  const ClassMap map = readClassMap(classes_json);
  Assimp::Importer importer;
  checkAnImporterOfTheExtensionClaims(importer, mesh, ext);
  // A glTF importer trusts the JSON too (an image's mimeType).
  if (glb || ext == ".gltf") checkGltfJson(mesh, glb);
  const aiScene* ai = importer.ReadFile(mesh.string(), 0);
  if (!ai || !ai->mRootNode) {
    throw IoError("cannot read mesh " + mesh.string() + ": " + importer.GetErrorString());
  }
  if (const std::string problem = aiSceneProblem(ai); !problem.empty()) {
    throw IoError("cannot read mesh " + mesh.string() + ": " + problem);
  }
  ai = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!ai || !ai->mRootNode) {
    throw IoError("cannot read mesh " + mesh.string() + ": " + importer.GetErrorString());
  }
  std::pair<int, int> axis{2, 1};
  if (up == UpAxis::kY) axis = {1, 1};
  else if (up == UpAxis::kAuto) axis = autoUpAxis(ext, ai);
  Scene scene;
  scene.params.preset = "import";
  std::size_t triangles = 0;
  std::map<std::string, int> textures;
  collect(ai, ai->mRootNode, aiMatrix4x4(), upRotation(axis.first, axis.second), map, mesh, scene, triangles, textures);
  if (triangles == 0) throw IoError(mesh.string() + ": holds no triangles (points or lines only?)");
  return scene;
}

}  // namespace autoland::scenes
