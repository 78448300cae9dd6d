// A small dataset in the conventions' format from an analytic world (autoland::sim): the depth
// sequences that the tests and the demo use, and that users can make to check a detector on exact
// geometry. Same world, seed and camera give the same files, bit for bit.
#pragma once

#include <autoland/core/camera.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

namespace autoland::io {

struct AnalyticDatasetJob {
  std::string world = "mixed";   // a name of sim::AnalyticWorld::names()
  std::uint64_t seed = 1;
  std::filesystem::path out;
  PinholeCamera camera = PinholeCamera::defaultCamera();
};

// Writes the dataset; returns the number of frames. Throws IoError or std::invalid_argument.
int writeAnalyticDataset(const AnalyticDatasetJob& job);

}  // namespace autoland::io
