// The report's example frames on hand-made inputs: which frames are chosen, where a best site is marked
// (and where not), the pictures' file names, and the ground truth's colours over a frame.
#include "examples.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace autoland::eval {
namespace {

using Chosen = std::set<std::pair<std::string, std::string>>;

io::FrameRecord frameAt(const std::string& id, double tilt_deg) {
  io::FrameRecord r;
  r.frame_id = id;
  r.tilt_deg = tilt_deg;
  return r;
}

TEST(Examples, TheLeastTiltedOfEachSceneFirstThenTheMostTilted) {
  const std::vector<std::pair<std::string, std::vector<io::FrameRecord>>> scenes = {
      {"a", {frameAt("a30", 30), frameAt("a0", 0), frameAt("a60", 60), frameAt("a0bis", 0), frameAt("a60bis", 60)}},
      {"empty", {}},
      {"b", {frameAt("b45", 45), frameAt("b15", 15)}},
  };
  EXPECT_TRUE(chooseExamples(scenes, 0).empty());
  EXPECT_EQ(chooseExamples(scenes, 1), (Chosen{{"a", "a0"}}));
  EXPECT_EQ(chooseExamples(scenes, 2), (Chosen{{"a", "a0"}, {"b", "b15"}})) << "every scene's least tilted before any most tilted";
  EXPECT_EQ(chooseExamples(scenes, 3), (Chosen{{"a", "a0"}, {"b", "b15"}, {"a", "a60"}})) << "ties go to the first in file order";
  EXPECT_EQ(chooseExamples(scenes, 10), (Chosen{{"a", "a0"}, {"b", "b15"}, {"a", "a60"}, {"b", "b45"}})) << "at most two per scene";
  // A scene of one frame (or one tilt) gives it once.
  EXPECT_EQ(chooseExamples({{"c", {frameAt("c0", 20)}}}, 3), (Chosen{{"c", "c0"}}));
}

TEST(Examples, TheBestSiteIsMarkedWhereTheTruePoseProjectsIt) {
  PinholeCamera camera;
  camera.width = 64;
  camera.height = 48;
  camera.fx = camera.fy = 40;
  camera.cx = 32;
  camera.cy = 24;
  // The camera 10 m above the origin looking straight down (its z along the world's -z).
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  T_W_C.translate(Eigen::Vector3d(0, 0, 10));
  T_W_C.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  Candidate site;
  site.p_W = Eigen::Vector3d(2.5, 0, 0);  // 10 px right of the centre at 10 m
  cv::Mat picture(camera.height, camera.width, CV_8UC3, cv::Scalar(255, 255, 255));
  markSite(picture, site, T_W_C, camera, 0.26, "mittal");
  EXPECT_NE(picture.at<cv::Vec3b>(24, 42), cv::Vec3b(255, 255, 255)) << "the cross at the site's pixel";
  EXPECT_EQ(picture.at<cv::Vec3b>(2, 2), cv::Vec3b(255, 255, 255)) << "nothing far from it";

  cv::Mat untouched(camera.height, camera.width, CV_8UC3, cv::Scalar(255, 255, 255));
  Candidate behind;
  behind.p_W = Eigen::Vector3d(0, 0, 20);  // above the camera
  Candidate outside;
  outside.p_W = Eigen::Vector3d(50, 0, 0);  // far off the picture
  markSite(untouched, behind, T_W_C, camera, 0.26, "mittal");
  markSite(untouched, outside, T_W_C, camera, 0.26, "mittal");
  EXPECT_EQ(cv::countNonZero(untouched.reshape(1) != 255), 0) << "no mark for a site behind the camera or off the picture";
}

TEST(Examples, TruthOverlayColoursAndPictureFiles) {
  const cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(100, 100, 100));
  cv::Mat mask = cv::Mat::zeros(2, 3, CV_8UC1), judged = cv::Mat::zeros(2, 3, CV_8UC1);
  mask.at<unsigned char>(0, 0) = 255;  // landable
  judged.at<unsigned char>(0, 0) = 255;
  judged.at<unsigned char>(0, 1) = 255;  // judged, not landable
  const cv::Mat o = truthOverlay(bgr, mask, judged);
  const cv::Vec3b landable = o.at<cv::Vec3b>(0, 0), unsafe = o.at<cv::Vec3b>(0, 1), unjudged = o.at<cv::Vec3b>(1, 2);
  EXPECT_GT(landable[1], landable[2]) << "landable is green";
  EXPECT_GT(unsafe[2], unsafe[1]) << "not landable is red";
  EXPECT_EQ(unjudged, cv::Vec3b(40, 40, 40)) << "not judged is grey";

  EXPECT_EQ(exampleDir("out/shards/shard-1-of-2", "city", "p00000_h15_t00_y000").generic_string(),
            "out/shards/shard-1-of-2/examples/city/p00000_h15_t00_y000");
  EXPECT_EQ(exampleMapPath("x", 11, 4).generic_string(), "x/entry11-map4.jpg");
  const std::vector<unsigned char> jpeg = encodeJpeg(cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 128, 255)), 32);
  ASSERT_GT(jpeg.size(), 4u);
  EXPECT_EQ(jpeg[0], 0xFF);
  EXPECT_EQ(jpeg[1], 0xD8) << "a JPEG";
}

}  // namespace
}  // namespace autoland::eval
