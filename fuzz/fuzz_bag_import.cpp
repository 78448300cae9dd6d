// A recorded flight, through `autoland dataset import-bag`: the bag's records, its TF, camera_info and depth
// messages. Input: the bag file (fuzz/corpus/bag_import: bags written by Python's rosbag).
#include "support.hpp"

#include <autoland/ros1/bag_import.hpp>

#include <dlfcn.h>

using namespace autoland;

// rosbag::Bag loads its encryptor plugin (pluginlib) for every bag it opens, and the plugin library is unloaded
// again when the bag closes: the dlopen, the dlclose's destructors and the leak scan libFuzzer then runs took
// most of each execution. Loaded once here, and never unloaded, it is only looked up (the path as rosbag's
// plugin description names it; ${LIB} is glibc's).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  dlopen("/usr/${LIB}/ros/librosbag_default_encryption_plugins.so", RTLD_NOW | RTLD_NODELETE);
  return 0;
}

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
