// A serialized message's lengths checked against its size before roscpp deserializes it. roscpp resizes a
// vector to the length it reads and only then looks for the data, so one corrupt length in a bag allocates up
// to 4 G elements (32 GiB of doubles in a camera_info). Found by fuzz_bag_import; docs/reliability.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace autoland::ros1 {

// The messages `autoland dataset import-bag` reads.
enum class MessageKind { Image, CameraInfo, TFMessage };

// Walks the message's layout (the ROS 1 wire format of sensor_msgs/Image, sensor_msgs/CameraInfo or
// tf2_msgs/TFMessage): every string and array fits in what is left of the message. Returns what does not, in
// a few words ("the D array claims 268435456 doubles in 120 bytes"); empty when the message is whole.
std::string serializedLengthProblem(MessageKind kind, const std::uint8_t* data, std::size_t size);

}  // namespace autoland::ros1
