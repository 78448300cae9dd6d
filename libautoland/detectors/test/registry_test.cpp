// The registry as every build has it (mittal alone in the onboard build): creation by name with a preset and
// overrides, unknown names refused, the interface on a frame without a valid pixel.
#include <autoland/core/detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/testing/frames.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace autoland {
namespace {

using testing::kCam;

TEST(Registry, CreatesMittalWithOverridesAndRefusesUnknowns) {
  DetectorRegistry& reg = detectors::registry();
  ASSERT_TRUE(reg.contains("mittal"));
  DetectorConfig cfg;
  cfg.preset = "real";
  cfg.overrides["threshold"] = 0.65;
  cfg.overrides["uav_radius_m"] = 0.4;
  auto det = reg.create("mittal", cfg);
  ASSERT_TRUE(det);
  EXPECT_EQ(det->name(), "mittal");
  EXPECT_DOUBLE_EQ(det->uavRadius(), 0.4);
  bool saw_threshold = false;
  for (const auto& [k, v] : det->params()) {
    if (k == "threshold") {
      saw_threshold = true;
      EXPECT_DOUBLE_EQ(v, 0.65);
    }
    if (k == "nms_radius_m") {
      EXPECT_DOUBLE_EQ(v, 0.4);
    }
    if (k == "c1") {
      EXPECT_DOUBLE_EQ(v, 0.15);
    }
  }
  EXPECT_TRUE(saw_threshold);
  EXPECT_EQ(det->siteListParams().cluster_dz_m, 0.05);
  EXPECT_THROW(reg.create("nope", {}), std::invalid_argument);
  DetectorConfig bad;
  bad.overrides["wings"] = 2;
  EXPECT_THROW(reg.create("mittal", bad), std::invalid_argument);
}

TEST(Registry, InterfaceOnAllInvalidFrameAndMaps) {
  auto det = detectors::registry().create("mittal", {});
  DetectorFrame f;
  f.camera = kCam;
  f.depth_m = cv::Mat(kCam.height, kCam.width, CV_32FC1, cv::Scalar(0.0f));
  f.T_W_C = cameraPoseFromMount({0, 0, 10}, 0, 0);
  const DetectorOutput out = det->process(f);
  EXPECT_TRUE(out.candidates.empty());
  ASSERT_EQ(out.maps.size(), 5u);
  EXPECT_EQ(out.maps.back().name, "J");
}

}  // namespace
}  // namespace autoland
