// A frame's image files, through the dataset reader: the depth EXR and 16-bit PNG, the stereo depth, RGB and
// the class map, as detect and eval load them. Input: one byte choosing the file, then the file's bytes
// (fuzz/corpus/dataset_images: the files of `autoland render`). The manifest is fixed, 64 x 48 (small images fuzz fast),
// and lists no sizes, so that the reader decodes whatever the fuzzer writes.
#include "support.hpp"

#include <autoland/io/dataset.hpp>

#include <array>

using namespace autoland;

namespace {

struct Slot {
  const char* modality;
  const char* path;
};
constexpr std::array<Slot, 6> kSlots{{{"depth", "depth/a.exr"},
                                      {"depth_png", "depth/a.png"},
                                      {"depth_stereo", "depth_stereo/a.exr"},
                                      {"rgb", "rgb/a.png"},
                                      {"semantic", "semantic/a.png"},
                                      {"rgb_right", "rgb_right/a.png"}}};

const char* kDatasetJson = R"({"format": "autoland-dataset", "version": 2, "scenes": ["s"],
  "intrinsics": {"width": 64, "height": 48, "fx": 32, "fy": 32, "cx": 32, "cy": 24},
  "rig": {"baseline_m": 0.12}, "stereo": {"method": "model"}})";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Slot slot = kSlots[data[0] % kSlots.size()];
  const auto root = fuzz::scratch() / "dataset";
  std::error_code ec;
  for (const Slot& s : kSlots) std::filesystem::remove(root / "s" / s.path, ec);  // an earlier input's file
  fuzz::writeBytes(root / "dataset.json", std::string(kDatasetJson));
  // The depth EXR is listed only when it is the file under test, so that depth_png is read otherwise.
  const std::string modality(slot.modality);
  std::string files = "\"" + modality + "\": {\"path\": \"" + slot.path + "\"}";
  if (modality != "depth" && modality != "depth_png") files += ", \"depth_png\": {\"path\": \"depth/a.png\"}";
  fuzz::writeBytes(root / "s" / "frames.jsonl",
                   "{\"frame_id\": \"a\", \"T_W_C\": [1,0,0,0, 0,-1,0,0, 0,0,-1,10, 0,0,0,1], \"files\": {" + files + "}}\n");
  fuzz::writeBytes(root / "s" / slot.path, data + 1, size - 1);
  fuzz::expectOneLine([&] {
    const io::DatasetReader reader(root);
    const std::vector<io::FrameRecord> frames = reader.frames("s");
    if (modality == "depth" || modality == "depth_png") reader.loadDepth("s", frames.at(0));
    if (modality == "depth_stereo") reader.loadStereoDepth("s", frames.at(0));
    if (modality == "rgb") reader.loadRgb("s", frames.at(0));
    if (modality == "semantic") reader.loadSemantic("s", frames.at(0));
  });
  fuzz::expectOneLine([&] { io::verifyDataset(root); });
  return 0;
}
