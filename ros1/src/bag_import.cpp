#include <autoland/ros1/convert.hpp>
#include <autoland/ros1/bag_import.hpp>
#include "bag_check.hpp"
#include "message_check.hpp"

#include <autoland/config.hpp>
#include <autoland/io/dataset.hpp>

#include <nlohmann/json.hpp>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include <boost/make_shared.hpp>

#include <cmath>
#include <set>
#include <stdexcept>

namespace autoland::ros1 {

namespace {

std::string topicsOf(rosbag::Bag& bag) {
  rosbag::View all(bag);
  std::set<std::string> names;
  for (const rosbag::ConnectionInfo* c : all.getConnections()) names.insert(c->topic);
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// The message, when it is of type M and whole: its lengths are checked against its size before roscpp reads
// it (message_check.hpp). `bytes` is reused from message to message.
template <class M>
boost::shared_ptr<M> readWhole(const rosbag::MessageInstance& m, MessageKind kind, std::vector<std::uint8_t>& bytes) {
  if (!m.isType<M>()) return nullptr;
  bytes.resize(m.size());
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(out);
  if (!serializedLengthProblem(kind, bytes.data(), bytes.size()).empty()) return nullptr;
  auto message = boost::make_shared<M>();
  ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, *message);
  return message;
}

}  // namespace

ImportBagSummary importBag(const ImportBagOptions& o) {
  const std::string where = o.bag.string();
  if (o.depth_topic.empty() || o.info_topic.empty() || o.pose_frame.empty() || o.world_frame.empty()) {
    throw std::invalid_argument("import-bag: --depth-topic, --info-topic, --pose-frame and --world-frame must not be empty");
  }
  if (!std::filesystem::is_regular_file(o.bag)) throw std::runtime_error(where + ": no such bag file");
  checkBagStructure(o.bag);
  rosbag::Bag bag;
  try {
    bag.open(where, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw std::runtime_error(where + ": not a readable ROS bag (" + std::string(e.what()) + ")");
  }
  try {
    // Pass 1: every transform, and the intrinsics.
    rosbag::View tf_view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static", o.info_topic}));
    const ros::Duration span = tf_view.getEndTime() - tf_view.getBeginTime();
    tf2::BufferCore buffer(span + ros::Duration(10.0));
    bool have_info = false;
    std::vector<std::uint8_t> bytes;
    PinholeCamera camera;
    for (const rosbag::MessageInstance& m : tf_view) {
      if (m.getTopic() == o.info_topic || ("/" + m.getTopic()) == o.info_topic) {
        const auto info = readWhole<sensor_msgs::CameraInfo>(m, MessageKind::CameraInfo, bytes);
        if (!info) continue;
        const PinholeCamera c = cameraFromInfo(*info);
        if (have_info && !(c == camera)) {
          throw std::runtime_error(where + ": the intrinsics on " + o.info_topic + " change during the flight");
        }
        camera = c;
        have_info = true;
      } else if (const auto tf = readWhole<tf2_msgs::TFMessage>(m, MessageKind::TFMessage, bytes)) {
        const bool is_static = m.getTopic() == "/tf_static";
        for (const geometry_msgs::TransformStamped& t : tf->transforms) buffer.setTransform(t, "bag", is_static);
      }
    }
    if (!have_info) {
      throw std::runtime_error(where + ": no sensor_msgs/CameraInfo on " + o.info_topic + " (topics: " + topicsOf(bag) + ")");
    }

    // Pass 2: the depth images.
    rosbag::View depth_view(bag, rosbag::TopicQuery(o.depth_topic));
    if (depth_view.size() == 0) {
      throw std::runtime_error(where + ": no messages on " + o.depth_topic + " (topics: " + topicsOf(bag) + ")");
    }
    nlohmann::ordered_json extra;
    extra["source"] = {{"bag", std::filesystem::absolute(o.bag).string()}, {"depth_topic", o.depth_topic},
                       {"info_topic", o.info_topic}, {"pose_frame", o.pose_frame}, {"world_frame", o.world_frame}};
    extra["truth"] = false;
    // The bag's depth is the dataset's depth, of a sensor the bag does not describe: no stereo pair, no noise model.
    io::DatasetWriter writer(o.out, camera, std::string("autoland import-bag ") + AUTOLAND_VERSION_STRING, io::SensorDescription{},
                             extra.dump());
    const std::string scene = o.scene.empty() ? o.bag.stem().string() : o.scene;
    nlohmann::ordered_json recipe;
    recipe["format"] = "autoland-imported-bag";
    recipe["version"] = 1;
    recipe["bag"] = std::filesystem::absolute(o.bag).string();
    writer.beginScene(scene, recipe.dump(2) + "\n");
    ImportBagSummary summary;
    ros::Time first;
    for (const rosbag::MessageInstance& m : depth_view) {
      const auto image = readWhole<sensor_msgs::Image>(m, MessageKind::Image, bytes);
      if (!image) {
        ++summary.skipped_bad_image;
        continue;
      }
      FrameImages images;
      try {
        images.depth_m = depthFromImage(*image);
      } catch (const std::invalid_argument&) {
        ++summary.skipped_bad_image;
        continue;
      }
      if (images.depth_m.cols != camera.width || images.depth_m.rows != camera.height) {
        ++summary.skipped_bad_image;
        continue;
      }
      Eigen::Isometry3d T_W_C;
      try {
        T_W_C = isometryFromTransform(buffer.lookupTransform(o.world_frame, o.pose_frame, image->header.stamp).transform);
      } catch (const std::exception&) {
        ++summary.skipped_no_pose;
        continue;
      }
      if (summary.frames == 0) first = image->header.stamp;
      double tilt = 0, pan = 0;
      mountAngles(T_W_C, &tilt, &pan);
      const Eigen::Vector3d p = T_W_C.translation();
      io::FrameRecord rec = io::viewRecord(summary.frames, p.x(), p.y(), p.z(), tilt, pan, T_W_C);
      rec.time_s = (image->header.stamp - first).toSec();
      writer.writeFrame(rec, images);
      summary.duration_s = rec.time_s;
      ++summary.frames;
    }
    if (summary.frames == 0) {
      throw std::runtime_error(where + ": no depth frame on " + o.depth_topic + " has a pose " + o.world_frame + " <- " +
                               o.pose_frame + " in the bag's TF (" + std::to_string(summary.skipped_no_pose) +
                               " without a pose, " + std::to_string(summary.skipped_bad_image) + " unusable)");
    }
    bag.close();
    return summary;
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(where + ": corrupt bag (" + std::string(e.what()) + ")");
  }
}

}  // namespace autoland::ros1
