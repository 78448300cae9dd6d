#include <autoland/ros1/convert.hpp>
#include <autoland/ros1/node.hpp>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <message_filters/subscriber.h>
#include <message_filters/time_synchronizer.h>
#include <nav_msgs/Odometry.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <vector>

namespace autoland::ros1 {

namespace {

template <class T>
bool getParam(const ros::NodeHandle& nh, const std::string& name, T& value) {
  if (!nh.hasParam(name)) return false;
  if (!nh.getParam(name, value)) {
    throw std::invalid_argument("~" + name + " has the wrong type");
  }
  return true;
}

double getNumber(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  if (!nh.hasParam(name)) return fallback;
  double d = 0;
  int i = 0;
  if (nh.getParam(name, d)) return d;
  if (nh.getParam(name, i)) return i;
  throw std::invalid_argument("~" + name + " must be a number");
}

std::vector<double> getNumbers(const ros::NodeHandle& nh, const std::string& name, std::size_t count) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(name, v)) return {};
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || static_cast<std::size_t>(v.size()) != count) {
    throw std::invalid_argument("~" + name + " must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (int k = 0; k < v.size(); ++k) {
    if (v[k].getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      out.push_back(static_cast<double>(v[k]));
    } else if (v[k].getType() == XmlRpc::XmlRpcValue::TypeInt) {
      out.push_back(static_cast<int>(v[k]));
    } else {
      throw std::invalid_argument("~" + name + " must be a list of " + std::to_string(count) + " numbers");
    }
  }
  return out;
}

}  // namespace

NodeConfig readNodeConfig(const ros::NodeHandle& nh) {
  NodeConfig c;
  std::string situation = "planned", preset;
  getParam(nh, "situation", situation);
  c.stream.situation = situationFromName(situation);
  getParam(nh, "preset", preset);
  if (preset.empty()) preset = c.stream.situation == LandingSituation::kLowBattery ? "emergency" : "sim";
  c.params = MittalParams::preset(preset);
  const std::vector<double> w = getNumbers(nh, "weights", 4);
  for (std::size_t k = 0; k < w.size(); ++k) c.params.set("c" + std::to_string(k + 1), w[k]);
  if (nh.hasParam("threshold")) c.params.set("threshold", getNumber(nh, "threshold", 0));
  if (nh.hasParam("uav_radius")) c.params.set("uav_radius_m", getNumber(nh, "uav_radius", 0));
  XmlRpc::XmlRpcValue extra;
  if (nh.getParam("params", extra)) {
    if (extra.getType() != XmlRpc::XmlRpcValue::TypeStruct) throw std::invalid_argument("~params must be a map NAME: VALUE");
    for (auto& kv : extra) {
      const XmlRpc::XmlRpcValue& value = kv.second;
      double d = 0;
      if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
        d = static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(value));
      } else if (value.getType() == XmlRpc::XmlRpcValue::TypeInt) {
        d = static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(value));
      } else if (value.getType() == XmlRpc::XmlRpcValue::TypeBoolean) {
        d = static_cast<bool>(const_cast<XmlRpc::XmlRpcValue&>(value)) ? 1 : 0;
      } else {
        throw std::invalid_argument("~params/" + kv.first + " must be a number");
      }
      c.params.set(kv.first, d);
    }
  }
  c.params.validate();
  const std::vector<double> station = getNumbers(nh, "remote_station", 3);
  if (c.stream.situation == LandingSituation::kLostLink && station.empty()) {
    throw std::invalid_argument("~situation lost-link needs ~remote_station [x, y, z]");
  }
  if (!station.empty()) c.stream.remote_station_W = Eigen::Vector3d(station[0], station[1], station[2]);
  getParam(nh, "pose_source", c.pose_source);
  if (c.pose_source != "tf" && c.pose_source != "odometry") {
    throw std::invalid_argument("~pose_source is '" + c.pose_source + "' (expected tf or odometry)");
  }
  getParam(nh, "world_frame", c.world_frame);
  if (c.world_frame.empty()) throw std::invalid_argument("~world_frame is empty");
  const double queue = getNumber(nh, "queue_size", c.queue_size);
  if (!(queue >= 1 && queue <= 1000)) throw std::invalid_argument("~queue_size = " + std::to_string(queue) + " (1 to 1000)");
  c.queue_size = static_cast<int>(queue);
  c.tf_timeout_s = getNumber(nh, "tf_timeout", c.tf_timeout_s);
  if (!(c.tf_timeout_s >= 0 && c.tf_timeout_s <= 60)) throw std::invalid_argument("~tf_timeout must be 0 to 60 s");
  const double capacity = getNumber(nh, "site_capacity", static_cast<double>(c.stream.site_capacity));
  if (!(capacity >= 1 && capacity <= 1e8)) throw std::invalid_argument("~site_capacity = " + std::to_string(capacity));
  c.stream.site_capacity = static_cast<std::size_t>(capacity);
  c.stream.eviction_cell_m = getNumber(nh, "eviction_cell", c.stream.eviction_cell_m);
  getParam(nh, "terrain_map", c.stream.terrain_map);
  c.stream.map_depth_outliers = true;  // a stereo camera's depth, unless the parameter says otherwise
  getParam(nh, "depth_outliers", c.stream.map_depth_outliers);
  c.stream.map_sites.c1 = c.params.c1;
  c.stream.map_sites.c2 = c.params.c2;
  c.stream.map_sites.c3 = c.params.c3;
  c.stream.map_sites.c4 = c.params.c4;
  c.stream.validate(c.params);
  return c;
}

void scoreColour(double score, double threshold, float* r, float* g, float* b) {
  double f = threshold < 1.0 ? (score - threshold) / (1.0 - threshold) : 1.0;
  f = std::min(1.0, std::max(0.0, f));
  *r = static_cast<float>(1.0 - f);
  *g = static_cast<float>(f);
  *b = 0.0f;
}

double scoreFromColour(float g, double threshold) { return threshold + static_cast<double>(g) * (1.0 - threshold); }

struct DetectorNode::Impl {
  Impl(ros::NodeHandle nh_in, ros::NodeHandle pnh_in, const NodeConfig& c)
      : nh(nh_in), pnh(pnh_in), config(c), stream(c.params, c.stream), tf_listener(tf_buffer) {
    candidates_pub = pnh.advertise<geometry_msgs::PoseArray>("candidates", 10);
    clusters_pub = pnh.advertise<visualization_msgs::MarkerArray>("clusters", 10);
    site_pub = pnh.advertise<geometry_msgs::PoseStamped>("site", 10);
    timing_pub = pnh.advertise<diagnostic_msgs::DiagnosticArray>("timing", 10);
    if (c.stream.terrain_map) {
      landability_pub = pnh.advertise<nav_msgs::OccupancyGrid>("terrain_landability", 2);
      heights_pub = pnh.advertise<sensor_msgs::PointCloud2>("terrain_heights", 2);
    }
    depth_sub.subscribe(nh, "depth", static_cast<std::uint32_t>(c.queue_size));
    info_sub.subscribe(nh, "camera_info", static_cast<std::uint32_t>(c.queue_size));
    if (c.pose_source == "odometry") {
      odom_sub.subscribe(nh, "odom", static_cast<std::uint32_t>(c.queue_size));
      sync3 = std::make_unique<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo, nav_msgs::Odometry>>(
          depth_sub, info_sub, odom_sub, static_cast<std::uint32_t>(c.queue_size));
      sync3->registerCallback(&Impl::onOdometryFrame, this);
    } else {
      sync2 = std::make_unique<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo>>(
          depth_sub, info_sub, static_cast<std::uint32_t>(c.queue_size));
      sync2->registerCallback(&Impl::onTfFrame, this);
    }
    ROS_INFO("autoland_detector: threshold %.3f, situation %s, pose from %s in '%s', site capacity %zu%s",
             c.params.threshold, situationName(c.stream.situation), c.pose_source == "tf" ? "TF" : "odometry",
             c.world_frame.c_str(), c.stream.site_capacity, c.stream.terrain_map ? ", terrain map" : "");
  }

  void onTfFrame(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::CameraInfoConstPtr& info) {
    Eigen::Isometry3d T_W_C;
    try {
      const geometry_msgs::TransformStamped t = tf_buffer.lookupTransform(
          config.world_frame, depth->header.frame_id, depth->header.stamp, ros::Duration(config.tf_timeout_s));
      T_W_C = isometryFromTransform(t.transform);
    } catch (const std::exception& e) {
      ++skipped;
      ROS_WARN_THROTTLE(5.0, "autoland_detector: no pose for the frame at %.6f s: %s (%zu frames skipped)",
                        depth->header.stamp.toSec(), e.what(), skipped);
      return;
    }
    process(*depth, *info, T_W_C);
  }

  void onOdometryFrame(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::CameraInfoConstPtr& info,
                       const nav_msgs::OdometryConstPtr& odom) {
    Eigen::Isometry3d T_W_C;
    try {
      T_W_C = isometryFromPose(odom->pose.pose);
    } catch (const std::exception& e) {
      ++skipped;
      ROS_WARN_THROTTLE(5.0, "autoland_detector: odometry at %.6f s: %s", odom->header.stamp.toSec(), e.what());
      return;
    }
    process(*depth, *info, T_W_C);
  }

  void process(const sensor_msgs::Image& depth_msg, const sensor_msgs::CameraInfo& info, const Eigen::Isometry3d& T_W_C) {
    const ros::Time stamp = depth_msg.header.stamp;
    try {
      const PinholeCamera camera = cameraFromInfo(info);
      depth = depthFromImage(depth_msg);
      stream.process(depth, camera, T_W_C, stamp.toSec());
    } catch (const std::exception& e) {
      ++skipped;
      ROS_WARN_THROTTLE(5.0, "autoland_detector: frame at %.6f s skipped: %s", stamp.toSec(), e.what());
      return;
    }
    publish(stamp);
  }

  void publish(const ros::Time& stamp) {
    const StreamFrameStats& s = stream.last();
    geometry_msgs::PoseArray candidates;
    candidates.header.frame_id = config.world_frame;
    candidates.header.stamp = stamp;
    for (const Candidate& c : stream.candidates()) {
      geometry_msgs::Pose p;
      p.position.x = c.p_W.x();
      p.position.y = c.p_W.y();
      p.position.z = c.p_W.z();
      p.orientation.w = 1.0;
      candidates.poses.push_back(p);
    }
    candidates_pub.publish(candidates);

    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker clear;
    clear.header = candidates.header;
    clear.ns = "autoland_clusters";
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.markers.push_back(clear);
    const double diameter = 2.0 * stream.params().uav_radius_m;
    int id = 0;
    for (const Cluster& c : stream.clusters()) {
      visualization_msgs::Marker m;
      m.header = candidates.header;
      m.ns = "autoland_clusters";
      m.id = id++;
      m.type = visualization_msgs::Marker::SPHERE;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.position.x = c.p_W.x();
      m.pose.position.y = c.p_W.y();
      m.pose.position.z = c.p_W.z();
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = m.scale.z = diameter;
      scoreColour(c.score, safeScore(), &m.color.r, &m.color.g, &m.color.b);
      m.color.a = 0.8f;
      char text[64];
      std::snprintf(text, sizeof(text), "%.17g %zu", c.score, c.members.size());
      m.text = text;  // score and member count, for tools that read the markers
      markers.markers.push_back(m);
    }
    clusters_pub.publish(markers);

    if (const Cluster* site = stream.selected()) {
      geometry_msgs::PoseStamped p;
      p.header = candidates.header;
      p.pose.position.x = site->p_W.x();
      p.pose.position.y = site->p_W.y();
      p.pose.position.z = site->p_W.z();
      p.pose.orientation.w = 1.0;
      site_pub.publish(p);
    }

    if (const TerrainMap* map = stream.terrainMap()) {
      if (landability_pub.getNumSubscribers() > 0) {
        landability_pub.publish(landabilityGrid(*map, stream.terrainJudged(), config.stream.map_sites.stride_cells, config.world_frame, stamp));
      }
      if (heights_pub.getNumSubscribers() > 0) heights_pub.publish(heightCloud(*map, config.world_frame, stamp));
    }

    diagnostic_msgs::DiagnosticArray diag;
    diag.header.stamp = stamp;
    diagnostic_msgs::DiagnosticStatus status;
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.name = "autoland_detector: frame";
    status.message = s.compacted ? "site list compacted" : "ok";
    const auto kv = [&status](const std::string& k, double v) {
      diagnostic_msgs::KeyValue x;
      x.key = k;
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.6g", v);
      x.value = buf;
      status.values.push_back(x);
    };
    kv("frame", static_cast<double>(s.frame_index));
    kv("detect_ms", s.detect_ms);
    kv("update_ms", s.update_ms);
    kv("valid_pixels", s.valid_pixels);
    kv("candidates", static_cast<double>(s.candidates));
    kv("new_sites", static_cast<double>(s.new_sites));
    kv("sites", static_cast<double>(stream.sites().size()));
    kv("clusters", static_cast<double>(stream.clusters().size()));
    kv("skipped_frames", static_cast<double>(skipped));
    diag.status.push_back(status);
    timing_pub.publish(diag);
  }

  ros::NodeHandle nh, pnh;
  NodeConfig config;
  LandingSiteStream stream;
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener;
  message_filters::Subscriber<sensor_msgs::Image> depth_sub;
  message_filters::Subscriber<sensor_msgs::CameraInfo> info_sub;
  message_filters::Subscriber<nav_msgs::Odometry> odom_sub;
  std::unique_ptr<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo>> sync2;
  std::unique_ptr<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo, nav_msgs::Odometry>> sync3;
  // The score a site needs to be called safe: the threshold, or the terrain map's resolved-safe line.
  double safeScore() const { return config.stream.terrain_map ? kTerrainSafeScore : stream.params().threshold; }

  ros::Publisher candidates_pub, clusters_pub, site_pub, timing_pub, landability_pub, heights_pub;
  cv::Mat depth;
  std::size_t skipped = 0;
};

DetectorNode::DetectorNode(ros::NodeHandle nh, ros::NodeHandle private_nh, const NodeConfig& config)
    : impl_(std::make_unique<Impl>(nh, private_nh, config)) {}
DetectorNode::~DetectorNode() = default;

}  // namespace autoland::ros1
