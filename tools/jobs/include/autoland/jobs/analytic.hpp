// `autoland dataset analytic`: a small dataset in the conventions' format from an analytic world
// (autoland::sim): the depth sequences that the tests and the demo use, and that users can make to check
// a detector on exact geometry. Same world, seed and camera give the same files, bit for bit.
#pragma once

#include <autoland/core/camera.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace autoland::jobs {

struct AnalyticDatasetJob {
  std::string world = "mixed";   // a name of sim::AnalyticWorld::names()
  std::uint64_t seed = 1;
  std::filesystem::path out;
  PinholeCamera camera = PinholeCamera::defaultCamera();
  // Gaussian noise on the depth, sigma_z = k z^2, independent per pixel and seeded by the seed and the frame;
  // recorded in dataset.json as depth_noise {model, k_per_m}, so that detect knows it. 0 = exact depth.
  double noise_k_per_m = 0.0;
};

// Writes the dataset; returns the number of frames. Throws IoError or std::invalid_argument.
int writeAnalyticDataset(const AnalyticDatasetJob& job);

// The recipe an analytic dataset keeps as its scene.json (format "autoland-analytic-world"): the world's
// name and seed. Empty when the file holds another format (a generated scene's recipe); IoError when it
// is unreadable, or an analytic recipe that is malformed or newer than this build reads.
struct AnalyticRecipe {
  std::string world;
  std::uint64_t seed = 1;
};
std::optional<AnalyticRecipe> readAnalyticRecipe(const std::filesystem::path& scene_json);

}  // namespace autoland::jobs
