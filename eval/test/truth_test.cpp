// Ground truth on the analytic scene presets has the exact answer.
#include <autoland/base/files.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/core/classes.hpp>
#include <autoland/eval/truth.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace autoland::eval {
namespace {

scenes::Scene preset(const std::string& name) { return scenes::generateScene(scenes::SceneParams::forPreset(name)); }

bool judgeSiteLandable(const LandabilityMap& m, double x, double y) { return m.landableAt(x, y); }

TEST(Truth, FlatRoofIsLandableAwayFromItsEdgesByR) {
  const scenes::Scene s = preset("test-flat");  // a 10 m roof, 6 m high, at the origin
  const LandabilityMap m = computeLandability(s, TruthParams(), cv::Rect2d(-8, -8, 16, 16));
  const double rf = 0.26 + 0.05;
  EXPECT_TRUE(m.landableAt(0, 0));
  EXPECT_TRUE(m.landableAt(5.0 - rf - 0.1, 0.0));
  EXPECT_FALSE(m.landableAt(5.0 - rf + 0.1, 0.0));  // the footprint would overhang the edge
  EXPECT_FALSE(m.landableAt(5.0 + 0.2, 0.0));        // at the wall's foot: the wall is an obstacle
  EXPECT_TRUE(m.landableAt(6.5, 0.0));               // open ground beyond the ring
  int c = 0, r = 0;
  ASSERT_TRUE(m.cellOf(0, 0, &c, &r));
  EXPECT_NEAR(m.height.at<float>(r, c), 6.0f, 1e-4f);
  EXPECT_TRUE(m.mission.at<unsigned char>(r, c));  // the roof is Houses
  ASSERT_TRUE(m.cellOf(6.5, 0, &c, &r));
  EXPECT_FALSE(m.mission.at<unsigned char>(r, c));  // the ground is Terrain
}

TEST(Truth, RampsAreLandableBelowFifteenDegreesOnly) {
  const scenes::SceneParams p = scenes::SceneParams::forPreset("test-ramps");
  const scenes::Scene s = scenes::generateScene(p);
  const LandabilityMap m = computeLandability(s, TruthParams(), cv::Rect2d(-6, -20, 12, 40));
  const std::size_t n = p.ramp_angles_deg.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double y = (static_cast<double>(i) - 0.5 * (n - 1)) * 9.0;
    EXPECT_EQ(m.landableAt(0.0, y), p.ramp_angles_deg[i] < 15.0) << p.ramp_angles_deg[i] << " deg";
  }
}

TEST(Truth, APolesSurroundingsAreNotLandable) {
  const scenes::Scene s = preset("test-pole");  // 0.1 m radius, 8 m high, at the origin
  const LandabilityMap m = computeLandability(s, TruthParams(), cv::Rect2d(-4, -4, 8, 8));
  EXPECT_FALSE(m.landableAt(0.0, 0.0));
  EXPECT_FALSE(m.landableAt(0.3, 0.0));
  EXPECT_FALSE(m.landableAt(0.0, -0.5));
  EXPECT_TRUE(m.landableAt(2.0, 0.0));
  const double keep = 0.1 + 0.26 + 0.05 + 0.30;  // pole + footprint + ring
  for (double d = 0.0; d < keep - 0.1; d += 0.05) EXPECT_FALSE(m.landableAt(d, 0.0)) << d;
}

// Each part of the rule names itself where it alone fails, on a probed surface of strips along y (x in metres):
// flat ground, a 0.2 m step, a corrugation of 0.08 m amplitude, a 25 degree slope, a tree, a hole, a 1 m post beside flat ground.
TEST(Truth, AnUnlandableCellSaysWhichPartOfTheRuleFails) {
  const SurfaceProbe probe = [](double x, double y, double* z, std::uint8_t* cls) {
    *cls = static_cast<std::uint8_t>(SemanticClass::kTerrain);
    *z = 0.0;
    if (x >= 4 && x < 6) *z = x < 5 ? 0.0 : 0.2;                          // step at x = 5
    if (x >= 8 && x < 10) *z = 0.08 * std::sin(2 * M_PI * x / 0.4);       // corrugation, no jump between cells
    if (x >= 12 && x < 14) *z = std::tan(25 * M_PI / 180) * (x - 12);    // slope
    if (x >= 16 && x < 18) *cls = static_cast<std::uint8_t>(SemanticClass::kTrees);
    if (x >= 20 && x < 22 && std::hypot(x - 21, y) < 0.2) return false;  // a hole
    if (std::hypot(x - 25, y) < 0.05) *z = 1.0;                          // a post
    return true;
  };
  const LandabilityMap m = computeLandability(probe, cv::Rect2d(0, -2, 28, 4), TruthParams());
  EXPECT_EQ(unlandableAt(m, 2.0, 0.0), Unlandable::kNone);
  EXPECT_EQ(unlandableAt(m, 5.0, 0.0), Unlandable::kStep);
  EXPECT_EQ(unlandableAt(m, 9.0, 0.0), Unlandable::kRoughness);
  EXPECT_EQ(unlandableAt(m, 13.0, 0.0), Unlandable::kSlope);
  EXPECT_EQ(unlandableAt(m, 17.0, 0.0), Unlandable::kVegetation);
  EXPECT_EQ(unlandableAt(m, 21.0, 0.0), Unlandable::kNoSurface);
  EXPECT_EQ(unlandableAt(m, 25.45, 0.0), Unlandable::kObstacle);  // the post in the ring, not the footprint
  EXPECT_EQ(unlandableAt(m, 0.1, 0.0), Unlandable::kNotJudged);   // the map's border
  EXPECT_EQ(unlandableName(Unlandable::kStep), "step");
  // The rule and its reasons agree everywhere judged.
  for (double x = 1.0; x < 27.0; x += 0.25) EXPECT_EQ(m.landableAt(x, 0.3), unlandableAt(m, x, 0.3) == Unlandable::kNone) << x;
}

// A survey's cells filled in from their neighbours are not measurements: flat ground half measured, half filled, is
// landable on the measured half only, and the filled half says why.
TEST(Truth, AFilledSurveyCellIsNeverLandable) {
  scenes::Scene s;
  for (const auto& [x0, kind] : std::vector<std::pair<double, std::string>>{{0.0, "survey"}, {5.0, "survey_filled"}}) {
    scenes::TriMesh m;
    m.vertices = {{x0, 0, 0}, {x0 + 5, 0, 0}, {x0 + 5, 10, 0}, {x0, 10, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.add(SemanticClass::kTerrain, kind, m, false);
  }
  const LandabilityMap m = computeLandability(s, TruthParams(), cv::Rect2d(0, 0, 10, 10));
  EXPECT_TRUE(m.landableAt(2.5, 5.0));
  EXPECT_FALSE(m.landableAt(7.5, 5.0));
  EXPECT_EQ(unlandableAt(m, 7.5, 5.0), Unlandable::kUnmeasured);
  EXPECT_EQ(unlandableName(Unlandable::kUnmeasured), "unmeasured");
  EXPECT_EQ(unlandableAt(m, 2.5, 5.0), Unlandable::kNone);
}

TEST(Truth, FrameMaskFollowsTheMapAndTheSurface) {
  const scenes::Scene s = preset("test-flat");
  const LandabilityMap m = computeLandability(s, TruthParams(), cv::Rect2d(-18, -18, 36, 36));
  const datasets::EmbreeRenderer r(s, {}, datasets::LightSettings());
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  const Eigen::Isometry3d T = cameraPoseFromMount({0, 0, 16}, 0.0, 0.0);
  FrameImages f;
  r.render(cam, T, f);
  const cv::Mat mask = frameMask(m, f.depth_m, cam, T);
  EXPECT_EQ(mask.at<unsigned char>(240, 320), 255);  // the roof's centre, 10 m below
  // The roof edge at x = 5 (image row 240 - 5 * 320 / 10 = 80): the footprint overhangs there.
  EXPECT_EQ(mask.at<unsigned char>(82, 320), 0);
  // Ground far from the house (image corner) is landable, a NaN pixel is not.
  EXPECT_EQ(mask.at<unsigned char>(5, 5), 255);
  cv::Mat holes = f.depth_m.clone();
  holes.at<float>(240, 320) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(frameMask(m, holes, cam, T).at<unsigned char>(240, 320), 0);
  EXPECT_THROW(frameMask(m, cv::Mat(10, 10, CV_32FC1), cam, T), std::invalid_argument);
}

TEST(Truth, WrittenMapReadsBackAndForeignOrNewerFilesAreRefused) {
  const LandabilityMap m = computeLandability(preset("test-flat"), TruthParams(), cv::Rect2d(-8, -8, 16, 16));
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "truth_round_trip";
  std::filesystem::remove_all(dir);
  writeLandability(m, dir);
  const LandabilityMap r = readLandability(dir);
  EXPECT_EQ(r.x0, m.x0);
  EXPECT_EQ(r.y0, m.y0);
  EXPECT_EQ(r.cell, m.cell);
  EXPECT_EQ(r.border, m.border);
  EXPECT_EQ(r.params.uav_radius_m, m.params.uav_radius_m);
  EXPECT_EQ(cv::norm(r.landable, m.landable, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(r.mission, m.mission, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(r.semantic, m.semantic, cv::NORM_INF), 0.0);
  cv::Mat a = m.height.clone(), b = r.height.clone();
  cv::patchNaNs(a, -1.0);
  cv::patchNaNs(b, -1.0);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(judgeSiteLandable(r, 0.0, 0.0), judgeSiteLandable(m, 0.0, 0.0));
  // A newer version, a foreign format and a missing image are each one IoError naming the file.
  const std::string json = readTextFile(dir / "truth.json");
  std::string newer = json;
  newer.replace(newer.find("\"version\": 1"), 12, "\"version\": 2");
  writeFileAtomic(dir / "truth.json", newer);
  EXPECT_THROW(readLandability(dir), IoError);
  writeFileAtomic(dir / "truth.json", std::string("{\"format\": \"autoland-sites\", \"version\": 1}"));
  EXPECT_THROW(readLandability(dir), IoError);
  writeFileAtomic(dir / "truth.json", json);
  std::filesystem::remove(dir / "mission.png");
  try {
    readLandability(dir);
    ADD_FAILURE() << "a missing mission.png was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("mission.png"), std::string::npos) << e.what();
  }
}

TEST(Truth, BadParametersAreRefused) {
  TruthParams p;
  p.cell_m = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = TruthParams();
  p.max_slope_deg = 120;
  EXPECT_THROW(computeLandability(preset("test-pole"), p), std::invalid_argument);
}

}  // namespace
}  // namespace autoland::eval
