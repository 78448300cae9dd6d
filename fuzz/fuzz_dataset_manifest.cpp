// dataset.json and a scene's frames.jsonl, through the dataset reader as detect, eval and verify read them.
// Input: dataset.json, kSeparator, frames.jsonl of the scene "s" (fuzz/corpus/dataset_manifest).
#include "support.hpp"

#include <autoland/io/dataset.hpp>

#include <algorithm>

using namespace autoland;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = fuzz::splitParts(data, size, 2);
  const auto root = fuzz::scratch() / "dataset";
  fuzz::writeBytes(root / "dataset.json", parts[0]);
  fuzz::writeBytes(root / "s" / "frames.jsonl", parts[1]);
  fuzz::expectOneLine([&] {
    const io::DatasetReader reader(root);
    const auto& scenes = reader.info().scenes;
    for (std::size_t i = 0; i < std::min<std::size_t>(scenes.size(), 3); ++i) {
      const std::string& scene = scenes[i];
      std::vector<io::FrameRecord> frames;
      fuzz::expectOneLine([&] { frames = reader.frames(scene); });
      fuzz::expectOneLine([&] { reader.frames(scene, io::DatasetReader::Duplicates::kList); });
      for (std::size_t k = 0; k < std::min<std::size_t>(frames.size(), 4); ++k) {
        for (const char* depth : {"truth", "stereo"}) {
          for (const char* pose : {"truth", "estimated"}) {
            fuzz::expectOneLine([&] {
              const io::FrameSource source = io::FrameSource::parse(depth, pose);
              reader.checkSource(source);
              reader.pose(scene, frames[k], source);
              reader.loadFrame(scene, frames[k], source);
            });
          }
        }
      }
    }
  });
  fuzz::expectOneLine([&] { io::verifyDataset(root); });
  return 0;
}
