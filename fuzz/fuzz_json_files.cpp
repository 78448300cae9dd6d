// The small files users and other runs hand the program: scene.json, sites.json (as detect's consumers and as
// `eval regress` read it), golden files, params files, class maps of `scene import`, and hinzmann's model file.
// Input: one byte choosing the reader, then the file (fuzz/corpus/json_files).
#include "support.hpp"

#include <autoland/baselines/baselines.hpp>
#include <autoland/eval/regress.hpp>
#include <autoland/io/params_file.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/scenes/scene.hpp>

using namespace autoland;

namespace {

// One triangle, the mesh a class map is tried on.
const char* kTriangleObj = "o roof\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto dir = fuzz::scratch();
  const int which = data[0] % 7;
  static const char* const kNames[] = {"scene.json", "sites.json", "sites.json", "golden.json",
                                       "params.json", "classes.json", "model.yml"};
  const auto file = dir / kNames[which];
  fuzz::writeBytes(file, data + 1, size - 1);
  fuzz::expectOneLine([&] {
    switch (which) {
      case 0: scenes::readSceneRecipe(file); break;
      case 1: io::readSitesFile(file); break;
      case 2: eval::readSitesJson(file); break;
      case 3: eval::readGolden(file); break;
      case 4: io::readParamsFile(file); break;
      case 5:
        fuzz::writeBytes(dir / "tri.obj", std::string(kTriangleObj));
        scenes::importMesh(dir / "tri.obj", file);
        break;
      default: baselines::TextureClassifier::load(file.string()); break;
    }
  });
  return 0;
}
