#include <autoland/ros1/convert.hpp>

#include <sensor_msgs/point_cloud2_iterator.h>

#include <autoland/core/pose.hpp>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace autoland::ros1 {

cv::Mat depthFromImage(const sensor_msgs::Image& image) {
  const std::string who = "depth image";
  if (image.width == 0 || image.height == 0) throw std::invalid_argument(who + ": empty (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
  if (image.is_bigendian) throw std::invalid_argument(who + ": big-endian data is not supported");
  std::size_t bytes_per_pixel = 0;
  if (image.encoding == "32FC1") {
    bytes_per_pixel = 4;
  } else if (image.encoding == "16UC1" || image.encoding == "mono16") {
    bytes_per_pixel = 2;
  } else {
    throw std::invalid_argument(who + ": encoding '" + image.encoding + "' (expected 32FC1 in metres or 16UC1 in millimetres)");
  }
  if (image.step < image.width * bytes_per_pixel || image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    throw std::invalid_argument(who + ": step " + std::to_string(image.step) + " and " + std::to_string(image.data.size()) +
                                " bytes do not hold " + std::to_string(image.width) + "x" + std::to_string(image.height) + " " +
                                image.encoding);
  }
  cv::Mat out(static_cast<int>(image.height), static_cast<int>(image.width), CV_32FC1);
  for (int v = 0; v < out.rows; ++v) {
    const unsigned char* row = image.data.data() + static_cast<std::size_t>(v) * image.step;
    float* o = out.ptr<float>(v);
    if (bytes_per_pixel == 4) {
      std::memcpy(o, row, static_cast<std::size_t>(out.cols) * 4);
    } else {
      for (int u = 0; u < out.cols; ++u) {
        std::uint16_t mm;
        std::memcpy(&mm, row + 2 * u, 2);
        o[u] = mm == 0 ? 0.0f : static_cast<float>(mm) * 0.001f;
      }
    }
  }
  return out;
}

sensor_msgs::Image imageFromDepth(const cv::Mat& depth_m, const std::string& frame_id, const ros::Time& stamp) {
  if (depth_m.type() != CV_32FC1) throw std::invalid_argument("imageFromDepth: depth must be CV_32FC1");
  sensor_msgs::Image im;
  im.header.frame_id = frame_id;
  im.header.stamp = stamp;
  im.height = static_cast<std::uint32_t>(depth_m.rows);
  im.width = static_cast<std::uint32_t>(depth_m.cols);
  im.encoding = "32FC1";
  im.is_bigendian = 0;
  im.step = im.width * 4;
  im.data.resize(static_cast<std::size_t>(im.step) * im.height);
  for (int v = 0; v < depth_m.rows; ++v) {
    std::memcpy(im.data.data() + static_cast<std::size_t>(v) * im.step, depth_m.ptr<float>(v), im.step);
  }
  return im;
}

PinholeCamera cameraFromInfo(const sensor_msgs::CameraInfo& info) {
  PinholeCamera c;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  c.fx = info.K[0];
  c.fy = info.K[4];
  c.cx = info.K[2];
  c.cy = info.K[5];
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("camera_info: ") + e.what());
  }
  return c;
}

sensor_msgs::CameraInfo infoFromCamera(const PinholeCamera& camera, const std::string& frame_id, const ros::Time& stamp) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = frame_id;
  info.header.stamp = stamp;
  info.width = static_cast<std::uint32_t>(camera.width);
  info.height = static_cast<std::uint32_t>(camera.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
  return info;
}

namespace {

Eigen::Isometry3d isometry(double x, double y, double z, double qx, double qy, double qz, double qw, const char* who) {
  Eigen::Quaterniond q(qw, qx, qy, qz);
  const double n = q.norm();
  if (!std::isfinite(n) || std::fabs(n - 1.0) > 1e-3 || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    throw std::invalid_argument(std::string(who) + ": not a rigid transform (quaternion norm " + std::to_string(n) + ")");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace

Eigen::Isometry3d isometryFromTransform(const geometry_msgs::Transform& t) {
  return isometry(t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w,
                  "transform");
}

Eigen::Isometry3d isometryFromPose(const geometry_msgs::Pose& p) {
  return isometry(p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z,
                  p.orientation.w, "pose");
}

geometry_msgs::Transform transformFromIsometry(const Eigen::Isometry3d& T) {
  geometry_msgs::Transform t;
  const Eigen::Quaterniond q(T.linear());
  t.translation.x = T.translation().x();
  t.translation.y = T.translation().y();
  t.translation.z = T.translation().z();
  t.rotation.x = q.x();
  t.rotation.y = q.y();
  t.rotation.z = q.z();
  t.rotation.w = q.w();
  return t;
}

geometry_msgs::Pose poseFromIsometry(const Eigen::Isometry3d& T) {
  const geometry_msgs::Transform t = transformFromIsometry(T);
  geometry_msgs::Pose p;
  p.position.x = t.translation.x;
  p.position.y = t.translation.y;
  p.position.z = t.translation.z;
  p.orientation = t.rotation;
  return p;
}

void mountAngles(const Eigen::Isometry3d& T_W_C, double* tilt_deg, double* pan_deg) {
  const Eigen::Vector3d z_C = T_W_C.linear().col(2), x_C = T_W_C.linear().col(0);
  *tilt_deg = radToDeg(std::acos(std::max(-1.0, std::min(1.0, -z_C.z()))));
  double pan = radToDeg(std::atan2(x_C.x(), -x_C.y()));  // the image's x axis is the body's right
  if (pan < 0) pan += 360.0;
  if (pan >= 359.5) pan = 0.0;
  *pan_deg = pan;
}

nav_msgs::OccupancyGrid landabilityGrid(const TerrainMap& map, const std::vector<TerrainSite>& judged, int stride_cells,
                                        const std::string& frame_id, const ros::Time& stamp) {
  if (stride_cells < 1) throw std::invalid_argument("landabilityGrid: stride_cells must be at least 1");
  const double cell = map.params().cell_m, res = cell * stride_cells;
  const long n = (map.params().cells + stride_cells - 1) / stride_cells;
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = frame_id;
  g.header.stamp = stamp;
  g.info.map_load_time = stamp;
  g.info.resolution = static_cast<float>(res);
  g.info.width = static_cast<std::uint32_t>(n);
  g.info.height = static_cast<std::uint32_t>(n);
  const double x0 = map.firstColumn() * cell, y0 = map.firstRow() * cell;
  g.info.origin.position.x = x0;
  g.info.origin.position.y = y0;
  g.info.origin.orientation.w = 1.0;
  g.data.assign(static_cast<std::size_t>(n * n), -1);
  for (const TerrainSite& s : judged) {
    const long q = static_cast<long>(std::floor((s.p_W.x() - x0) / res)), r = static_cast<long>(std::floor((s.p_W.y() - y0) / res));
    if (q < 0 || r < 0 || q >= n || r >= n) continue;
    const std::int8_t v = s.state == SiteState::kResolvedSafe ? 0 : s.state == SiteState::kUnresolved ? 50 : 100;
    std::int8_t& cellv = g.data[static_cast<std::size_t>(r * n + q)];
    cellv = std::max(cellv, v);  // the worst of the sites in a grid cell
  }
  return g;
}

sensor_msgs::PointCloud2 heightCloud(const TerrainMap& map, const std::string& frame_id, const ros::Time& stamp) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = frame_id;
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier mod(cloud);
  mod.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z", 1,
                           sensor_msgs::PointField::FLOAT32, "variance", 1, sensor_msgs::PointField::FLOAT32);
  mod.resize(map.knownCells());
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"), var(cloud, "variance");
  const double cell = map.params().cell_m;
  const long n = map.params().cells;
  for (long r = 0; r < n; ++r) {
    for (long q = 0; q < n; ++q) {
      const long ix = map.firstColumn() + q, iy = map.firstRow() + r;
      const TerrainCell* c = map.cellAt(ix, iy);
      if (!c || !c->known()) continue;
      *x = static_cast<float>((ix + 0.5) * cell);
      *y = static_cast<float>((iy + 0.5) * cell);
      *z = c->height_m;
      *var = c->variance_m2;
      ++x;
      ++y;
      ++z;
      ++var;
    }
  }
  cloud.height = 1;
  cloud.is_dense = true;
  return cloud;
}

}  // namespace autoland::ros1
