// scene.json, scene.glb (assimp) and scene.ply (CGAL) for a Scene, and reading scene.ply back.
#include <autoland/config.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/scenes/scene.hpp>
#include "ply_header.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <assimp/Exporter.hpp>
#include <assimp/scene.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>

namespace autoland::scenes {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

using PlyKernel = CGAL::Simple_cartesian<float>;
using PlyMesh = CGAL::Surface_mesh<PlyKernel::Point_3>;

const char* className(std::uint8_t id) {
  for (const ClassInfo& c : kClasses) {
    if (c.id == id) return c.name;
  }
  return "Void";
}

std::string sceneToJson(const Scene& scene) {
  const SceneParams& p = scene.params;
  ojson j;
  j["format"] = "autoland-scene";
  j["version"] = kSceneFormatVersion;
  j["generator"] = std::string("autoland ") + AUTOLAND_VERSION_STRING;
  j["seed"] = p.seed;
  j["preset"] = p.preset;
  j["params"] = paramsToJson(p, SceneParams::table());
  const Eigen::AlignedBox3f b = scene.bounds();
  j["bounds"] = {{"min", {b.min().x(), b.min().y(), b.min().z()}}, {"max", {b.max().x(), b.max().y(), b.max().z()}}};
  ojson classes = ojson::array();
  for (const ClassInfo& c : kClasses) {
    classes.push_back({{"id", c.id}, {"name", c.name}, {"color", {c.color[0], c.color[1], c.color[2]}}});
  }
  j["classes"] = classes;
  j["triangles"] = scene.triangleCount();
  j["vertices"] = scene.vertices().size();
  ojson objects = ojson::array();
  for (const SceneObject& o : scene.objects()) {
    objects.push_back({{"instance", o.instance}, {"class", className(o.class_id)}, {"class_id", o.class_id},
                       {"kind", o.kind}, {"triangles", o.triangle_count}, {"closed", o.closed}});
    if (o.texture >= 0) objects.back()["texture"] = o.texture;
  }
  j["objects"] = objects;
  if (!scene.textures().empty()) {
    ojson textures = ojson::array();
    for (const SceneTexture& t : scene.textures()) {
      textures.push_back({{"file", t.file}, {"width", t.image.cols}, {"height", t.image.rows}, {"detail", t.detail}});
    }
    j["textures"] = textures;
  }
  if (!scene.source_json.empty()) j["source"] = ojson::parse(scene.source_json);
  return j.dump(1) + "\n";
}

std::string nodeName(const SceneObject& o) {
  return std::string(className(o.class_id)) + "/" + o.kind + "_" + std::to_string(o.instance);
}

std::vector<unsigned char> sceneGlb(const Scene& scene) {
  auto ai = std::make_unique<aiScene>();
  ai->mRootNode = new aiNode("autoland_scene");
  ai->mNumMaterials = static_cast<unsigned>(kClasses.size());
  ai->mMaterials = new aiMaterial*[ai->mNumMaterials];
  for (std::size_t i = 0; i < kClasses.size(); ++i) {
    auto* m = new aiMaterial();
    const aiString name(kClasses[i].name);
    m->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor4D colour(kClasses[i].color[0] / 255.0f, kClasses[i].color[1] / 255.0f, kClasses[i].color[2] / 255.0f, 1.0f);
    m->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
    m->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
    ai->mMaterials[i] = m;
  }
  const auto& objects = scene.objects();
  ai->mNumMeshes = static_cast<unsigned>(objects.size());
  ai->mMeshes = new aiMesh*[ai->mNumMeshes];
  ai->mRootNode->mNumChildren = ai->mNumMeshes;
  ai->mRootNode->mChildren = new aiNode*[ai->mNumMeshes];
  const auto& verts = scene.vertices();
  const auto& tris = scene.triangles();
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const SceneObject& o = objects[k];
    auto* mesh = new aiMesh();
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mMaterialIndex = o.class_id < kClasses.size() ? o.class_id : 0;
    mesh->mName = aiString(nodeName(o));
    std::map<std::uint32_t, unsigned> local;
    std::vector<aiVector3D> vs;
    mesh->mNumFaces = static_cast<unsigned>(o.triangle_count);
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (std::size_t t = 0; t < o.triangle_count; ++t) {
      aiFace& f = mesh->mFaces[t];
      f.mNumIndices = 3;
      f.mIndices = new unsigned[3];
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = tris[o.first_triangle + t][c];
        auto it = local.find(v);
        if (it == local.end()) {
          it = local.emplace(v, static_cast<unsigned>(vs.size())).first;
          // glTF 2.0 is +Y up: glTF (x, y, z) = autoland (x, z, -y), a rotation (winding is kept).
          vs.emplace_back(verts[v].x(), verts[v].z(), -verts[v].y());
        }
        f.mIndices[c] = it->second;
      }
    }
    mesh->mNumVertices = static_cast<unsigned>(vs.size());
    mesh->mVertices = new aiVector3D[vs.size()];
    std::copy(vs.begin(), vs.end(), mesh->mVertices);
    ai->mMeshes[k] = mesh;
    auto* node = new aiNode(nodeName(o));
    node->mParent = ai->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(k)};
    ai->mRootNode->mChildren[k] = node;
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(ai.get(), "glb2");
  if (!blob) throw IoError(std::string("cannot encode scene.glb: ") + exporter.GetErrorString());
  const auto* data = static_cast<const unsigned char*>(blob->data);
  return std::vector<unsigned char>(data, data + blob->size);
}

std::string scenePly(const Scene& scene) {
  PlyMesh m;
  auto semantic = m.add_property_map<PlyMesh::Face_index, std::uint8_t>("f:semantic", 0).first;
  auto instance = m.add_property_map<PlyMesh::Face_index, std::int32_t>("f:instance", 0).first;
  // Texture coordinates as MeshLab names them, where the scene has them.
  const auto& uv = scene.uv();
  PlyMesh::Property_map<PlyMesh::Vertex_index, float> tex_u, tex_v;
  if (!uv.empty()) {
    tex_u = m.add_property_map<PlyMesh::Vertex_index, float>("v:texture_u", 0.0f).first;
    tex_v = m.add_property_map<PlyMesh::Vertex_index, float>("v:texture_v", 0.0f).first;
  }
  const auto addVertex = [&](std::size_t i) {
    const auto& v = scene.vertices()[i];
    const PlyMesh::Vertex_index k = m.add_vertex(PlyKernel::Point_3(v.x(), v.y(), v.z()));
    if (!uv.empty()) {
      tex_u[k] = uv[i].x();
      tex_v[k] = uv[i].y();
    }
    return k;
  };
  std::vector<PlyMesh::Vertex_index> vi;
  vi.reserve(scene.vertices().size());
  for (std::size_t i = 0; i < scene.vertices().size(); ++i) vi.push_back(addVertex(i));
  const auto& tris = scene.triangles();
  for (std::size_t i = 0; i < tris.size(); ++i) {
    PlyMesh::Face_index f = m.add_face(vi[tris[i][0]], vi[tris[i][1]], vi[tris[i][2]]);
    if (f == PlyMesh::null_face()) {
      // Not representable around a shared vertex (e.g. two fans meeting at a point): give it its own.
      std::array<PlyMesh::Vertex_index, 3> own;
      for (int c = 0; c < 3; ++c) own[c] = addVertex(tris[i][c]);
      f = m.add_face(own[0], own[1], own[2]);
    }
    if (f == PlyMesh::null_face()) throw IoError("cannot encode scene.ply: triangle " + std::to_string(i) + " is degenerate");
    semantic[f] = scene.semantic()[i];
    instance[f] = scene.instance()[i];
  }
  std::ostringstream os(std::ios::binary);
  CGAL::IO::set_mode(os, CGAL::IO::BINARY);
  std::string comments = "autoland scene: per-face semantic (class id) and instance";
  for (const SceneTexture& t : scene.textures()) comments += "\nTextureFile " + t.file;  // MeshLab's comment
  if (!CGAL::IO::write_PLY(os, m, comments)) {
    throw IoError("cannot encode scene.ply");
  }
  return os.str();
}

}  // namespace

void writeScene(const Scene& scene, const fs::path& dir) {
  // Encode everything first, so that a failure to write leaves nothing of this call behind.
  const std::string json = sceneToJson(scene);
  const std::vector<unsigned char> glb = sceneGlb(scene);
  const std::string ply = scenePly(scene);
  std::vector<std::pair<fs::path, std::vector<unsigned char>>> images;
  for (const SceneTexture& t : scene.textures()) {
    images.emplace_back(dir / t.file, std::vector<unsigned char>());
    if (!cv::imencode(".png", t.image, images.back().second)) throw IoError("cannot encode the texture " + t.file);
  }
  ensureWritableDirectory(dir);
  std::vector<fs::path> written;
  try {
    for (const auto& [path, bytes] : images) {
      ensureWritableDirectory(path.parent_path());
      writeFileAtomic(path, bytes.data(), bytes.size());
      written.push_back(path);
    }
    writeFileAtomic(dir / "scene.ply", ply);
    written.push_back(dir / "scene.ply");
    writeFileAtomic(dir / "scene.glb", glb.data(), glb.size());
    written.push_back(dir / "scene.glb");
    writeFileAtomic(dir / "scene.json", json);  // last: a scene counts once its recipe is there
  } catch (...) {
    std::error_code ec;
    for (const auto& p : written) fs::remove(p, ec);
    throw;
  }
}

namespace {

// CGAL's Surface_mesh PLY reader indexes its vertex table with the file's face indices unchecked (an
// index past the vertex list is a wild read; checkPlyFile has checked them). The file is first read as a
// polygon soup, which only stores the indices, and checked here: every face has 3 or more vertices and
// every vertex is finite. Returns the first problem, or an empty string.
std::string plySoupProblem(const std::string& bytes) {
  std::istringstream in(bytes, std::ios::binary);
  std::vector<PlyKernel::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_PLY(in, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) return "not a readable PLY mesh";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      return "vertex " + std::to_string(i) + " has a non-finite coordinate";
    }
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() < 3) {
      return "face " + std::to_string(f) + " has " + std::to_string(polygons[f].size()) + " vertices (at least 3 needed)";
    }
  }
  return {};
}

}  // namespace

Scene readScenePly(const fs::path& ply, int* instances_split) {
  checkScenePlyLayout(checkPlyFile(ply), ply);  // CGAL's reader trusts the header and the face indices
  std::string bytes;
  {
    std::ifstream in(ply, std::ios::binary);
    if (!in) throw IoError("cannot read " + ply.string());
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw IoError("cannot read " + ply.string());
  }
  if (const std::string problem = plySoupProblem(bytes); !problem.empty()) {
    throw IoError(ply.string() + ": " + problem);
  }
  std::istringstream in(bytes, std::ios::binary);
  PlyMesh m;
  std::string comments;
  bool ok = false;
  try {
    ok = CGAL::IO::read_PLY(in, m, comments, false);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw IoError(ply.string() + ": not a readable PLY mesh (or faces a half-edge mesh cannot hold)");
  auto [semantic, has_sem] = m.property_map<PlyMesh::Face_index, std::uint8_t>("f:semantic");
  auto [instance, has_inst] = m.property_map<PlyMesh::Face_index, std::int32_t>("f:instance");
  if (!has_sem) throw IoError(ply.string() + ": no per-face 'semantic' property (uchar)");
  auto [tex_u, has_u] = m.property_map<PlyMesh::Vertex_index, float>("v:texture_u");
  auto [tex_v, has_v] = m.property_map<PlyMesh::Vertex_index, float>("v:texture_v");
  const bool has_uv = has_u && has_v;
  // Group faces by instance and class, in the order they first appear: an object has one class, so an instance
  // whose faces hold several (a mesh another program classified per face) becomes one object per class.
  std::map<std::pair<std::int32_t, std::uint8_t>, std::size_t> order;
  std::map<std::int32_t, int> classes_of_instance;
  std::vector<std::pair<std::uint8_t, TriMesh>> groups;
  std::vector<std::map<PlyMesh::Vertex_index, int>> local;
  for (PlyMesh::Face_index f : m.faces()) {
    const std::int32_t inst = has_inst ? instance[f] : 0;
    auto it = order.find({inst, semantic[f]});
    if (it == order.end()) {
      it = order.emplace(std::make_pair(inst, semantic[f]), groups.size()).first;
      groups.emplace_back(semantic[f], TriMesh());
      local.emplace_back();
      ++classes_of_instance[inst];
    }
    TriMesh& t = groups[it->second].second;
    auto& lv = local[it->second];
    std::vector<int> poly;
    for (PlyMesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      auto vit = lv.find(v);
      if (vit == lv.end()) {
        const auto& p = m.point(v);
        vit = lv.emplace(v, static_cast<int>(t.vertices.size())).first;
        t.vertices.emplace_back(p.x(), p.y(), p.z());
        if (has_uv) {
          if (!std::isfinite(tex_u[v]) || !std::isfinite(tex_v[v])) throw IoError(ply.string() + ": a texture coordinate is not finite");
          t.uv.emplace_back(tex_u[v], tex_v[v]);
        }
      }
      poly.push_back(vit->second);
    }
    if (poly.size() < 3) throw IoError(ply.string() + ": a face has fewer than 3 vertices");
    // A polygon becomes a fan of triangles (scene.ply holds triangles only).
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) t.triangles.push_back({poly[0], poly[k], poly[k + 1]});
  }
  if (instances_split) {
    *instances_split = 0;
    for (const auto& [inst, n] : classes_of_instance) *instances_split += n > 1 ? 1 : 0;
  }
  Scene scene;
  scene.params.preset = "import";
  for (const auto& [cls, mesh] : groups) scene.add(static_cast<SemanticClass>(cls), "mesh", mesh, false);
  return scene;  // the objects' textures: loadSceneTextures
}

}  // namespace autoland::scenes
