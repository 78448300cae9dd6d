#include <autoland/ros1/convert.hpp>
#include <autoland/ros1/play.hpp>

#include <autoland/io/dataset.hpp>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cmath>
#include <stdexcept>

namespace autoland::ros1 {

int playDataset(int argc, char** argv, const PlayOptions& o) {
  if (!(o.rate_hz > 0.0 && o.rate_hz <= 1000.0)) {
    throw std::invalid_argument("--rate " + std::to_string(o.rate_hz) + " (must be in (0, 1000] Hz)");
  }
  if (o.pose != "tf" && o.pose != "odometry") throw std::invalid_argument("--pose " + o.pose + " (expected tf or odometry)");
  const io::DatasetReader reader(o.dataset);  // IoError with one line when it is not a dataset
  const io::FrameSource source = io::FrameSource::parse(o.depth, "truth");
  reader.checkSource(source);
  const std::vector<std::string> scenes = o.scenes.empty() ? reader.info().scenes : o.scenes;
  for (const std::string& s : scenes) {
    if (std::find(reader.info().scenes.begin(), reader.info().scenes.end(), s) == reader.info().scenes.end()) {
      throw std::invalid_argument("--scene " + s + ": not in " + (o.dataset / "dataset.json").string());
    }
  }
  ros::init(argc, argv, "autoland_play", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  if (!ros::master::check()) {
    throw std::runtime_error("no ROS master at " + ros::master::getURI() + " (start roscore, or set ROS_MASTER_URI)");
  }
  ros::NodeHandle nh;
  ros::Publisher depth_pub = nh.advertise<sensor_msgs::Image>(o.depth_topic, 10);
  ros::Publisher info_pub = nh.advertise<sensor_msgs::CameraInfo>(o.info_topic, 10);
  ros::Publisher odom_pub;
  if (o.pose == "odometry") odom_pub = nh.advertise<nav_msgs::Odometry>(o.odom_topic, 10);
  tf2_ros::TransformBroadcaster tf;
  const ros::WallTime wait_until = ros::WallTime::now() + ros::WallDuration(o.wait_s);
  while (o.wait_s > 0 && depth_pub.getNumSubscribers() == 0 && ros::WallTime::now() < wait_until && ros::ok()) {
    ros::WallDuration(0.05).sleep();
  }
  if (o.wait_s > 0 && depth_pub.getNumSubscribers() == 0) {
    ROS_WARN("autoland ros play: no subscriber to %s after %.1f s; publishing anyway", depth_pub.getTopic().c_str(), o.wait_s);
  }
  ros::WallDuration(0.2).sleep();  // let the subscribers' connections to camera_info and /tf settle too
  const ros::Time start = ros::Time::now();
  const ros::WallTime wall_start = ros::WallTime::now();
  int n = 0;
  for (const std::string& scene : scenes) {
    for (const io::FrameRecord& f : reader.frames(scene)) {
      if (!ros::ok() || (o.max_frames > 0 && n >= o.max_frames)) break;
      const DetectorFrame frame = reader.loadFrame(scene, f, source);
      const ros::Time stamp = start + ros::Duration(n / o.rate_hz);
      if (o.pose == "tf") {
        geometry_msgs::TransformStamped t;
        t.header.stamp = stamp;
        t.header.frame_id = o.world_frame;
        t.child_frame_id = o.camera_frame;
        t.transform = transformFromIsometry(frame.T_W_C);
        tf.sendTransform(t);
      } else {
        nav_msgs::Odometry odom;
        odom.header.stamp = stamp;
        odom.header.frame_id = o.world_frame;
        odom.child_frame_id = o.camera_frame;
        odom.pose.pose = poseFromIsometry(frame.T_W_C);
        odom_pub.publish(odom);
      }
      info_pub.publish(infoFromCamera(frame.camera, o.camera_frame, stamp));
      depth_pub.publish(imageFromDepth(frame.depth_m, o.camera_frame, stamp));
      ++n;
      const ros::WallTime next = wall_start + ros::WallDuration(n / o.rate_hz);
      const ros::WallDuration left = next - ros::WallTime::now();
      if (left > ros::WallDuration(0)) left.sleep();
    }
  }
  ros::WallDuration(0.5).sleep();  // the last messages leave before the connections close
  ros::shutdown();
  return n;
}

}  // namespace autoland::ros1
