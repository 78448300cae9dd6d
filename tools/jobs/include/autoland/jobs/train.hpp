// `autoland train hinzmann`: hinzmann's texture forest from a dataset's RGB and class images.
#pragma once

#include <cstddef>
#include <filesystem>

namespace autoland::jobs {

struct TrainReport {
  std::size_t frames = 0;
  std::size_t patches = 0;
  std::size_t positives = 0;
  std::size_t held_out = 0;
  double held_out_accuracy = 0.0;
};

// Patches of every frame's RGB, labelled by its semantic image (docs/baselines.md, Hinzmann step 2);
// every fifth frame (by order) is held out for the reported accuracy; the forest is trained on the rest
// and written as a versioned model file. Throws IoError or std::invalid_argument.
TrainReport trainHinzmann(const std::filesystem::path& dataset, const std::filesystem::path& model, int max_frames = 0);

}  // namespace autoland::jobs
