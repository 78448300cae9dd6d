// autoland: one program, one subcommand per job (docs/conventions.md, "Command line"). Each subcommand
// parses its flags and calls the libraries; no algorithm lives here.
#include <autoland/config.hpp>
#include <autoland/core/check.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/io/analytic_dataset.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/detect_job.hpp>
#include <autoland/io/files.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <autoland/baselines/baselines.hpp>
#if AUTOLAND_BUILD_SCENES
#include <autoland/datasets/baseline_jobs.hpp>
#include <autoland/datasets/plan_job.hpp>
#include <autoland/datasets/render_job.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/eval/regress.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/scenes/scene.hpp>
#endif

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

// The progress line of a long job, shown only when stderr is a terminal: redrawn in place, and ended
// before anything else goes to stderr, an error included.
bool progress_open = false;
__attribute__((format(printf, 1, 2))) void showProgress(const char* format, ...) {
  static const bool tty = stderrIsTerminal();
  if (!tty) return;
  std::fputc('\r', stderr);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  progress_open = true;
}
void endProgress() {
  if (progress_open) std::fputc('\n', stderr);
  progress_open = false;
}

// One line on stderr, whatever the message holds.
int fail(const std::string& command, const std::string& message) {
  endProgress();
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << "autoland " << command << ": error: " << line << "\n";
  return 1;
}

struct DetectOptions {
  std::string method = "mittal";
  std::string dataset;
  std::string preset;
  std::vector<double> weights;
  double threshold = 0.0;
  bool threshold_given = false;
  double uav_radius_m = 0.26;
  bool uav_radius_given = false;
  std::string out;
  bool save_costmaps = false;
  std::string situation = "planned";
  std::vector<double> remote_station;
  std::vector<std::string> scenes;
  int max_frames = 0;
  std::string model;
  std::string params_json;
};

int runDetect(const DetectOptions& o) {
  autoland::io::DetectJob job;
  job.method = o.method;
  job.dataset = o.dataset;
  job.out = o.out;
  job.save_costmaps = o.save_costmaps;
  job.scenes = o.scenes;
  job.max_frames = o.max_frames;
  job.config.preset = o.preset;
  if (!o.model.empty()) job.config.files["model"] = o.model;
#if AUTOLAND_BUILD_SCENES
  if (!o.params_json.empty()) job.config.overrides = autoland::datasets::readParamsJson(o.params_json);
#endif
  if (o.situation == "low-battery" && o.preset.empty() && o.method == "mittal") job.config.preset = "emergency";
  if (o.situation == "lost-link" && o.remote_station.empty()) {
    throw std::invalid_argument("--situation lost-link needs --remote-station X,Y,Z");
  }
  if (!o.weights.empty()) {
    for (int i = 0; i < 4; ++i) job.config.overrides["c" + std::to_string(i + 1)] = o.weights[i];
  }
  if (o.threshold_given) job.config.overrides["threshold"] = o.threshold;
  if (o.uav_radius_given) job.config.overrides["uav_radius_m"] = o.uav_radius_m;
  if (!o.remote_station.empty()) {
    job.remote_station_W = Eigen::Vector3d(o.remote_station[0], o.remote_station[1], o.remote_station[2]);
  }
  auto progress = [](const std::string& scene, int i, int n) { showProgress("[detect] %s: frame %d/%d", scene.c_str(), i + 1, n); };
  const auto summaries = autoland::io::runDetectJob(job, progress);
  endProgress();
  for (const auto& s : summaries) {
    std::cout << "scene " << s.scene_id << ": " << s.frames << " frames, " << s.candidates << " candidates, "
              << s.sites << " sites, " << s.clusters << " clusters\n"
              << "  sites:    " << s.sites_json.string() << "\n";
    if (!s.pictures_dir.empty()) std::cout << "  pictures: " << s.pictures_dir.string() << "\n";
  }
  return 0;
}

#if AUTOLAND_BUILD_SCENES
struct SceneOptions {
  std::string preset = "city-block";
  std::uint64_t seed = 1;
  std::string out;
  std::vector<std::string> params;  // key=value
  double size_m = 0.0;
  bool size_given = false;
  double damage_ratio = 0.0;
  bool damage_given = false;
  std::string mesh;
  std::string classes;
  std::string scene_dir;
  std::string picture;
};

// "NAME=VALUE" of a repeatable flag; form names the expected shape in the error ("KEY=VALUE").
std::pair<std::string, std::string> splitPair(const std::string& s, const char* flag, const char* form) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) {
    throw std::invalid_argument(std::string(flag) + " wants " + form + ", got '" + s + "'");
  }
  return {s.substr(0, eq), s.substr(eq + 1)};
}

int runSceneGenerate(const SceneOptions& o) {
  autoland::scenes::SceneParams p = autoland::scenes::SceneParams::forPreset(o.preset);
  p.seed = o.seed;
  if (o.size_given) p.size_m = o.size_m;
  if (o.damage_given) p.damage_ratio = o.damage_ratio;
  for (const std::string& kv : o.params) {
    const auto [key, value] = splitPair(kv, "--param", "KEY=VALUE");
    if (key == "ramp_angles_deg") {
      p.ramp_angles_deg.clear();
      std::size_t start = 0;
      while (start <= value.size()) {
        const std::size_t comma = value.find(',', start);
        p.ramp_angles_deg.push_back(std::stod(value.substr(start, comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      continue;
    }
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty()) throw std::invalid_argument("--param " + key + ": '" + value + "' is not a number");
    p.set(key, v);
  }
  p.validate();
  const autoland::scenes::Scene scene = autoland::scenes::generateScene(p);
  autoland::scenes::writeScene(scene, o.out);
  std::cout << "scene " << o.preset << " (seed " << o.seed << "): " << scene.objects().size() << " objects, "
            << scene.triangleCount() << " triangles -> " << o.out << "\n";
  return 0;
}

int runSceneImport(const SceneOptions& o) {
  const autoland::scenes::Scene scene = autoland::scenes::importMesh(o.mesh, o.classes);
  autoland::scenes::writeScene(scene, o.out);
  std::cout << "imported " << o.mesh << ": " << scene.objects().size() << " objects, " << scene.triangleCount()
            << " triangles -> " << o.out << "\n";
  return 0;
}

int runScenePreview(const SceneOptions& o) {
  const std::filesystem::path ply = std::filesystem::path(o.scene_dir) / "scene.ply";
  if (!std::filesystem::exists(ply)) throw autoland::io::IoError(ply.string() + ": no such file (is this a scene directory?)");
  const autoland::scenes::Scene scene = autoland::scenes::readScenePly(ply);
  autoland::io::writePng(o.picture, autoland::scenes::previewScene(scene));
  std::cout << "preview of " << scene.triangleCount() << " triangles -> " << o.picture << "\n";
  return 0;
}

struct RenderOptions {
  autoland::datasets::RenderJob job;
  std::string scene_dir, out, shard = "1/1";
  std::vector<double> intrinsics;
};

int runRender(RenderOptions& o) {
  if (!o.intrinsics.empty()) {
    autoland::PinholeCamera& c = o.job.camera;
    c.width = static_cast<int>(o.intrinsics[0]);
    c.height = static_cast<int>(o.intrinsics[1]);
    c.fx = o.intrinsics[2];
    c.fy = o.intrinsics[3];
    c.cx = o.intrinsics[4];
    c.cy = o.intrinsics[5];
    if (c.width != o.intrinsics[0] || c.height != o.intrinsics[1] || c.width > 8192 || c.height > 8192) {
      throw std::invalid_argument("--intrinsics: width and height must be whole numbers up to 8192");
    }
    c.validate();
  }
  o.job.scene_dir = o.scene_dir;
  o.job.out = o.out;
  o.job.shard = autoland::datasets::ShardSpec::parse(o.shard);
  auto progress = [](std::size_t done, std::size_t total, double seconds) {
    if (total == 0) return;
    const double rate = seconds > 0 ? done / seconds : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done) / total);
    const double eta = rate > 0 ? (total - done) / rate : 0.0;
    showProgress("[render] [%s%s] %zu/%zu views, %.1f views/s, ETA %02d:%02d", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total, rate, static_cast<int>(eta) / 60,
                 static_cast<int>(eta) % 60);
  };
  const auto s = autoland::datasets::runRenderJob(o.job, progress);
  endProgress();
  std::cout << "render " << s.scene_id << " (" << o.job.backend << ", shard " << o.shard << "): " << s.rendered
            << " views rendered, " << s.skipped << " already complete, " << s.planned << " in this shard, "
            << s.views_dropped << " dropped for clearance, " << s.positions_moved << " positions moved, "
            << (s.seconds > 0 ? s.rendered / s.seconds : 0.0) << " views/s -> " << o.out << "\n";
  return 0;
}

struct EvalOptions {
  autoland::eval::EvalJob job;
  std::string methods = "mittal,park,forster,hinzmann";
  std::vector<std::string> presets;  // method=preset
  std::string model;
  std::vector<std::string> params;   // method=PARAMS.json
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s + ",") {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  return out;
}

int runEval(EvalOptions& o) {
  auto& job = o.job;
  job.methods = splitList(o.methods);
  for (const auto& m : job.methods) {
    if (!autoland::detectorRegistry().contains(m)) {
      std::string known;
      for (const auto& n : autoland::detectorRegistry().names()) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown method '" + m + "' (known: " + known + ")");
    }
  }
  const auto listed = [&](const std::string& m) {
    if (std::find(job.methods.begin(), job.methods.end(), m) == job.methods.end()) {
      throw std::invalid_argument("'" + m + "' is configured but not in --methods");
    }
  };
  for (const auto& p : o.presets) {
    const auto [m, v] = splitPair(p, "--preset", "METHOD=PRESET");
    listed(m);
    job.configs[m].preset = v;
  }
  for (const auto& p : o.params) {
    const auto [m, v] = splitPair(p, "--params", "METHOD=PARAMS.json");
    listed(m);
    job.configs[m].overrides = autoland::datasets::readParamsJson(v);
  }
  if (!o.model.empty()) job.configs["hinzmann"].files["model"] = o.model;
  std::string last;
  auto progress = [&](const std::string& stage, int i, int n) {
    if (stage != last) endProgress();  // each stage keeps its own line
    last = stage;
    showProgress("[eval] %s %d/%d", stage.c_str(), i + 1, n);
  };
  const auto r = autoland::eval::runEval(job, progress);
  endProgress();
  for (const auto& s : r.summaries) {
    std::printf("%-9s %4d frames  top-1 safe %.3f [%.3f, %.3f]  top-5 %.3f  top-1 cluster %.3f  AP %.3f  %.2f ms/frame\n",
                s.method.c_str(), s.frames, s.top1.value, s.top1.lo, s.top1.hi, s.top5.value, s.seq_top1.value, s.ap.value,
                s.ms_median);
  }
  std::cout << "report: " << r.report.string() << "\n";
  return 0;
}

int runRegress(const std::string& golden_path, const std::vector<std::string>& sites, bool update,
               const CLI::App& cmd, autoland::eval::RegressTolerance tol) {
  std::vector<autoland::eval::SiteSet> current;
  for (const auto& s : sites) current.push_back(autoland::eval::readSitesJson(s));
  if (update) {
    autoland::eval::compareSites(current, current, tol);  // refuses two sets of one method and scene
    autoland::eval::Golden g;
    if (std::filesystem::exists(golden_path)) g.tolerance = autoland::eval::readGolden(golden_path).tolerance;
    if (cmd.count("--position-tol")) g.tolerance.position_m = tol.position_m;
    if (cmd.count("--score-tol")) g.tolerance.score = tol.score;
    g.sets = current;
    autoland::eval::writeGolden(g, golden_path);
    std::size_t n = 0;
    for (const auto& s : current) n += s.sites.size();
    std::cout << "golden " << golden_path << " rewritten: " << current.size() << " set(s), " << n << " sites\n";
    return 0;
  }
  const autoland::eval::Golden g = autoland::eval::readGolden(golden_path);
  autoland::eval::RegressTolerance use = g.tolerance;
  if (cmd.count("--position-tol")) use.position_m = tol.position_m;
  if (cmd.count("--score-tol")) use.score = tol.score;
  const auto rep = autoland::eval::compareSites(g.sets, current, use);
  for (const auto& l : rep.lines) std::cout << l << "\n";
  if (!rep.pass()) {
    return fail("eval regress", std::to_string(rep.differences) + " difference(s) against " + golden_path +
                                    " (listed on stdout; --update rewrites the golden file on purpose)");
  }
  std::cout << "sites match " << golden_path << " (position " << use.position_m << " m, score " << use.score << ")\n";
  return 0;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  autoland::baselines::registerBaselines(autoland::detectorRegistry());
  CLI::App app{"autoland: vision-based landing-site detection for UAVs on collapsed buildings"};
  app.set_version_flag("--version", std::string("autoland ") + AUTOLAND_VERSION_STRING);
  app.require_subcommand(1);

  // detect
  DetectOptions d;
  CLI::App* detect = app.add_subcommand("detect", "Detect landing sites over the frames of a dataset");
  std::vector<std::string> methods = autoland::detectorRegistry().names();
  detect->add_option("--method", d.method, "Detector")->check(CLI::IsMember(methods))->capture_default_str();
  detect->add_option("--dataset", d.dataset, "Dataset directory (with dataset.json)")->required();
  detect->add_option("--preset", d.preset, "Parameter preset of the paper: sim (default), real, emergency")
      ->check(CLI::IsMember({"sim", "real", "emergency"}));
  detect->add_option("--weights", d.weights, "c1,c2,c3,c4: depth accuracy, flatness, steepness, energy")
      ->delimiter(',')
      ->expected(4);
  detect->add_option("--threshold", d.threshold, "Decision-map threshold in [0, 1]");
  detect->add_option("--uav-radius", d.uav_radius_m, "UAV footprint radius in metres (default 0.26)");
  detect->add_option("--out", d.out, "Output directory (one sub-directory per scene)")->required();
  detect->add_flag("--save-costmaps", d.save_costmaps, "Write every costmap and the candidates as PNG");
  detect->add_option("--situation", d.situation,
                     "planned (ranked list), low-battery (emergency preset, best site), lost-link")
      ->check(CLI::IsMember({"planned", "low-battery", "lost-link"}))
      ->capture_default_str();
  detect->add_option("--remote-station", d.remote_station, "X,Y,Z of the remote station (world, metres)")
      ->delimiter(',')
      ->expected(3);
  detect->add_option("--scene", d.scenes, "Only these scenes (repeatable)");
  detect->add_option("--max-frames", d.max_frames, "Only the first N frames of each scene (0 = all)")
      ->check(CLI::Range(0, 100000000));
  detect->add_option("--model", d.model, "Model file of a learned detector (hinzmann: from autoland train hinzmann)");
  detect->add_option("--params", d.params_json, "PARAMS.json from autoland tune (its \"params\"; flags win)");

  // dataset
  CLI::App* dataset = app.add_subcommand("dataset", "Make or check datasets");
  dataset->require_subcommand(1);
  autoland::io::AnalyticDatasetJob a;
  std::string world_names;
  for (const auto& n : autoland::sim::AnalyticWorld::names()) world_names += (world_names.empty() ? "" : ", ") + n;
  CLI::App* analytic = dataset->add_subcommand(
      "analytic", "Write a small depth sequence of an analytic world (exact geometry) as a dataset");
  std::string out_dir;
  analytic->add_option("--world", a.world, "World: " + world_names)
      ->check(CLI::IsMember(autoland::sim::AnalyticWorld::names()))
      ->capture_default_str();
  analytic->add_option("--seed", a.seed, "Seed of the world's random parts")->capture_default_str();
  analytic->add_option("--out", out_dir, "Output dataset directory")->required();

#if AUTOLAND_BUILD_SCENES
  SceneOptions so;
  CLI::App* scene = app.add_subcommand("scene", "Make, import and look at scenes");
  scene->require_subcommand(1);
  CLI::App* generate = scene->add_subcommand("generate", "Generate a procedural collapsed-city scene");
  generate->add_option("--seed", so.seed, "Seed: picks the world")->capture_default_str();
  generate->add_option("--preset", so.preset, "city-block, rubble-field, test-flat, test-ramps, test-pole")
      ->check(CLI::IsMember(autoland::scenes::SceneParams::presets()))
      ->capture_default_str();
  generate->add_option("--size", so.size_m, "Side of the square scene in metres");
  generate->add_option("--damage-ratio", so.damage_ratio, "Share of collapsed buildings, 0 to 1");
  generate->add_option("--param", so.params, "Any scene parameter as KEY=VALUE (see scene.json params)");
  generate->add_option("--out", so.out, "Scene directory")->required();
  CLI::App* import = scene->add_subcommand("import", "Bring a mesh (OBJ, FBX, glTF, PLY) in as a scene");
  import->add_option("mesh", so.mesh, "Mesh file")->required();
  import->add_option("--classes", so.classes, "Class map JSON: {\"rules\": [{\"pattern\", \"class\"}], \"default\"}");
  import->add_option("--out", so.out, "Scene directory")->required();
  CLI::App* preview = scene->add_subcommand("preview", "Top-down class map and shaded overview as PNG");
  preview->add_option("scene_dir", so.scene_dir, "Scene directory")->required();
  preview->add_option("--out", so.picture, "PNG file")->required();

  RenderOptions ro;
  CLI::App* render = app.add_subcommand("render", "Render a scene's views of a sweep as an AutoLand-style dataset");
  render->add_option("--scene", ro.scene_dir, "Scene directory (scene.ply, scene.json)")->required();
  render->add_option("--out", ro.out, "Dataset directory (created; re-running resumes)")->required();
  render->add_option("--sweep", ro.job.sweep, "paper (480 views a position) or quick (8)")
      ->check(CLI::IsMember({"paper", "quick"}))
      ->capture_default_str();
  render->add_option("--positions", ro.job.positions, "Camera positions")->check(CLI::Range(1, 100000))->capture_default_str();
  render->add_option("--seed", ro.job.seed, "Seed of the camera positions")->capture_default_str();
  render->add_option("--shard", ro.shard, "K/N: render the K-th of N disjoint slices")->capture_default_str();
  render->add_option("--backend", ro.job.backend, "embree (ray tracing) or egl (OpenGL rasterisation)")
      ->check(CLI::IsMember({"embree", "egl"}))
      ->capture_default_str();
  render->add_option("--scene-id", ro.job.scene_id, "Scene id in the dataset (default: the scene directory's name)");
  render->add_option("--intrinsics", ro.intrinsics, "W,H,FX,FY,CX,CY (default 640,480,320,320,320,240)")
      ->delimiter(',')
      ->expected(6);
  render->add_option("--isa", ro.job.isa, "Embree ISA: auto, avx2, sse4.2, avx512 (pinned and recorded)")->capture_default_str();
  std::string train_dataset, train_out;
  int train_max_frames = 0;
  CLI::App* train = app.add_subcommand("train", "Train a learned detector");
  train->require_subcommand(1);
  CLI::App* train_h = train->add_subcommand("hinzmann", "The texture forest of hinzmann, from rendered RGB and classes");
  train_h->add_option("--dataset", train_dataset, "Dataset with rgb and semantic images")->required();
  train_h->add_option("--out", train_out, "Model file to write")->required();
  train_h->add_option("--max-frames", train_max_frames, "Only the first N frames of each scene")->check(CLI::Range(0, 100000000));
  std::string tune_method = "park", tune_dataset, tune_out, tune_model;
  CLI::App* tune = app.add_subcommand("tune", "Grid-search a detector's main parameters for the best safe-site rate");
  tune->add_option("--method", tune_method, "Detector")->check(CLI::IsMember(methods))->capture_default_str();
  tune->add_option("--dataset", tune_dataset, "Dataset (its scenes must be rebuildable: analytic or generated)")->required();
  tune->add_option("--out", tune_out, "PARAMS.json to write")->required();
  tune->add_option("--model", tune_model, "Model file for hinzmann");
  autoland::datasets::PlanJob pj;
  std::vector<double> plan_site, plan_start;
  std::string plan_out, plan_from_sites;
  CLI::App* plan = app.add_subcommand("plan", "Plan a landing trajectory in an OctoMap of a dataset's depth frames");
  plan->add_option("--dataset", pj.dataset, "Dataset whose frames build the map")->required();
  plan->add_option("--site", plan_site, "X,Y,Z of the landing site (world, metres)")->delimiter(',')->expected(3);
  plan->add_option("--from-sites", plan_from_sites, "sites.json of autoland detect to choose the site from");
  plan->add_option("--mode", pj.mode, "With --from-sites: planned (best cluster), low-battery, lost-link")
      ->check(CLI::IsMember({"planned", "low-battery", "lost-link"}))
      ->capture_default_str();
  plan->add_option("--start", plan_start, "X,Y,Z of the start (default: the last frame's camera)")->delimiter(',')->expected(3);
  plan->add_option("--scene", pj.scene, "Scene of the dataset (default: the first)");
  plan->add_option("--resolution", pj.resolution_m, "OctoMap resolution in metres")->capture_default_str();
  plan->add_option("--uav-radius", pj.params.uav_radius_m, "UAV radius for the inflation")->capture_default_str();
  plan->add_option("--v-max", pj.params.v_max_mps, "Velocity limit (m/s)")->capture_default_str();
  plan->add_option("--a-max", pj.params.a_max_mps2, "Acceleration limit (m/s^2)")->capture_default_str();
  std::vector<double> plan_v0;
  plan->add_option("--start-velocity", plan_v0, "VX,VY,VZ measured at the start (default: at rest)")->delimiter(',')->expected(3);
  plan->add_option("--out", plan_out, "Output directory (trajectory.json, waypoints.csv, plan.png)")->required();
  autoland::eval::TruthParams tp;
  std::string truth_scene, truth_out;
  CLI::App* eval = app.add_subcommand("eval", "Evaluate detectors against the scenes' exact geometry (metrics, report.html)");
  eval->require_subcommand(0, 1);
  EvalOptions eo;
  std::string eval_dataset, eval_out, eval_scenes;
  eval->add_option("--dataset", eval_dataset, "Rendered dataset (scene meshes in it, or --scenes)");
  eval->add_option("--methods", eo.methods, "Comma-separated detectors")->capture_default_str();
  eval->add_option("--out", eval_out, "Output directory (metrics.json, metrics.csv, frames.csv, report.html)");
  eval->add_option("--scenes", eval_scenes, "Directory of scene directories (<DIR>/<scene_id>/scene.ply)");
  eval->add_option("--preset", eo.presets, "METHOD=PRESET, e.g. mittal=sim (repeatable)");
  eval->add_option("--params", eo.params, "METHOD=PARAMS.json from autoland tune (repeatable)");
  eval->add_option("--model", eo.model, "hinzmann's texture forest (from autoland train hinzmann)");
  eval->add_option("--max-frames", eo.job.max_frames, "Only the first N frames of each scene (0 = all)")->check(CLI::Range(0, 100000000));
  eval->add_option("--resamples", eo.job.resamples, "Bootstrap resamples")->check(CLI::Range(1, 1000000))->capture_default_str();
  eval->add_option("--seed", eo.job.seed, "Bootstrap seed")->capture_default_str();
  eval->add_option("--examples", eo.job.examples, "Example frames in the report")->check(CLI::Range(0, 20))->capture_default_str();
  eval->add_option("--surface-tolerance", eo.job.surface_tolerance_m, "A site further than this off the top surface is not safe (m)")
      ->capture_default_str();
  eval->add_option("--uav-radius", eo.job.truth.uav_radius_m, "UAV radius R of the ground truth")->capture_default_str();
  eval->add_option("--max-slope", eo.job.truth.max_slope_deg, "Steepest landable plane of the ground truth (deg)")->capture_default_str();
  eval->add_option("--roughness", eo.job.truth.roughness_m, "Roughness limit of the ground truth (m)")->capture_default_str();
  CLI::App* regress = eval->add_subcommand("regress", "Compare sites.json files with a golden file of scored sites");
  std::string golden;
  std::vector<std::string> regress_sites;
  bool regress_update = false;
  autoland::eval::RegressTolerance rtol;
  regress->add_option("--golden", golden, "Golden file (autoland-golden-sites)")->required();
  regress->add_option("--sites", regress_sites, "sites.json of detect or eval (repeatable)")->required();
  regress->add_flag("--update", regress_update, "Rewrite the golden file from these sites, on purpose");
  regress->add_option("--position-tol", rtol.position_m, "Largest move of a site (m; default: the golden file's)");
  regress->add_option("--score-tol", rtol.score, "Largest score change (default: the golden file's)");
  CLI::App* truth = eval->add_subcommand("truth", "Ground-truth landability map of a scene (images and truth.json)");
  truth->add_option("scene_dir", truth_scene, "Scene directory (scene.ply)")->required();
  truth->add_option("--out", truth_out, "Output directory (default: SCENE_DIR/truth)");
  truth->add_option("--cell", tp.cell_m, "Grid spacing in metres")->capture_default_str();
  truth->add_option("--uav-radius", tp.uav_radius_m, "UAV radius R in metres")->capture_default_str();
  truth->add_option("--margin", tp.margin_m, "Added to R for the footprint")->capture_default_str();
  truth->add_option("--max-slope", tp.max_slope_deg, "Steepest landable plane, degrees")->capture_default_str();
  truth->add_option("--roughness", tp.roughness_m, "Largest deviation from the plane, metres")->capture_default_str();
  CLI::App* verify = dataset->add_subcommand("verify", "Check every file of a dataset: presence, size, hash, decoding");
  std::string verify_dir;
  verify->add_option("dataset", verify_dir, "Dataset directory")->required();
  CLI::App* merge = dataset->add_subcommand("merge", "Join the shard manifests of a sharded render, then verify");
  std::string merge_dir;
  merge->add_option("dataset", merge_dir, "Dataset directory")->required();
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string where = "";
    for (const CLI::App* sub : app.get_subcommands()) {
      where = sub->get_name();
      for (const CLI::App* sub2 : sub->get_subcommands()) where += " " + sub2->get_name();
    }
    fail(where.empty() ? std::string("") : where, std::string(e.what()) + " (see --help)");
    return 2;
  }

  try {
    if (detect->parsed()) {
      d.threshold_given = detect->count("--threshold") > 0;
      d.uav_radius_given = detect->count("--uav-radius") > 0;
      return runDetect(d);
    }
#if AUTOLAND_BUILD_SCENES
    if (generate->parsed()) {
      so.size_given = generate->count("--size") > 0;
      so.damage_given = generate->count("--damage-ratio") > 0;
      return runSceneGenerate(so);
    }
    if (import->parsed()) return runSceneImport(so);
    if (preview->parsed()) return runScenePreview(so);
    if (render->parsed()) return runRender(ro);
    if (regress->parsed()) {
      autoland::checkPositive("eval regress", "--position-tol", rtol.position_m);
      autoland::checkRange("eval regress", "--score-tol", rtol.score, 0, std::numeric_limits<double>::infinity());
      return runRegress(golden, regress_sites, regress_update, *regress, rtol);
    }
    if (eval->parsed() && !truth->parsed()) {
      if (eval_dataset.empty() || eval_out.empty()) throw std::invalid_argument("--dataset and --out are required (see --help)");
      eo.job.dataset = eval_dataset;
      eo.job.out = eval_out;
      eo.job.scenes_dir = eval_scenes;
      return runEval(eo);
    }
    if (truth->parsed()) {
      tp.validate();
      const std::filesystem::path ply = std::filesystem::path(truth_scene) / "scene.ply";
      if (!std::filesystem::exists(ply)) throw autoland::io::IoError(ply.string() + ": no such file (is this a scene directory?)");
      const auto m = autoland::eval::computeLandability(autoland::scenes::readScenePly(ply), tp);
      const std::filesystem::path out = truth_out.empty() ? std::filesystem::path(truth_scene) / "truth" : std::filesystem::path(truth_out);
      autoland::eval::writeLandability(m, out);
      std::cout << "truth: " << m.landable.cols << "x" << m.landable.rows << " cells of " << tp.cell_m << " m, "
                << cv::countNonZero(m.landable) << " landable, " << cv::countNonZero(m.mission) << " mission-relevant -> " << out.string()
                << "\n";
      return 0;
    }
    if (plan->parsed()) {
      if (plan_site.size() == 3) pj.site_W = Eigen::Vector3d(plan_site[0], plan_site[1], plan_site[2]);
      if (plan_start.size() == 3) pj.start_W = Eigen::Vector3d(plan_start[0], plan_start[1], plan_start[2]);
      if (plan_v0.size() == 3) pj.params.start_velocity = Eigen::Vector3d(plan_v0[0], plan_v0[1], plan_v0[2]);
      pj.from_sites = plan_from_sites;
      pj.out = plan_out;
      const auto s = autoland::datasets::runPlanJob(pj);
      std::cout << "plan: " << s.result.waypoints.size() << " waypoints, " << s.result.trajectory.duration() << " s, "
                << s.length_m << " m, peak " << s.result.trajectory.peak(1) << " m/s, planned in " << s.result.planning_s
                << " s (" << s.result.repairs << " repairs) -> " << plan_out << "\n";
      return 0;
    }
    if (train_h->parsed()) {
      const auto r = autoland::datasets::trainHinzmann(train_dataset, train_out, train_max_frames);
      std::cout << "trained hinzmann on " << r.patches - r.held_out << " patches of " << r.frames << " frames ("
                << r.positives << " landable in all); held-out accuracy " << r.held_out_accuracy << " on " << r.held_out
                << " patches -> " << train_out << "\n";
      return 0;
    }
    if (tune->parsed()) {
      autoland::DetectorConfig base;
      if (!tune_model.empty()) base.files["model"] = tune_model;
      const auto r = autoland::datasets::tuneDetector(tune_method, base, tune_dataset, tune_out);
      std::cout << "tuned " << tune_method << " on " << r.frames << " frames: best safe-site rate " << r.best_rate << " with";
      for (const auto& [k, v] : r.best) std::cout << " " << k << "=" << v;
      std::cout << " -> " << tune_out << "\n";
      return 0;
    }
    if (verify->parsed() || merge->parsed()) {
      const std::string dir = verify->parsed() ? verify_dir : merge_dir;
      if (merge->parsed()) std::cout << "merged " << autoland::io::mergeShards(dir) << " frames from shards\n";
      const auto problems = autoland::datasets::verifyDataset(dir);
      for (const auto& p : problems) std::cout << "problem: " << p << "\n";
      if (!problems.empty()) {
        return fail(verify->parsed() ? "dataset verify" : "dataset merge",
                    std::to_string(problems.size()) + " problem(s) in " + dir + " (listed on stdout)");
      }
      std::cout << "dataset " << dir << " is whole\n";
      return 0;
    }
#endif
    if (analytic->parsed()) {
      a.out = out_dir;
      const int n = autoland::io::writeAnalyticDataset(a);
      std::cout << "wrote " << n << " frames of analytic world '" << a.world << "' to " << out_dir << "\n";
      return 0;
    }
  } catch (const std::exception& e) {
    std::string cmd = "dataset analytic";
    for (const CLI::App* sub : app.get_subcommands()) {
      cmd = sub->get_name();
      for (const CLI::App* sub2 : sub->get_subcommands()) cmd += " " + sub2->get_name();
    }
    return fail(cmd, e.what());
  }
  return 0;
}
