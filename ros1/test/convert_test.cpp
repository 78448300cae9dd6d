// The ROS message conversions: depth encodings, intrinsics, poses, the mount angles of a pose, the colour of
// a score; the terrain map as an occupancy grid and a point cloud.
#include <autoland/core/pose.hpp>
#include <autoland/ros1/convert.hpp>
#include <autoland/ros1/node.hpp>

#include <sensor_msgs/point_cloud2_iterator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace autoland::ros1 {
namespace {

TEST(RosConvert, SixteenBitDepthIsMillimetresAndZeroIsNoMeasurement) {
  sensor_msgs::Image im;
  im.width = 3;
  im.height = 2;
  im.encoding = "16UC1";
  im.step = 8;  // padded rows
  im.data.assign(16, 0);
  const std::uint16_t values[6] = {1500, 0, 65535, 1, 2000, 3000};
  for (int v = 0; v < 2; ++v) std::memcpy(im.data.data() + v * 8, values + 3 * v, 6);
  const cv::Mat d = depthFromImage(im);
  ASSERT_EQ(d.type(), CV_32FC1);
  EXPECT_FLOAT_EQ(d.at<float>(0, 0), 1.5f);
  EXPECT_EQ(d.at<float>(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(d.at<float>(0, 2), 65.535f);
  EXPECT_FLOAT_EQ(d.at<float>(1, 2), 3.0f);
}

TEST(RosConvert, FloatDepthRoundTripsBitForBit) {
  cv::Mat d(4, 5, CV_32FC1);
  cv::randu(d, 0.5, 40.0);
  d.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
  const cv::Mat back = depthFromImage(imageFromDepth(d, "camera", ros::Time(3.0)));
  EXPECT_EQ(std::memcmp(back.data, d.data, d.total() * 4), 0);
}

TEST(RosConvert, BadImagesAreOneError) {
  sensor_msgs::Image im = imageFromDepth(cv::Mat(2, 2, CV_32FC1, cv::Scalar(1)), "c", ros::Time(1));
  sensor_msgs::Image bad = im;
  bad.encoding = "rgb8";
  EXPECT_THROW(depthFromImage(bad), std::invalid_argument);
  bad = im;
  bad.data.resize(3);
  EXPECT_THROW(depthFromImage(bad), std::invalid_argument);
  bad = im;
  bad.is_bigendian = 1;
  EXPECT_THROW(depthFromImage(bad), std::invalid_argument);
  bad = im;
  bad.width = 0;
  EXPECT_THROW(depthFromImage(bad), std::invalid_argument);
}

TEST(RosConvert, IntrinsicsRoundTripAndBadOnesAreRefused) {
  PinholeCamera c;
  c.width = 672;
  c.height = 376;
  c.fx = 338.5;
  c.fy = 339.25;
  c.cx = 335.0;
  c.cy = 190.5;
  EXPECT_EQ(cameraFromInfo(infoFromCamera(c, "cam", ros::Time(1))), c);
  sensor_msgs::CameraInfo info = infoFromCamera(c, "cam", ros::Time(1));
  info.K[0] = 0;
  EXPECT_THROW(cameraFromInfo(info), std::invalid_argument);
  info = infoFromCamera(c, "cam", ros::Time(1));
  info.width = 0;
  EXPECT_THROW(cameraFromInfo(info), std::invalid_argument);
}

TEST(RosConvert, PosesRoundTripAndNonRigidOnesAreRefused) {
  const Eigen::Isometry3d T = cameraPoseFromMount({3, -4, 15}, degToRad(30), degToRad(110));
  const Eigen::Isometry3d back = isometryFromTransform(transformFromIsometry(T));
  EXPECT_LT((back.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((isometryFromPose(poseFromIsometry(T)).matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-14);
  geometry_msgs::Transform t = transformFromIsometry(T);
  t.rotation.w *= 3;
  EXPECT_THROW(isometryFromTransform(t), std::invalid_argument);
  t = transformFromIsometry(T);
  t.translation.x = std::nan("");
  EXPECT_THROW(isometryFromTransform(t), std::invalid_argument);
}

TEST(RosConvert, MountAnglesInvertTheMount) {
  for (double tilt : {0.0, 15.0, 30.0, 60.0}) {
    for (double pan : {0.0, 45.0, 90.0, 200.0, 315.0}) {
      double t = 0, p = 0;
      mountAngles(cameraPoseFromMount({0, 0, 10}, degToRad(tilt), degToRad(pan)), &t, &p);
      EXPECT_NEAR(t, tilt, 1e-9) << tilt << " " << pan;
      EXPECT_NEAR(p, pan, 1e-9) << tilt << " " << pan;
    }
  }
}

TEST(RosConvert, ScoreColourIsRedAtTheThresholdGreenAtOneAndInvertible) {
  float r, g, b;
  scoreColour(0.72, 0.72, &r, &g, &b);
  EXPECT_FLOAT_EQ(r, 1.0f);
  EXPECT_FLOAT_EQ(g, 0.0f);
  scoreColour(1.0, 0.72, &r, &g, &b);
  EXPECT_FLOAT_EQ(g, 1.0f);
  scoreColour(0.86, 0.72, &r, &g, &b);
  EXPECT_NEAR(scoreFromColour(g, 0.72), 0.86, 1e-7);
  scoreColour(0.1, 0.72, &r, &g, &b);  // below the threshold: clamped
  EXPECT_FLOAT_EQ(r, 1.0f);
}

}  // namespace
}  // namespace autoland::ros1

namespace autoland::ros1 {
namespace {

// A level ground 4 m under a nadir camera, fused into a 2 m map (40 cells of 5 cm).
TerrainMap rosGroundMap() {
  TerrainMapParams p;
  p.cells = 40;
  TerrainMap map(p);
  PinholeCamera cam;
  cam.width = 160;
  cam.height = 120;
  cam.fx = cam.fy = 80.0;
  cam.cx = 80.0;
  cam.cy = 60.0;
  const Eigen::Isometry3d T = cameraPoseFromMount({0.0, 0.0, 4.0}, 0.0, 0.0);
  map.recentre(0.0, 0.0);
  map.fuse(cv::Mat(cam.height, cam.width, CV_32FC1, cv::Scalar(4.0f)), cam, T, DepthNoise{});
  return map;
}

TEST(RosConvert, TheTerrainMapsLandabilityIsAnOccupancyGridOfItsSites) {
  const TerrainMap map = rosGroundMap();
  TerrainSiteFinder finder(TerrainSiteParams(), map.params().cell_m);
  std::vector<TerrainSite> sites;
  finder.find(map, {0.0, 0.0, 4.0}, sites);
  ASSERT_FALSE(finder.judged().empty());
  const nav_msgs::OccupancyGrid g = landabilityGrid(map, finder.judged(), 4, "world", ros::Time(5.0));
  EXPECT_EQ(g.header.frame_id, "world");
  EXPECT_EQ(g.info.width, 10u);
  EXPECT_EQ(g.info.height, 10u);
  EXPECT_FLOAT_EQ(g.info.resolution, 0.2f);
  EXPECT_NEAR(g.info.origin.position.x, map.firstColumn() * 0.05, 1e-9);
  ASSERT_EQ(g.data.size(), 100u);
  int safe = 0, unjudged = 0;
  for (const std::int8_t v : g.data) {
    safe += v == 0;
    unjudged += v == -1;
    EXPECT_TRUE(v == 0 || v == 50 || v == 100 || v == -1);
  }
  EXPECT_GT(safe, 0);      // level ground, seen exactly: resolved-safe in the middle
  EXPECT_GT(unjudged, 0);  // along the edge the footprint leaves the window: not judged
  EXPECT_THROW(landabilityGrid(map, finder.judged(), 0, "world", ros::Time(5.0)), std::invalid_argument);
}

TEST(RosConvert, TheTerrainMapsHeightsAreAPointCloudOfItsKnownCells) {
  const TerrainMap map = rosGroundMap();
  const sensor_msgs::PointCloud2 cloud = heightCloud(map, "world", ros::Time(5.0));
  EXPECT_EQ(cloud.width * cloud.height, map.knownCells());
  ASSERT_EQ(cloud.fields.size(), 4u);
  EXPECT_EQ(cloud.fields[3].name, "variance");
  sensor_msgs::PointCloud2ConstIterator<float> z(cloud, "z"), var(cloud, "variance");
  for (; z != z.end(); ++z, ++var) {
    EXPECT_NEAR(*z, 0.0f, 1e-4f);
    EXPECT_GT(*var, 0.0f);
  }
}

}  // namespace
}  // namespace autoland::ros1
