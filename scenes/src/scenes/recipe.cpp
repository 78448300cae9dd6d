// scene.json read back: the reader beside writeScene()'s writer (scene_io.cpp).
#include <autoland/json/json_file.hpp>
#include <autoland/scenes/scene.hpp>

#include <algorithm>

namespace autoland::scenes {

SceneRecipe readSceneRecipe(const std::filesystem::path& scene_json) {
  const std::string where = scene_json.string();
  const nlohmann::json j = readJsonFile(scene_json);
  SceneRecipe r;
  r.version = checkFormat(j, where, "autoland-scene", kSceneFormatVersion);
  const std::string preset = jsonString(j, "preset", where);
  const auto known = SceneParams::presets();
  if (std::find(known.begin(), known.end(), preset) != known.end()) r.params = SceneParams::forPreset(preset);
  r.params.preset = preset;
  const nlohmann::json& seed = jsonKey(j, "seed", where);
  if (!seed.is_number_unsigned()) throw IoError(where + ": seed must be a whole number >= 0");
  r.params.seed = seed.get<std::uint64_t>();
  if (j.contains("params")) paramsFromJson(r.params, SceneParams::table(), j.at("params"), where + " params");
  if (j.contains("objects")) {
    const nlohmann::json& objects = j.at("objects");
    if (!objects.is_array()) throw IoError(where + ": objects must be a list");
    for (const auto& o : objects) {
      SceneRecipe::Object obj;
      obj.instance = jsonInt(o, "instance", where + " objects");
      const int cls = jsonInt(o, "class_id", where + " objects");
      if (cls < 0 || cls > 255) throw IoError(where + ": an object's class_id is not a class");
      obj.class_id = static_cast<std::uint8_t>(cls);
      obj.kind = jsonString(o, "kind", where + " objects");
      r.objects.push_back(std::move(obj));
    }
  }
  return r;
}

}  // namespace autoland::scenes
