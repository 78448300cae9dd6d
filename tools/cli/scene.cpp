// autoland scene generate | import | import-survey | preview
#include "cli.hpp"

#include <autoland/base/files.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/scenes/survey.hpp>

#include <iostream>
#include <memory>

namespace autoland::cli {

namespace {

struct SceneOptions {
  std::string preset = "city-block";
  std::uint64_t seed = 1;
  std::string out;
  std::vector<std::string> params;  // NAME=VALUE
  double size_m = 0.0, damage_ratio = 0.0;
  std::string mesh, classes, up = "auto", scene_dir, picture;
  double cell_m = 0.0;
  std::vector<double> window;  // X0, Y0, SIZE
  std::string ortho, class_raster;
};

int runGenerate(const SceneOptions& o, const CLI::App& cmd) {
  scenes::SceneParams p = scenes::SceneParams::forPreset(o.preset);
  p.seed = o.seed;
  if (cmd.count("--size")) p.size_m = o.size_m;
  if (cmd.count("--damage-ratio")) p.damage_ratio = o.damage_ratio;
  for (const std::string& kv : o.params) {
    const auto [name, value] = splitPair(kv, "--param", "NAME=VALUE");
    setParamText(p, scenes::SceneParams::table(), name, value, "--param");
  }
  p.validate();
  const scenes::Scene scene = scenes::generateScene(p);
  scenes::writeScene(scene, o.out);
  std::cout << "scene " << o.preset << " (seed " << o.seed << "): " << scene.objects().size() << " objects, "
            << scene.triangleCount() << " triangles -> " << o.out << "\n";
  return 0;
}

int runImport(const SceneOptions& o) {
  const scenes::UpAxis up = o.up == "z" ? scenes::UpAxis::kZ : o.up == "y" ? scenes::UpAxis::kY : scenes::UpAxis::kAuto;
  int split = 0;
  const scenes::Scene scene = scenes::importMesh(o.mesh, o.classes, up, &split);
  scenes::writeScene(scene, o.out);
  std::size_t textured = 0;
  for (const auto& obj : scene.objects()) textured += obj.texture >= 0 ? 1 : 0;
  std::cout << "imported " << o.mesh << ": " << scene.objects().size() << " objects (" << textured << " with their own texture, "
            << scene.textures().size() << " images), " << scene.triangleCount() << " triangles -> " << o.out << "\n";
  if (split > 0) {
    std::cout << "note: " << split << (split == 1 ? " instance holds" : " instances hold")
              << " faces of several classes; each is split into one object per class\n";
  }
  return 0;
}

int runImportSurvey(const SceneOptions& o, const CLI::App& cmd) {
  scenes::SurveyOptions so;
  if (cmd.count("--cell")) so.cell_m = o.cell_m;
  if (!o.window.empty()) so.window = std::array<double, 3>{o.window[0], o.window[1], o.window[2]};
  so.classes_json = o.classes;
  so.ortho = o.ortho;
  so.class_raster = o.class_raster;
  scenes::SurveySummary s;
  const scenes::Scene scene = scenes::importSurvey(o.mesh, so, &s);
  scenes::writeScene(scene, o.out);
  std::cout << "imported " << o.mesh << " (" << s.format << ", " << s.units << "): " << s.points_used << " of " << s.points_read
            << " points on " << s.cells_x << " x " << s.cells_y << " cells of " << s.cell_m << " m (" << s.cells_filled
            << " filled from neighbours), " << scene.objects().size() << " objects, " << scene.triangleCount() << " triangles -> "
            << o.out << "\n  colours: " << s.colours << "\n";
  return 0;
}

int runPreview(const SceneOptions& o) {
  const std::filesystem::path ply = std::filesystem::path(o.scene_dir) / "scene.ply";
  if (!std::filesystem::exists(ply)) throw IoError(ply.string() + ": no such file (is this a scene directory?)");
  const scenes::Scene scene = scenes::readScenePly(ply);
  io::writePng(o.picture, scenes::previewScene(scene));
  std::cout << "preview of " << scene.triangleCount() << " triangles -> " << o.picture << "\n";
  return 0;
}

}  // namespace

void addScene(CLI::App& app, Commands& out) {
  auto o = std::make_shared<SceneOptions>();
  CLI::App* scene = app.add_subcommand("scene", "Make, import and look at scenes");
  scene->require_subcommand(1);
  CLI::App* generate = scene->add_subcommand("generate", "Generate a procedural collapsed-city scene");
  generate->add_option("--seed", o->seed, "Seed: picks the world")->capture_default_str();
  generate->add_option("--preset", o->preset, "city-block, rubble-field, open-area, road-rubble, pancake-street, partial-house, test-flat, test-ramps, test-pole")
      ->check(CLI::IsMember(scenes::SceneParams::presets()))
      ->capture_default_str();
  generate->add_option("--size", o->size_m, "Side of the square scene in metres");
  generate->add_option("--damage-ratio", o->damage_ratio, "Share of collapsed buildings, 0 to 1");
  generate->add_option("--param", o->params, "Any scene parameter as NAME=VALUE (lists comma-separated; listed below)");
  generate->add_option("--out", o->out, "Scene directory")->required();
  generate->footer("Scene parameters (--param NAME=VALUE):\n" +
                   paramHelp(paramDocs(scenes::SceneParams::forPreset("city-block"), scenes::SceneParams::table())));
  out.push_back({generate, "scene generate", [o, generate] { return runGenerate(*o, *generate); }});

  CLI::App* import = scene->add_subcommand("import", "Bring a mesh (OBJ, FBX, glTF, PLY) in as a scene");
  import->add_option("mesh", o->mesh, "Mesh file")->required();
  import->add_option("--classes", o->classes, "Class map JSON: {\"rules\": [{\"pattern\", \"class\"}], \"default\"}");
  import->add_option("--up", o->up,
                     "The mesh's up axis: auto (z for PLY, y for glTF and by assimp's convention otherwise), z or y")
      ->check(CLI::IsMember({"auto", "z", "y"}))
      ->capture_default_str();
  import->add_option("--out", o->out, "Scene directory")->required();
  out.push_back({import, "scene import", [o] { return runImport(*o); }});

  CLI::App* survey = scene->add_subcommand("import-survey",
                                           "Bring a survey in as a 2.5D scene: airborne lidar (LAS 1.0 to 1.4) or an elevation raster (GeoTIFF)");
  survey->add_option("file", o->mesh, "LAS file (uncompressed; point formats 0 to 3, 6 to 8), or a DSM raster GDAL reads")->required();
  survey->add_option("--ortho", o->ortho, "With a raster: an orthophoto in its coordinate system, for the surface's colours");
  survey->add_option("--class-raster", o->class_raster, "With a raster: ASPRS class codes on its grid (default: all ground)");
  survey->add_option("--cell", o->cell_m, "Grid cell in metres, 0.05 to 100 (default: from the point density)");
  survey->add_option("--window", o->window, "X0,Y0,SIZE: a square of the file's coordinates (its units) to import")
      ->expected(3)
      ->delimiter(',');
  survey->add_option("--classes", o->classes, "ASPRS code overrides: {\"codes\": {\"1\": \"Houses\"}, \"default\": \"Terrain\"}");
  survey->add_option("--out", o->out, "Scene directory")->required();
  out.push_back({survey, "scene import-survey", [o, survey] { return runImportSurvey(*o, *survey); }});

  CLI::App* preview = scene->add_subcommand("preview", "Top-down class map and shaded overview as PNG");
  preview->add_option("scene_dir", o->scene_dir, "Scene directory")->required();
  preview->add_option("--out", o->picture, "PNG file")->required();
  out.push_back({preview, "scene preview", [o] { return runPreview(*o); }});
}

}  // namespace autoland::cli
