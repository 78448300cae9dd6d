// A serialized message's lengths checked against its size (message_check.hpp): whole messages pass, and each
// length a corrupt bag can inflate (an image's data, a camera_info's D, a TF message's count) is refused
// before roscpp allocates it. The bags that found it are in fuzz/regressions/bag_import.
#include "message_check.hpp"

#include <ros/serialization.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace autoland::ros1 {
namespace {

template <class M>
std::vector<std::uint8_t> serialized(const M& m) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

void putU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v) { std::memcpy(bytes.data() + at, &v, 4); }

std::string problem(MessageKind kind, const std::vector<std::uint8_t>& b) {
  return serializedLengthProblem(kind, b.data(), b.size());
}

sensor_msgs::Image image() {
  sensor_msgs::Image im;
  im.header.frame_id = "camera";
  im.height = 2;
  im.width = 3;
  im.encoding = "32FC1";
  im.step = 12;
  im.data.assign(24, 7);
  return im;
}

TEST(RosMessageCheck, WholeMessagesPass) {
  EXPECT_EQ(problem(MessageKind::Image, serialized(image())), "");
  sensor_msgs::CameraInfo info;
  info.header.frame_id = "camera";
  info.distortion_model = "plumb_bob";
  info.D = {0.1, 0.2, 0.0, 0.0, 0.01};
  EXPECT_EQ(problem(MessageKind::CameraInfo, serialized(info)), "");
  tf2_msgs::TFMessage tf;
  tf.transforms.resize(3);
  tf.transforms[1].child_frame_id = "camera";
  EXPECT_EQ(problem(MessageKind::TFMessage, serialized(tf)), "");
  EXPECT_EQ(problem(MessageKind::TFMessage, serialized(tf2_msgs::TFMessage())), "");
}

TEST(RosMessageCheck, AnImageWhoseDataLengthExceedsTheMessageIsRefused) {
  std::vector<std::uint8_t> b = serialized(image());
  // header (4 + 8 + 4 + "camera"), height, width, encoding (4 + "32FC1"), is_bigendian, step, then data's length
  const std::size_t at = 4 + 8 + 4 + 6 + 4 + 4 + 4 + 5 + 1 + 4;
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + at, 4);
  ASSERT_EQ(n, 24u);
  putU32(b, at, 0xF0000000u);
  EXPECT_EQ(problem(MessageKind::Image, b), "the data array claims 4026531840 bytes in 24 bytes");
  putU32(b, at, 25);  // one byte more than there is
  EXPECT_NE(problem(MessageKind::Image, b), "");
}

TEST(RosMessageCheck, ACameraInfoWhoseDClaimsGigabytesIsRefused) {
  sensor_msgs::CameraInfo info;
  info.distortion_model = "plumb_bob";
  info.D = {0.1, 0.2};
  std::vector<std::uint8_t> b = serialized(info);
  const std::size_t at = 4 + 8 + 4 + 4 + 4 + 4 + 9;  // header with an empty frame_id, height, width, the model
  putU32(b, at, 0x10000000u);
  EXPECT_NE(problem(MessageKind::CameraInfo, b).find("the D array claims 268435456 doubles"), std::string::npos);
}

TEST(RosMessageCheck, ATfMessageCountIsBoundedByItsBytesAndEachTransformIsWalked) {
  tf2_msgs::TFMessage tf;
  tf.transforms.resize(2);
  std::vector<std::uint8_t> b = serialized(tf);
  putU32(b, 0, 0x08000000u);
  EXPECT_NE(problem(MessageKind::TFMessage, b).find("the transforms array claims 134217728 transforms"), std::string::npos);
  b = serialized(tf);
  putU32(b, 4 + 4 + 8, 1000);  // the first transform's frame_id claims more than the message holds
  EXPECT_NE(problem(MessageKind::TFMessage, b).find("frame_id"), std::string::npos);
}

TEST(RosMessageCheck, TruncatedMessagesAreRefused) {
  const std::vector<std::uint8_t> whole = serialized(image());
  for (std::size_t n = 0; n < whole.size(); ++n) {
    EXPECT_NE(serializedLengthProblem(MessageKind::Image, whole.data(), n), "") << n << " bytes";
  }
}

}  // namespace
}  // namespace autoland::ros1
