// The jobs as library calls: the analytic dataset (read back by io's reader exactly) and detect's sites.json.
#include <autoland/base/files.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/hash.hpp>
#include <autoland/jobs/analytic.hpp>
#include <autoland/jobs/detect.hpp>
#include <autoland/sim/analytic_world.hpp>
#include <autoland/testing/scratch.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace autoland::jobs {
namespace {

namespace fs = std::filesystem;
using io::DatasetReader;
using io::FrameRecord;
using io::makeFrameId;
using io::sha256OfFile;

fs::path scratch(const std::string& name) { return testing::scratchDir("jobs_test", name); }

TEST(Dataset, AnalyticDatasetRoundTripsExactly) {
  const fs::path root = scratch("ramps");
  AnalyticDatasetJob job;
  job.world = "ramps";
  job.out = root;
  const int n = writeAnalyticDataset(job);
  ASSERT_EQ(n, 4);
  const DatasetReader reader(root);
  ASSERT_EQ(reader.info().scenes.size(), 1u);
  const std::string scene = reader.info().scenes[0];
  EXPECT_EQ(reader.info().camera, PinholeCamera::defaultCamera());
  const auto frames = reader.frames(scene);
  ASSERT_EQ(frames.size(), 4u);
  const sim::AnalyticWorld world = sim::AnalyticWorld::named("ramps", 1);
  for (const FrameRecord& f : frames) {
    for (const char* m : {"rgb", "depth", "depth_png", "normals", "semantic"}) {
      ASSERT_TRUE(f.files.count(m)) << m;
      const fs::path p = reader.sceneDir(scene) / f.files.at(m).path;
      EXPECT_EQ(fs::file_size(p), f.files.at(m).bytes);
      EXPECT_EQ(sha256OfFile(p), f.files.at(m).sha256);
    }
    const cv::Mat depth = reader.loadDepth(scene, f);
    const FrameImages view = world.render(reader.info().camera, f.T_W_C);
    // PXR24 keeps 15 of float32's 23 mantissa bits: a relative error of at most 2^-16.
    for (int v = 0; v < depth.rows; ++v) {
      for (int u = 0; u < depth.cols; ++u) {
        ASSERT_LE(std::fabs(depth.at<float>(v, u) - view.depth_m.at<float>(v, u)), std::ldexp(view.depth_m.at<float>(v, u), -16))
            << "EXR depth within PXR24's rounding at " << u << "," << v;
      }
    }
    // The pose in the file is the mount's pose.
    const Eigen::Isometry3d T = cameraPoseFromMount({f.x_m, f.y_m, f.height_m}, degToRad(f.tilt_deg), degToRad(f.pan_deg));
    EXPECT_TRUE(T.matrix().isApprox(f.T_W_C.matrix(), 1e-12));
    EXPECT_EQ(f.frame_id, makeFrameId(f.position, f.height_m, f.tilt_deg, f.pan_deg));
  }
  // The PNG copy is millimetres.
  FrameRecord png_only = frames[0];
  png_only.files.erase("depth");
  const cv::Mat mm = reader.loadDepth(scene, png_only);
  const cv::Mat exact = reader.loadDepth(scene, frames[0]);
  double z_max = 0;
  cv::minMaxLoc(exact, nullptr, &z_max);
  EXPECT_LE(cv::norm(mm, exact, cv::NORM_INF), 0.0005 + std::ldexp(z_max, -16) + 1e-6);  // + PXR24's rounding of the EXR
  // poses.txt has one line per frame.
  std::ifstream poses(reader.sceneDir(scene) / "poses.txt");
  int lines = 0;
  for (std::string l; std::getline(poses, l);) ++lines;
  EXPECT_EQ(lines, 4);
}

TEST(Dataset, SameWorldAndSeedGiveTheSameBytes) {
  AnalyticDatasetJob a, b;
  a.world = b.world = "flat-roof";
  a.out = scratch("det_a");
  b.out = scratch("det_b");
  writeAnalyticDataset(a);
  writeAnalyticDataset(b);
  EXPECT_EQ(readTextFile(a.out / "analytic-flat-roof" / "frames.jsonl"),
            readTextFile(b.out / "analytic-flat-roof" / "frames.jsonl"));
  AnalyticDatasetJob c = a;
  c.seed = 2;
  c.out = scratch("det_c");
  writeAnalyticDataset(c);
  EXPECT_NE(readTextFile(a.out / "analytic-flat-roof" / "frames.jsonl"),
            readTextFile(c.out / "analytic-flat-roof" / "frames.jsonl"));
}

TEST(DetectJob, WritesSitesJsonWithTheConventionsKeys) {
  const fs::path root = scratch("flat");
  AnalyticDatasetJob job;
  job.world = "flat-roof";
  job.out = root;
  writeAnalyticDataset(job);
  DetectJob d;
  d.dataset = root;
  d.out = scratch("flat_out");
  d.remote_station_W = Eigen::Vector3d(0, 0, 0);
  const auto summaries = runDetectJob(d);
  ASSERT_EQ(summaries.size(), 1u);
  const auto j = nlohmann::json::parse(readTextFile(summaries[0].sites_json));
  EXPECT_EQ(j.at("method"), "mittal");
  EXPECT_EQ(j.at("params").at("c2"), 0.4);
  EXPECT_EQ(j.at("source").at("depth"), "truth");  // what the detector was given
  EXPECT_EQ(j.at("source").at("pose"), "truth");
  EXPECT_EQ(j.at("frames").size(), 5u);
  ASSERT_FALSE(j.at("clusters").empty());
  double prev = 2.0;
  for (const auto& c : j.at("clusters")) {
    EXPECT_LE(c.at("score").get<double>(), prev);
    prev = c.at("score").get<double>();
    EXPECT_EQ(c.at("p_W").size(), 3u);
    EXPECT_FALSE(c.at("members").empty());
  }
  for (const auto& f : j.at("frames")) {
    for (const auto& c : f.at("candidates")) {
      EXPECT_GE(c.at("score").get<double>(), 0.0);
      EXPECT_LE(c.at("score").get<double>(), 1.0);
    }
  }
  // The best cluster is the roof top.
  EXPECT_NEAR(j.at("clusters")[0].at("p_W")[2].get<double>(), 6.0, 0.01);
  EXPECT_FALSE(j.at("selection").at("lost_link").at("site").is_null());
  EXPECT_EQ(j.at("sites").size(), summaries[0].sites);
}

}  // namespace
}  // namespace autoland::jobs
