#include "frame_recorder.hpp"
#include "small_world.hpp"

#include <autoland/core/pose.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace autoland::mission {
namespace {

nlohmann::json readJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Two frames of an analytic world as the flight records them (the rendered images, the pair's right image and its
// stereo depth), read back by the dataset reader: dataset.json with the mission's description, frames.jsonl with both
// frames, their poses and their depth.
TEST(MissionFrameRecorder, WritesADatasetTheReaderReadsWithTheStereoRig) {
  MissionJob job;
  job.depth = "stereo";
  job.seed = 7;
  const Sensors sensors(job);
  const std::filesystem::path root = missionScratch("recorder") / "frames";
  sim::AnalyticWorld world;
  world.addGround(0.0, SemanticClass::kTerrain);
  world.addBox({-2, -2, 0}, {2, 2, 3}, SemanticClass::kHouses);
  std::vector<io::FrameRecord> written;
  {
    FrameRecorder recorder(root, sensors.cam.camera, framesDescription(job, "nbv", sensors), "small", "{\"format\": \"x\"}");
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d p(-4.0 + 3.0 * k, 1.0, 9.0);
      const Eigen::Isometry3d T_W_C = sensors.cam.pose(p, 0.5 * k);
      FrameImages img = world.render(sensors.cam.camera, T_W_C);
      img.rgb = sim::shadeView(img, T_W_C.linear());
      img.rgb_right = img.rgb;
      img.depth_stereo_m = img.depth_m.clone();
      written.push_back(io::viewRecord(k, p.x(), p.y(), p.z(), job.mount_tilt_deg, radToDeg(0.5 * k), T_W_C));
      recorder.record(written.back(), img);
    }
  }
  const io::DatasetReader reader(root);
  EXPECT_EQ(reader.info().generator, "autoland mission");
  EXPECT_EQ(reader.info().scenes, std::vector<std::string>{"small"});
  EXPECT_EQ(reader.info().camera.width, sensors.cam.camera.width);
  EXPECT_EQ(reader.info().stereo, "sgbm");
  EXPECT_DOUBLE_EQ(reader.info().baseline_m, sensors.rig.baseline_m);
  EXPECT_DOUBLE_EQ(reader.info().stereo_sigma_d_px, sensor::StereoModel::forSettings(sensors.sgbm).sigma_d_px);
  EXPECT_NO_THROW(reader.checkSource(io::FrameSource::parse("stereo", "truth")));
  const nlohmann::json j = readJson(root / "dataset.json");
  EXPECT_EQ(j["mission"]["strategy"], "nbv");
  EXPECT_EQ(j["mission"]["seed"], 7);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["stereo"]["sgbm"]["num_disparities"], sensors.sgbm.num_disparities);
  const std::vector<io::FrameRecord> frames = reader.frames("small");
  ASSERT_EQ(frames.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(frames[k].frame_id, written[k].frame_id);
    EXPECT_TRUE(frames[k].T_W_C.isApprox(written[k].T_W_C, 1e-9));
    EXPECT_NEAR(frames[k].pan_deg, written[k].pan_deg, 1e-9);
    const cv::Mat depth = reader.loadDepth("small", frames[k]);
    const cv::Mat truth = world.render(sensors.cam.camera, written[k].T_W_C).depth_m;
    EXPECT_LE(cv::norm(depth, truth, cv::NORM_INF), 1e-3);  // PXR24: 0.5 mm at 30 m
    EXPECT_FALSE(reader.loadStereoDepth("small", frames[k]).empty());
  }
}

// With the rendered depth the description has no rig and "stereo" says none; the reader sees no stereo depth.
TEST(MissionFrameRecorder, DescribesTruthDepthWithoutARig) {
  MissionJob job;
  const Sensors sensors(job);
  const nlohmann::ordered_json d = framesDescription(job, "lawnmower", sensors);
  EXPECT_EQ(d.dump(), "{\"mission\":{\"strategy\":\"lawnmower\",\"seed\":1,\"rate_hz\":2.0,\"mount_tilt_deg\":30.0},\"seed\":1,"
                      "\"stereo\":{\"method\":\"none\"}}");
  const std::filesystem::path root = missionScratch("recorder-truth") / "frames";
  { FrameRecorder recorder(root, sensors.cam.camera, d, "small", "{}"); }
  const io::DatasetReader reader(root);
  EXPECT_EQ(reader.info().stereo, "");
  EXPECT_EQ(reader.info().baseline_m, 0.0);
  EXPECT_TRUE(reader.frames("small").empty());
  EXPECT_THROW(reader.checkSource(io::FrameSource::parse("stereo", "truth")), IoError);
}

}  // namespace
}  // namespace autoland::mission
