// The world of the mission's tests, held in memory: 40 m x 40 m of flat Terrain at z = 0 with a 4 m x 4 m house 3 m
// high in the middle; the box 10 m inside the terrain (x and y from -10 to 10 m).
#pragma once

#include <autoland/testing/scratch.hpp>
#include "world.hpp"

#include <autoland/scenes/trimesh.hpp>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace autoland::mission {

inline World smallWorld(const MissionJob& job) {
  scenes::Scene scene;
  scene.add(SemanticClass::kTerrain, "ground", scenes::makeHeightField(-20, -20, 20, 20, 2.0, [](double, double) { return 0.0; }), false);
  scene.add(SemanticClass::kHouses, "house_flat", scenes::makeBoxMinMax({-2, -2, 0}, {2, 2, 3}), true);
  return makeWorld(std::move(scene), scenes::SceneRecipe(), "{}", "small", job);
}

// An empty folder of this process's own for one test.
inline std::filesystem::path missionScratch(const std::string& name) {
  const std::filesystem::path p = testing::scratchDir("mission_test", name);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace autoland::mission
