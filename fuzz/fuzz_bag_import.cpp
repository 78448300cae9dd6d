// A recorded flight, through `autoland dataset import-bag`: the bag's records, its TF, camera_info and depth
// messages. Input: the bag file (fuzz/corpus/bag_import: bags written by Python's rosbag).
#include "support.hpp"

#include <autoland/ros1/tools.hpp>

using namespace autoland;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::reset();  // the dataset an earlier input imported
  const auto dir = fuzz::scratch();
  fuzz::writeBytes(dir / "flight.bag", data, size);
  ros1::ImportBagOptions options;
  options.bag = dir / "flight.bag";
  options.depth_topic = "/depth";
  options.info_topic = "/camera_info";
  options.pose_frame = "camera";
  options.out = dir / "dataset";
  fuzz::expectOneLine([&] { ros1::importBag(options); });
  return 0;
}
