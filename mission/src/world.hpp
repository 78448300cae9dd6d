// The world a mission flies in: the scene and its renderer, the mission box inside the scene's terrain with the
// flight altitude that clears its tallest geometry, the start, the air the exploration metric counts, and the
// collision checks against the scene's exact geometry. Internal to autoland::mission. Read-only once made: its const
// member functions are thread-safe (the renderer's are).
#pragma once

#include <autoland/datasets/renderer.hpp>
#include <autoland/mission/mission.hpp>
#include <autoland/scenes/scene.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace autoland::mission {

struct World {
  scenes::Scene scene;
  scenes::SceneRecipe recipe;
  std::string scene_json, scene_id;
  std::unique_ptr<datasets::EmbreeRenderer> renderer;
  Eigen::AlignedBox3d box;
  double ground_z = 0, fly_z = 0, tallest_z = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  cv::Mat top;  // CV_32FC1 top-surface height per 0.5 m column of the box (NaN: none)

  // Geometry within radius_m of p: a collision of the UAV there.
  bool collides(const Eigen::Vector3d& p_W, double radius_m) const;
  // On the way down to a site: geometry within 0.1 m of p, farther than 0.6 m from the site (the touchdown
  // itself touches the surface).
  bool collidesApproaching(const Eigen::Vector3d& p_W, const Eigen::Vector3d& site_W) const;
  // The cells the exploration metric counts: the air between the top surface and the flight altitude (a
  // downward camera never sees above itself).
  bool measured(const Eigen::Vector3d& centre_W) const;
};

// The scene of job.scene_dir (scene.ply and scene.json, known to exist: runMission checks them first).
World loadWorld(const MissionJob& job);
// A scene held in memory (the tests'): the box job.margin_m inside its Terrain, the flight altitude (job.altitude_m
// above the terrain at the start, raised to clear the tallest geometry) and the start. Throws std::invalid_argument
// (no Terrain, a box too small or holding no surface, a start outside the box or within reach of the geometry).
World makeWorld(scenes::Scene scene, scenes::SceneRecipe recipe, std::string scene_json, std::string scene_id,
                const MissionJob& job);

}  // namespace autoland::mission
