// scene.json read back: the reader beside writeScene()'s writer (scene_io.cpp).
#include <autoland/json/json_file.hpp>
#include <autoland/scenes/scene.hpp>

#include <opencv2/imgcodecs.hpp>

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
      if (o.contains("texture")) obj.texture = jsonInt(o, "texture", where + " objects");
      r.objects.push_back(std::move(obj));
    }
  }
  if (j.contains("textures")) {
    const nlohmann::json& textures = j.at("textures");
    if (!textures.is_array()) throw IoError(where + ": textures must be a list");
    for (const auto& t : textures) {
      const std::filesystem::path file = jsonString(t, "file", where + " textures");
      // Inside the scene directory: relative, without a step up.
      bool inside = !file.empty() && file.is_relative();
      for (const auto& part : file) inside = inside && part != "..";
      if (!inside) throw IoError(where + ": a texture's file must be a path inside the scene directory (" + file.string().substr(0, 80) + ")");
      SceneRecipe::Texture tex;
      tex.file = file.generic_string();
      if (t.contains("detail")) {
        if (!t.at("detail").is_boolean()) throw IoError(where + ": a texture's detail must be true or false");
        tex.detail = t.at("detail").get<bool>();
      }
      r.textures.push_back(std::move(tex));
    }
  }
  for (const SceneRecipe::Object& o : r.objects) {
    if (o.texture < -1 || o.texture >= static_cast<int>(r.textures.size())) {
      throw IoError(where + ": object " + std::to_string(o.instance) + " names texture " + std::to_string(o.texture) + " (there are " +
                    std::to_string(r.textures.size()) + ")");
    }
  }
  return r;
}

void loadSceneTextures(Scene& scene, const SceneRecipe& recipe, const std::filesystem::path& scene_dir) {
  std::vector<int> index;
  for (const SceneRecipe::Texture& t : recipe.textures) {
    const std::filesystem::path path = scene_dir / t.file;
    cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
    if (image.empty()) throw IoError("cannot read the texture " + path.string() + " (missing, or not an image)");
    index.push_back(scene.addTexture(std::move(image), t.detail));
  }
  for (const SceneRecipe::Object& o : recipe.objects) {
    if (o.texture < 0) continue;
    if (o.instance < 1 || static_cast<std::size_t>(o.instance) > scene.objects().size()) {
      throw IoError((scene_dir / "scene.json").string() + ": textured object " + std::to_string(o.instance) + " is not in scene.ply");
    }
    if (scene.uv().empty()) throw IoError((scene_dir / "scene.ply").string() + ": textured objects, but no texture_u and texture_v");
    scene.setObjectTexture(o.instance, index[static_cast<std::size_t>(o.texture)]);
  }
}

}  // namespace autoland::scenes
