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
#include <memory>

namespace autoland::jobs {

namespace fs = std::filesystem;

SiteJudge siteJudgeOf(const fs::path& dataset, const std::string& scene_id, const eval::TruthParams& params,
                      double surface_tolerance_m) {
  params.validate();
  const fs::path dir = dataset / scene_id;
  if (const auto recipe = readAnalyticRecipe(dir / "scene.json")) {
    auto world = std::make_shared<sim::AnalyticWorld>(sim::AnalyticWorld::named(recipe->world, recipe->seed));
    return [world, params, surface_tolerance_m](const Eigen::Vector3d& p) {
      const auto probe = [&world](double x, double y, double* z, std::uint8_t* cls) {
        constexpr double kTop = 1000.0;
        double t = 0.0;
        const sim::Primitive* hit = nullptr;
        if (!world->castRay({x, y, kTop}, {0, 0, -1}, &t, nullptr, &hit)) return false;
        *z = kTop - t;
        *cls = hit ? hit->class_id : 255;
        return true;
      };
      // A 2 m square around the site whose cells sit on the world's lattice (centres at (k + 1/2) cell).
      const double cell = params.cell_m, half = 1.0 + params.uav_radius_m + params.margin_m + params.ring_m;
      const double x0 = std::floor((p.x() - half) / cell) * cell, y0 = std::floor((p.y() - half) / cell) * cell;
      const double side = std::ceil(2.0 * half / cell) * cell;
      const eval::LandabilityMap map = eval::computeLandability(probe, cv::Rect2d(x0, y0, side, side), params);
      return eval::judgeSite(map, p, surface_tolerance_m).safe;
    };
  }
  const fs::path mesh = dir / "scene.ply";
  if (!fs::exists(mesh)) {
    throw IoError(mesh.string() + ": no such file (tuning needs the scene's exact geometry: an analytic world or its mesh)");
  }
  auto map = std::make_shared<eval::LandabilityMap>(eval::computeLandability(scenes::readScenePly(mesh), params));
  return [map, surface_tolerance_m](const Eigen::Vector3d& p) { return eval::judgeSite(*map, p, surface_tolerance_m).safe; };
}

TuneResult tuneDetector(const std::string& method, const DetectorConfig& base, const fs::path& dataset, const fs::path& out_json,
                        const eval::TruthParams& truth, double surface_tolerance_m) {
  const std::vector<TuningAxis> grid = detectors::registry().info(method).tuning_grid;
  if (grid.empty()) throw std::invalid_argument(method + " has no tuning grid");
  detectors::registry().create(method, base);  // a bad config is refused before the truth is computed
  const io::DatasetReader reader(dataset);
  struct Scene {
    std::string id;
    std::vector<io::FrameRecord> frames;
    SiteJudge safe;
  };
  std::vector<Scene> scenes;
  TuneResult result;
  for (const std::string& id : reader.info().scenes) {
    Scene s;
    s.id = id;
    for (const auto& f : reader.frames(id)) {
      if (f.position % 2 == 0) s.frames.push_back(f);  // the tuning split: even positions
    }
    s.safe = siteJudgeOf(dataset, id, truth, surface_tolerance_m);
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
    auto det = detectors::registry().create(method, cfg);
    std::size_t safe = 0;
    for (const Scene& s : scenes) {
      det->reset();
      for (const auto& rec : s.frames) {
        const DetectorOutput out = det->process(reader.loadFrame(s.id, rec));
        if (!out.candidates.empty() && s.safe(out.candidates.front().p_W)) ++safe;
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
