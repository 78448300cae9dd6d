// A procedural collapsed-city scene (docs/conventions.md, "Scene on disk", version 1): triangles with a
// class id and an instance id each, grouped into objects. Generation is deterministic: the same
// parameters (seed included) give the same triangles, bit for bit.
// Not thread-safe; a Scene is built by one thread.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/classes.hpp>
#include <autoland/scenes/trimesh.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace autoland::scenes {

inline constexpr int kSceneFormatVersion = 1;

struct SceneParams {
  // city-block, rubble-field, open-area, road-rubble, pancake-street, partial-house (docs/scenes.md), test-flat,
  // test-ramps, test-pole
  std::string preset = "city-block";
  std::uint64_t seed = 1;
  double size_m = 150.0;          // side of the square scene (city-block 150, rubble-field 60)
  double damage_ratio = 0.6;      // share of buildings that are collapsed (city-block)
  double building_density = 1.0;  // buildings per block, relative
  double rubble_density = 1.0;    // rubble chunks, relative
  double vegetation_density = 1.0;  // trees, bushes and grass clumps, relative
  double car_density = 1.0;       // cars per 100 m of road, relative
  double terrain_relief_m = 0.8;  // peak-to-peak of the ground's gentle relief
  double terrain_cell_m = 0.5;    // ground mesh spacing
  // Analytic test worlds.
  double flat_size_m = 10.0;      // test-flat: the roof's side
  double flat_height_m = 6.0;     // test-flat: the roof's height above the ground
  std::vector<double> ramp_angles_deg = {10.0, 14.0, 16.0, 25.0};  // test-ramps
  double pole_radius_m = 0.1;     // test-pole
  double pole_height_m = 8.0;     // test-pole

  // Every generation parameter (not preset and seed) by name, type, unit, range and doc: scene.json's
  // "params", --param NAME=VALUE, --help and validate() come from it.
  static const ParamTable<SceneParams>& table();
  // The preset's own defaults for size and densities, applied before user overrides.
  static SceneParams forPreset(const std::string& preset);
  static std::vector<std::string> presets();
  // Throws std::invalid_argument naming the parameter and value.
  void validate() const;
};

struct SceneObject {
  int instance = 0;
  std::uint8_t class_id = 0;
  std::string kind;  // e.g. "house_flat", "rubble_pile", "car_overturned"
  std::size_t first_triangle = 0;
  std::size_t triangle_count = 0;
  bool closed = false;  // every part of the object is a closed surface
  int texture = -1;     // the index of its image texture in Scene::textures, or -1: the class's procedural look
};

// An image texture of an imported site (a photogrammetry mesh's texture, a survey's colours): 8-bit BGR, sRGB. file:
// where it lies in the scene directory ("textures/0.png"). Sampled at the vertices' texture coordinates (uv()).
// detail: the image is a coarse average (a survey's colour a cell), so the renderer adds the class's procedural grain
// at the scales below a texel; a photograph's texture has none added.
struct SceneTexture {
  std::string file;
  cv::Mat image;
  bool detail = false;
};

class Scene {
 public:
  // Appends an object; returns its instance id (1, 2, ...). Empty meshes are skipped (returns 0).
  int add(SemanticClass cls, const std::string& kind, const TriMesh& mesh, bool closed);
  // The same with an image texture: mesh.uv holds a coordinate per vertex, texture an index of textures()
  // (std::invalid_argument otherwise).
  int add(SemanticClass cls, const std::string& kind, const TriMesh& mesh, bool closed, int texture);
  // Appends a texture (8-bit BGR, 3 channels, at least 1 x 1); returns its index. Its file is "textures/<index>.png".
  int addTexture(cv::Mat bgr, bool detail = false);
  // Gives an object a texture by instance id (scene.json's "texture", read back by loadSceneTextures).
  void setObjectTexture(int instance, int texture);

  const std::vector<Eigen::Vector3f>& vertices() const { return vertices_; }
  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return triangles_; }
  const std::vector<std::uint8_t>& semantic() const { return semantic_; }
  const std::vector<std::int32_t>& instance() const { return instance_; }
  const std::vector<SceneObject>& objects() const { return objects_; }
  // Texture coordinates per vertex (OpenGL's convention, as TriMesh::uv); empty when no object has a texture.
  const std::vector<Eigen::Vector2f>& uv() const { return uv_; }
  const std::vector<SceneTexture>& textures() const { return textures_; }
  std::size_t triangleCount() const { return triangles_.size(); }
  Eigen::AlignedBox3f bounds() const;
  // The bounds of the objects of one class (empty when there is none), e.g. the Terrain a UAV flies over.
  Eigen::AlignedBox3f bounds(SemanticClass cls) const;
  // The triangles of one object as a TriMesh (for checks).
  TriMesh objectMesh(const SceneObject& object) const;

  SceneParams params;
  // Where an imported site came from, as scene.json's "source" (a JSON object: file, format, units, local origin,
  // grid); empty for a generated scene.
  std::string source_json;

 private:
  std::vector<Eigen::Vector3f> vertices_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<std::uint8_t> semantic_;
  std::vector<std::int32_t> instance_;
  std::vector<SceneObject> objects_;
  std::vector<Eigen::Vector2f> uv_;
  std::vector<SceneTexture> textures_;
};

// Builds the scene of a preset. Throws std::invalid_argument on bad parameters.
Scene generateScene(const SceneParams& params);

// scene.json (recipe, bounds, classes, objects), scene.glb (assimp: a node per object named
// "<Class>/<kind>_<instance>", a material per class) and scene.ply (binary, per-face "semantic" and
// "instance"), each written to a temporary name and renamed, into a directory that is created.
// A failure leaves no partly written file. Throws IoError.
void writeScene(const Scene& scene, const std::filesystem::path& dir);

// scene.json read back (format "autoland-scene", version checked): the recipe (preset, seed, params) and
// the objects' instance, class and kind. IoError naming the file on a foreign, newer or malformed file.
struct SceneRecipe {
  struct Object {
    int instance = 0;
    std::uint8_t class_id = 0;
    std::string kind;
    int texture = -1;  // an index of textures, or -1
  };
  struct Texture {
    std::string file;  // relative to the scene directory
    bool detail = false;
  };
  int version = 0;
  std::vector<Texture> textures;
  SceneParams params;  // preset "import" for an imported mesh
  std::vector<Object> objects;
};
SceneRecipe readSceneRecipe(const std::filesystem::path& scene_json);

// The textures a recipe names, read from the scene directory into the scene (its objects' "texture", the images).
// The scene's texture coordinates come from its scene.ply. IoError naming the file when an image is missing or not
// readable, or an object names a texture the recipe does not list.
void loadSceneTextures(Scene& scene, const SceneRecipe& recipe, const std::filesystem::path& scene_dir);

// Triangles with classes and instances from a scene.ply written by writeScene, or any PLY with a per-face
// "semantic" (uchar) and optionally "instance" (int) property (CGAL's PLY reader), with texture coordinates where
// its vertices have "texture_u" and "texture_v" (float, MeshLab's names). An object has one class: the
// faces of an instance that hold several classes become one object per class, and instances_split (when given)
// counts the instances split so.
Scene readScenePly(const std::filesystem::path& ply, int* instances_split = nullptr);

// Which axis of a mesh file points up. autoland is z up; assimp's (and glTF's) convention is y up, and a
// y-up file is turned to z up on import: autoland (x, y, z) = file (x, -z, y), a rotation (winding kept).
// kAuto: z for PLY (autoland's own format), y for glTF/glb (the specification), otherwise the
// "UpAxis"/"UpAxisSign" of the file's metadata (as assimp's FBX importer reports them) or, without
// them, y (assimp's convention). The CLI's --up auto|z|y.
enum class UpAxis { kAuto, kZ, kY };

// A user's mesh (OBJ, FBX, glTF, PLY, ... through assimp) as a scene, z up (see UpAxis). Each mesh's
// class comes from the first rule of classes_json whose regular expression matches its node, mesh or
// material name: {"rules": [{"pattern": "roof|wall", "class": "Houses"}, ...], "default": "Terrain"};
// "default" is optional. A mesh with texture coordinates whose material has a base colour or diffuse image (glTF's
// baseColorTexture, OBJ's map_Kd; embedded in a glb or a file beside the mesh) keeps it as a scene texture, which
// the renderer samples; a texture that is missing or unreadable is an IoError naming it. A PLY with a per-face "semantic" property (readScenePly) keeps every face's class
// (instances_split as readScenePly's) and needs no map; it is taken as z up unless up is kY. Throws IoError (one
// line naming the file) when
// the file cannot be read, a face refers to a vertex that is not there, a vertex is not finite, it
// holds no triangles, or a mesh matches no rule and there is no default.
Scene importMesh(const std::filesystem::path& mesh, const std::filesystem::path& classes_json,
                 UpAxis up = UpAxis::kAuto, int* instances_split = nullptr);

// Two pictures: a top-down class-coloured map and a shaded oblique overview, side by side (BGR).
cv::Mat previewScene(const Scene& scene, int tile_px = 800);

}  // namespace autoland::scenes
