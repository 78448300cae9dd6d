#include "frame_recorder.hpp"
#include "small_world.hpp"

#include <autoland/core/pose.hpp>
#include <autoland/datasets/render_job.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/scenes/scene.hpp>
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
    FrameRecorder recorder(root, sensors.cam.camera, framesSensor(sensors), framesDescription(job, "nbv"), "small",
                           "{\"format\": \"x\"}");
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
  EXPECT_EQ(reader.info().sensor.stereo, "sgbm");
  EXPECT_DOUBLE_EQ(reader.info().sensor.baseline_m(), sensors.rig.baseline_m);
  EXPECT_DOUBLE_EQ(reader.info().sensor.model.sigma_d_px, sensor::StereoModel::forSettings(sensors.sgbm).sigma_d_px);
  EXPECT_EQ(reader.info().sensor, framesSensor(sensors));  // every parameter read back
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
  const nlohmann::ordered_json d = framesDescription(job, "lawnmower");
  EXPECT_EQ(d.dump(), "{\"mission\":{\"strategy\":\"lawnmower\",\"seed\":1,\"rate_hz\":2.0,\"mount_tilt_deg\":30.0},\"seed\":1}");
  EXPECT_EQ(framesSensor(sensors), io::SensorDescription{});
  const std::filesystem::path root = missionScratch("recorder-truth") / "frames";
  { FrameRecorder recorder(root, sensors.cam.camera, framesSensor(sensors), d, "small", "{}"); }
  const io::DatasetReader reader(root);
  EXPECT_FALSE(reader.info().sensor.hasStereo());
  EXPECT_EQ(reader.info().sensor.baseline_m(), 0.0);
  EXPECT_EQ(readJson(root / "dataset.json")["stereo"], nlohmann::json::parse(R"({"method": "none"})"));
  EXPECT_TRUE(reader.frames("small").empty());
  EXPECT_THROW(reader.checkSource(io::FrameSource::parse("stereo", "truth")), IoError);
}

// A render and the mission's saved frames with the same stereo settings (the default rig and camera, a nearest range
// of 2 m) describe their sensor identically; only the render, which has a sweep, adds the disparity at its largest
// height.
TEST(MissionFrameRecorder, DescribesTheSensorAsARenderWithTheSameSettings) {
  const std::filesystem::path dir = missionScratch("recorder-vs-render");
  scenes::SceneParams params = scenes::SceneParams::forPreset("test-flat");
  scenes::writeScene(scenes::generateScene(params), dir / "scene");
  datasets::RenderJob render;
  render.scene_dir = dir / "scene";
  render.out = dir / "rendered";
  render.positions = 1;
  render.stereo = "sgbm";
  render.clearance_m = Sensors::kNearestM;
  render.pose_estimates = false;
  datasets::runRenderJob(render);
  io::SensorDescription rendered = io::DatasetReader(render.out).info().sensor;
  ASSERT_TRUE(rendered.disparity_at_max_height_px.has_value());
  rendered.disparity_at_max_height_px.reset();

  MissionJob job;
  job.depth = "stereo";
  const Sensors sensors(job);
  { FrameRecorder recorder(dir / "frames", sensors.cam.camera, framesSensor(sensors), framesDescription(job, "nbv"), "s", "{}"); }
  const io::SensorDescription saved = io::DatasetReader(dir / "frames").info().sensor;
  EXPECT_EQ(saved, rendered);
  EXPECT_EQ(saved.sgbm.uniqueness_ratio, sensor::SgbmSettings{}.uniqueness_ratio);  // the keys the mission had left out
  EXPECT_EQ(saved.model.sigma_d_by_texture, sensor::StereoModel{}.sigma_d_by_texture);
}

}  // namespace
}  // namespace autoland::mission
