// autoland_detector: the ROS 1 node (autoland/ros1/node.hpp; docs/onboard.md). A bad parameter is one line
// and exit status 1.
#include <autoland/ros1/node.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  ros::init(argc, argv, "autoland_detector");
  ros::NodeHandle nh, pnh("~");
  autoland::ros1::NodeConfig config;
  try {
    config = autoland::ros1::readNodeConfig(pnh);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autoland_detector: %s\n", e.what());
    return 1;
  }
  autoland::ros1::DetectorNode node(nh, pnh, config);
  ros::spin();
  return 0;
}
