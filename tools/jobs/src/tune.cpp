#include <autoland/detectors/all.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/params_file.hpp>
#include <autoland/jobs/analytic.hpp>
#include <autoland/jobs/tune.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace autoland::jobs {

namespace fs = std::filesystem;

namespace {

// The x-y area the frames of an analytic sequence can see: every camera position widened by 1.5 times its
// height (a 90-degree field of view tilted up to 55 degrees reaches about that far), at most 60 m.
cv::Rect2d seenArea(const std::vector<io::FrameRecord>& frames) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& f : frames) {
    const Eigen::Vector3d t = f.T_W_C.translation();
    const double r = std::min(60.0, 1.5 * std::max(1.0, t.z()));
    x0 = std::min(x0, t.x() - r);
    y0 = std::min(y0, t.y() - r);
    x1 = std::max(x1, t.x() + r);
    y1 = std::max(y1, t.y() + r);
  }
  return frames.empty() ? cv::Rect2d() : cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
}

}  // namespace

eval::LandabilityMap truthOfScene(const fs::path& dataset, const std::string& scene_id, const eval::TruthParams& params) {
  const fs::path dir = dataset / scene_id;
  if (const auto recipe = readAnalyticRecipe(dir / "scene.json")) {
    const sim::AnalyticWorld world = sim::AnalyticWorld::named(recipe->world, recipe->seed);
    const io::DatasetReader reader(dataset);
    const auto probe = [&world](double x, double y, double* z, std::uint8_t* cls) {
      constexpr double kTop = 1000.0;
      double t = 0.0;
      const sim::Primitive* hit = nullptr;
      if (!world.castRay({x, y, kTop}, {0, 0, -1}, &t, nullptr, &hit)) return false;
      *z = kTop - t;
      *cls = hit ? hit->class_id : 255;
      return true;
    };
    return eval::computeLandability(probe, seenArea(reader.frames(scene_id)), params);
  }
  const fs::path mesh = dir / "scene.ply";
  if (!fs::exists(mesh)) {
    throw IoError(mesh.string() + ": no such file (tuning needs the scene's exact geometry: an analytic world or its mesh)");
  }
  return eval::computeLandability(scenes::readScenePly(mesh), params);
}

TuneResult tuneDetector(const std::string& method, const DetectorConfig& base, const fs::path& dataset, const fs::path& out_json,
                        const eval::TruthParams& truth, double surface_tolerance_m) {
  const std::vector<TuningAxis> grid = detectorRegistry().info(method).tuning_grid;
  if (grid.empty()) throw std::invalid_argument(method + " has no tuning grid");
  detectorRegistry().create(method, base);  // a bad config is refused before the truth is computed
  const io::DatasetReader reader(dataset);
  struct Scene {
    std::string id;
    std::vector<io::FrameRecord> frames;
    eval::LandabilityMap truth;
  };
  std::vector<Scene> scenes;
  TuneResult result;
  for (const std::string& id : reader.info().scenes) {
    Scene s;
    s.id = id;
    for (const auto& f : reader.frames(id)) {
      if (f.position % 2 == 0) s.frames.push_back(f);  // the tuning split: even positions
    }
    s.truth = truthOfScene(dataset, id, truth);
    result.frames += s.frames.size();
    scenes.push_back(std::move(s));
  }
  if (result.frames == 0) throw std::invalid_argument("the tuning split (frames at even positions) is empty");
  std::vector<std::size_t> idx(grid.size(), 0);
  while (true) {
    DetectorConfig cfg = base;
    std::map<std::string, double> point;
    for (std::size_t a = 0; a < grid.size(); ++a) point[grid[a].name] = grid[a].values[idx[a]];
    for (const auto& [k, v] : point) cfg.overrides[k] = v;
    auto det = detectorRegistry().create(method, cfg);
    std::size_t safe = 0;
    for (const Scene& s : scenes) {
      det->reset();
      for (const auto& rec : s.frames) {
        const DetectorOutput out = det->process(reader.loadFrame(s.id, rec));
        if (!out.candidates.empty() && eval::judgeSite(s.truth, out.candidates.front().p_W, surface_tolerance_m).safe) ++safe;
      }
    }
    const double rate = static_cast<double>(safe) / result.frames;
    result.tried.emplace_back(point, rate);
    if (result.tried.size() == 1 || rate > result.best_rate) {
      result.best_rate = rate;
      result.best = point;
    }
    std::size_t a = 0;
    while (a < grid.size() && ++idx[a] == grid[a].values.size()) idx[a++] = 0;
    if (a == grid.size()) break;
  }
  nlohmann::ordered_json extra;
  extra["safe_rate"] = result.best_rate;
  extra["frames"] = result.frames;
  extra["split"] = "frames at even positions";
  extra["judgement"] = "eval::judgeSite against the scene's landability map (docs/eval.md)";
  nlohmann::ordered_json tried = nlohmann::ordered_json::array();
  for (const auto& [point, rate] : result.tried) tried.push_back({{"params", point}, {"safe_rate", rate}});
  extra["grid"] = tried;
  io::writeParamsFile(out_json, method, result.best, extra.dump());
  return result;
}

}  // namespace autoland::jobs
