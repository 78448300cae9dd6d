// dataset.json's sensor description (io/sensor_json.hpp): what the writer writes reads back equal, and what earlier and
// hand-written datasets have reads with the rest left unset.
#include <autoland/base/errors.hpp>
#include <autoland/io/sensor_json.hpp>

#include <gtest/gtest.h>

#include <string>

namespace autoland::io {
namespace {

SensorDescription fullDescription() {
  SensorDescription s;
  s.rig = RigDescription{0.12, 38.4};
  s.stereo = "sgbm";
  s.nearest_m = 2.0;
  s.sgbm = {32, 5, 50, 200, 10, 100, 2, 1, 2.0, true, 128.0};
  s.model.sigma_d_px = 0.2;
  s.model.quantum_px = 1.0 / 16;
  s.model.texture_dn = {0.25, 0.75};
  s.model.measured_share = {0.5, 0.9};
  s.model.wrong_share = {0.4, 0.1};
  s.model.sigma_d_by_texture = {0.32, 0.3};
  s.model.pixel_locking = 0.6;
  s.model.sigma_wrong_px = 0.5;
  s.model.blob_px = 15;
  s.model.block_size = 5;
  s.model.edge_px = 2;
  s.model.edge_step_px = 1.0;
  s.disparity_at_max_height_px = 1.536;
  s.depth_noise_k_per_m = 0.001;
  return s;
}

TEST(SensorJson, WhatIsWrittenReadsBackEqual) {
  const SensorDescription s = fullDescription();
  const nlohmann::json j = nlohmann::json::parse(sensorToJson(s).dump());
  EXPECT_EQ(sensorFromJson(j, "dataset.json"), s);
  // Every parameter of the matcher and of its model is in the file.
  EXPECT_EQ(j.at("stereo").at("sgbm").size(), 12u);
  EXPECT_EQ(j.at("stereo").at("model").size(), 12u);
  SensorDescription other = s;
  other.sgbm.uniqueness_ratio = 15;
  EXPECT_NE(sensorFromJson(j, "dataset.json"), other);
}

TEST(SensorJson, WithoutStereoOnlyTheMethodIsWritten) {
  const nlohmann::json j = nlohmann::json::parse(sensorToJson(SensorDescription{}).dump());
  EXPECT_EQ(j, nlohmann::json::parse(R"({"stereo": {"method": "none"}})"));
  EXPECT_FALSE(sensorFromJson(j, "dataset.json").hasStereo());
  EXPECT_EQ(sensorFromJson(nlohmann::json::object(), "dataset.json"), SensorDescription{});
}

TEST(SensorJson, AnEarlierDatasetsFewKeysRead) {
  const auto j = nlohmann::json::parse(R"({"rig": {"baseline_m": 0.12}, "stereo": {"method": "sgbm", "model": {"sigma_d_px": 0.2}}})");
  const SensorDescription s = sensorFromJson(j, "dataset.json");
  EXPECT_EQ(s.stereo, "sgbm");
  EXPECT_DOUBLE_EQ(s.baseline_m(), 0.12);
  EXPECT_DOUBLE_EQ(s.model.sigma_d_px, 0.2);
  EXPECT_EQ(s.sgbm, SgbmDescription{});
  EXPECT_FALSE(s.depth_noise_k_per_m.has_value());
}

TEST(SensorJson, AMistypedParameterIsNamed) {
  const auto expectError = [](const char* text, const std::string& needle) {
    try {
      sensorFromJson(nlohmann::json::parse(text), "d/dataset.json");
      FAIL() << "no error for " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError(R"({"stereo": {"method": "sgbm", "sgbm": {"block_size": "five"}}})", "d/dataset.json stereo sgbm: key 'block_size'");
  expectError(R"({"stereo": {"method": "sgbm", "model": {"texture_dn": [1, "x"]}}})", "stereo model: key 'texture_dn' must be a list");
  expectError(R"({"rig": {"baseline_m": -1}})", "rig baseline_m must be positive");
  expectError(R"({"depth_noise": {"k_per_m": -0.1}})", "depth_noise k_per_m must be finite");
}

}  // namespace
}  // namespace autoland::io
