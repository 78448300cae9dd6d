// Meshes as the program imports them: `autoland scene import` (assimp: PLY, glTF, glb, OBJ, STL) and a scene's
// scene.ply as eval, mission and `scene preview` read it (CGAL). Input: one byte choosing the format, then
// the file (fuzz/corpus/mesh_import).
#include "support.hpp"

#include <autoland/scenes/scene.hpp>

using namespace autoland;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto dir = fuzz::scratch();
  static const char* const kNames[] = {"mesh.ply", "mesh.glb", "mesh.gltf", "mesh.obj", "mesh.stl", "scene.ply"};
  const int which = data[0] % 6;
  const auto file = dir / kNames[which];
  fuzz::writeBytes(file, data + 1, size - 1);
  fuzz::writeBytes(dir / "classes.json", std::string(R"({"rules": [{"pattern": "roof", "class": "Houses"}], "default": "Terrain"})"));
  fuzz::expectOneLine([&] {
    if (which == 5) {
      scenes::readScenePly(file);
    } else {
      scenes::importMesh(file, dir / "classes.json");
    }
  });
  return 0;
}
