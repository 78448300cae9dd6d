#include "world.hpp"

#include <autoland/base/files.hpp>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace autoland::mission {

namespace {

constexpr double kColumnM = 0.5;  // the top surface's columns: the OctoMap's cells

// The top surface over the box's columns (the metric counts the air above it), from (x0, y0).
cv::Mat topSurface(const datasets::EmbreeRenderer& renderer, double x0, double y0, double x1, double y1) {
  const int nx = static_cast<int>(std::ceil((x1 - x0) / kColumnM)), ny = static_cast<int>(std::ceil((y1 - y0) / kColumnM));
  cv::Mat top(ny, nx, CV_32FC1);
  tbb::parallel_for(0, ny, [&](int r) {
    for (int c = 0; c < nx; ++c) {
      double z = 0;
      const bool hit = renderer.surfaceBelow(x0 + (c + 0.5) * kColumnM, y0 + (r + 0.5) * kColumnM, &z, nullptr);
      top.at<float>(r, c) = hit ? static_cast<float>(z) : std::numeric_limits<float>::quiet_NaN();
    }
  });
  return top;
}

// The start must leave room to take off: inside the box, clear of the geometry by the cleared air and the UAV.
void checkStart(const World& w, const MissionJob& job) {
  if (!w.box.contains(w.start)) {
    const double x0 = w.box.min().x(), y0 = w.box.min().y(), x1 = w.box.max().x(), y1 = w.box.max().y();
    throw std::invalid_argument("the start is outside the mission box (x " + std::to_string(x0) + ".." + std::to_string(x1) + ", y " +
                                std::to_string(y0) + ".." + std::to_string(y1) + ", z up to " + std::to_string(w.box.max().z()) + ")");
  }
  if (w.collides(w.start, job.clear_radius_m + job.planner.uav_radius_m)) {
    throw std::invalid_argument("the start is inside or within " + std::to_string(job.clear_radius_m + job.planner.uav_radius_m) +
                                " m of the scene's geometry: no free space around it to take off in");
  }
}

}  // namespace

bool World::collides(const Eigen::Vector3d& p_W, double radius_m) const { return !renderer->clearOfGeometry(p_W, radius_m); }

bool World::collidesApproaching(const Eigen::Vector3d& p_W, const Eigen::Vector3d& site_W) const {
  return collides(p_W, 0.1) && (p_W - site_W).norm() > 0.6;
}

bool World::measured(const Eigen::Vector3d& c) const {
  const int col = static_cast<int>((c.x() - box.min().x()) / kColumnM), row = static_cast<int>((c.y() - box.min().y()) / kColumnM);
  if (col < 0 || row < 0 || col >= top.cols || row >= top.rows) return false;
  const float z = top.at<float>(row, col);
  return c.z() < fly_z && (!std::isfinite(z) || c.z() > z);
}

World loadWorld(const MissionJob& job) {
  const std::filesystem::path ply = job.scene_dir / "scene.ply", recipe = job.scene_dir / "scene.json";
  scenes::Scene scene = scenes::readScenePly(ply);
  std::string scene_json = readTextFile(recipe);
  scenes::SceneRecipe r = scenes::readSceneRecipe(recipe);
  scenes::loadSceneTextures(scene, r, job.scene_dir);
  std::string scene_id = std::filesystem::absolute(job.scene_dir).lexically_normal().filename().string();
  if (scene_id.empty()) scene_id = "scene";
  return makeWorld(std::move(scene), std::move(r), std::move(scene_json), std::move(scene_id), job);
}

World makeWorld(scenes::Scene scene, scenes::SceneRecipe recipe, std::string scene_json, std::string scene_id,
                const MissionJob& job) {
  World w;
  w.scene = std::move(scene);
  w.recipe = std::move(recipe);
  w.scene_json = std::move(scene_json);
  w.scene_id = std::move(scene_id);
  datasets::LightSettings light;
  light.shadow_map_cell_m = job.shadow_map_cell_m;
  w.renderer = std::make_unique<datasets::EmbreeRenderer>(w.scene, datasets::sceneMaterials(w.scene, w.recipe), light);
  const Eigen::AlignedBox3f ground = w.scene.bounds(SemanticClass::kTerrain);
  if (ground.isEmpty()) throw std::invalid_argument("the scene has no Terrain to fly over");
  const double x0 = ground.min().x() + job.margin_m, x1 = ground.max().x() - job.margin_m;
  const double y0 = ground.min().y() + job.margin_m, y1 = ground.max().y() - job.margin_m;
  if (!(x1 - x0 > 4 && y1 - y0 > 4)) throw std::invalid_argument("the scene is too small for the box's margin (--margin-m)");
  w.top = topSurface(*w.renderer, x0, y0, x1, y1);
  double lowest = std::numeric_limits<double>::infinity(), tallest = -lowest;
  for (int r = 0; r < w.top.rows; ++r) {
    for (int c = 0; c < w.top.cols; ++c) {
      const float z = w.top.at<float>(r, c);
      if (!std::isfinite(z)) continue;
      lowest = std::min(lowest, static_cast<double>(z));
      tallest = std::max(tallest, static_cast<double>(z));
    }
  }
  if (!std::isfinite(lowest)) throw std::invalid_argument("the box holds no surface to map");
  w.tallest_z = tallest;
  const Eigen::Vector2d corner(x0 + 5.0, y0 + 5.0);
  w.ground_z = w.renderer->terrainHeight(corner.x(), corner.y());
  if (!std::isfinite(w.ground_z)) w.ground_z = lowest;
  const double rho = job.nbv.rho_m + kColumnM * std::sqrt(3.0) / 2.0;
  // The flight altitude clears the tallest geometry in the box by the inflation and 2 m.
  w.fly_z = std::max(w.ground_z + job.altitude_m, tallest + rho + 2.0);
  w.box = Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, lowest - 0.5), Eigen::Vector3d(x1, y1, w.fly_z + rho + 0.5));
  w.start = job.start_W ? *job.start_W : Eigen::Vector3d(corner.x(), corner.y(), w.fly_z);
  checkStart(w, job);
  return w;
}

}  // namespace autoland::mission
