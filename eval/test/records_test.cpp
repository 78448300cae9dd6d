// A shard's records on hand-made inputs: an entry line, a frame line, the reported parameters and the
// stereo statistics read back to what was written (NaN as null and back), malformed lines refused with
// their place, and repairRecords cutting what a killed shard left half written.
#include "records.hpp"

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace autoland::eval {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

bool sameOrBothNaN(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

FrameMetrics handMadeRow() {
  FrameMetrics f;
  f.scene = "city-block";
  f.frame_id = "p00003_h15_t30_y090";
  f.method = "mittal:real@stereo";
  f.height_m = 15;
  f.tilt_deg = 30;
  f.pan_deg = 90;
  f.top1 = 1.0;
  f.top5 = 0.6;
  f.top10 = 0.1 + 0.2;  // not a short decimal: the line must keep every bit
  f.top1_debris = 0.0;
  f.top1_safe_debris = kNaN;
  f.top1_z_error_m = 0.0123456789;
  f.top1_distance_m = kNaN;
  f.ap = kNaN;
  f.truth_share = 0.25;
  f.ms = 12.5;
  f.stage_ms = {{"depth accuracy", 1.5}, {"site list", 3.25}};
  f.has_map = true;
  f.histogram.positive[0] = 3;
  f.histogram.positive[99] = 7;
  f.histogram.negative[42] = 11;
  return f;
}

TEST(Records, EntryLineRoundTripsWithNaNAsNull) {
  const FrameMetrics f = handMadeRow();
  Candidate a, b;
  a.u = 17;
  a.v = 230;
  a.p_W = Eigen::Vector3d(1.0 / 3.0, -2.5, 7.125);
  a.score = 0.875;
  b.u = 0;
  b.v = 1;
  b.p_W = Eigen::Vector3d(-1e-9, 1e6, 0.0);
  b.score = 0.1;
  // Through text, as the records file holds it.
  const json line = json::parse(entryLineToJson(41, f, {a, b}).dump());
  EXPECT_EQ(line.at("i").get<std::size_t>(), 41u);
  EXPECT_TRUE(line.at("ap").is_null()) << "NaN is written as null";
  EXPECT_TRUE(line.at("top1_distance_m").is_null());
  EXPECT_TRUE(line.at("top1_safe_debris").is_null());

  const FrameMetrics g = entryLineFromJson(line, "records.jsonl");
  EXPECT_EQ(g.scene, f.scene);
  EXPECT_EQ(g.frame_id, f.frame_id);
  EXPECT_EQ(g.method, f.method);
  for (const auto& [x, y] : {std::pair{f.height_m, g.height_m}, {f.tilt_deg, g.tilt_deg}, {f.pan_deg, g.pan_deg}, {f.top1, g.top1},
                             {f.top5, g.top5}, {f.top10, g.top10}, {f.top1_debris, g.top1_debris}, {f.top1_safe_debris, g.top1_safe_debris},
                             {f.top1_z_error_m, g.top1_z_error_m}, {f.top1_distance_m, g.top1_distance_m}, {f.ap, g.ap},
                             {f.truth_share, g.truth_share}, {f.ms, g.ms}}) {
    EXPECT_TRUE(sameOrBothNaN(x, y)) << x << " came back as " << y;
  }
  EXPECT_EQ(g.stage_ms, f.stage_ms);
  ASSERT_TRUE(g.has_map);
  EXPECT_EQ(g.histogram.positive, f.histogram.positive);
  EXPECT_EQ(g.histogram.negative, f.histogram.negative);

  const std::vector<Candidate> back = candidatesFromJson(line.at("candidates"), "records.jsonl");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].u, 17);
  EXPECT_EQ(back[0].v, 230);
  EXPECT_EQ(back[0].p_W, a.p_W);
  EXPECT_EQ(back[0].score, a.score);
  EXPECT_EQ(back[1].p_W, b.p_W);

  // A terrain map's candidate keeps its sigmas and state, and the sites a frame refused travel beside.
  Candidate m = a;
  m.sigma_height_m = 0.02;
  m.sigma_flatness_m = 0.03;
  m.resolved = false;
  m.state = SiteState::kUnresolved;
  Candidate r = b;
  r.state = SiteState::kResolvedUnsafe;
  const json map_line = json::parse(entryLineToJson(42, f, {m}, {r}).dump());
  const std::vector<Candidate> m_back = candidatesFromJson(map_line.at("candidates"), "records.jsonl");
  ASSERT_EQ(m_back.size(), 1u);
  EXPECT_EQ(m_back[0].sigma_height_m, 0.02);
  EXPECT_EQ(m_back[0].sigma_flatness_m, 0.03);
  EXPECT_FALSE(m_back[0].resolved);
  EXPECT_EQ(m_back[0].state, SiteState::kUnresolved);
  const std::vector<Candidate> r_back = candidatesFromJson(map_line.at("refused"), "records.jsonl");
  ASSERT_EQ(r_back.size(), 1u);
  EXPECT_EQ(r_back[0].state, SiteState::kResolvedUnsafe);
  EXPECT_FALSE(line.contains("refused")) << "a frame that refused nothing writes no list";

  // A method without a decision map writes no histogram and reads back without one.
  FrameMetrics no_map = f;
  no_map.has_map = false;
  const json without = json::parse(entryLineToJson(0, no_map, {}).dump());
  EXPECT_FALSE(without.contains("histogram"));
  EXPECT_FALSE(entryLineFromJson(without, "records.jsonl").has_map);
  EXPECT_TRUE(candidatesFromJson(without.at("candidates"), "records.jsonl").empty());
}

TEST(Records, MalformedLinesAreRefusedWithTheirPlace) {
  const json line = entryLineToJson(0, handMadeRow(), {});
  const auto refused = [](const json& j, const std::string& needle) {
    try {
      entryLineFromJson(j, "shard-2-of-4/records.jsonl");
      ADD_FAILURE() << "read: " << j.dump().substr(0, 80);
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("shard-2-of-4/records.jsonl"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  json absent = line;
  absent.erase("top5");  // absent is not null: a line without a value is not a record
  refused(absent, "malformed");
  json short_histogram = line;
  short_histogram["histogram"][1].erase(0);
  refused(short_histogram, "histogram must be two lists of 100");
  EXPECT_THROW(candidatesFromJson(json::array({json::array({1, 2, 3})}), "r"), IoError);
  EXPECT_THROW(candidatesFromJson(json::object(), "r"), IoError);
}

TEST(Records, ReportedParamsAndFrameLineRoundTrip) {
  const ParamList params = {{"alpha", 0.25}, {"degraded", kNaN}, {"radius_m", 0.26}};
  const json p = json::parse(reportedParamsToJson(params).dump());
  EXPECT_TRUE(p[1][1].is_null());
  const ParamList back = reportedParamsFromJson(p);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0], params[0]);
  EXPECT_EQ(back[1].first, "degraded");
  EXPECT_TRUE(std::isnan(back[1].second));
  EXPECT_EQ(back[2], params[2]);

  FrameLine fl;
  fl.i = 7;
  fl.scene = "rubble";
  fl.frame_id = "p00001_h20_t60_y180";
  const json plain = json::parse(frameLineToJson(fl).dump());
  EXPECT_TRUE(isFrameLine(plain));
  EXPECT_TRUE(hasFrameIndex(plain));
  EXPECT_FALSE(plain.contains("example"));
  EXPECT_FALSE(frameLineFromJson(plain, "r").example);
  fl.example = true;
  fl.height_m = 20;
  fl.tilt_deg = 60;
  fl.T_W_C.translate(Eigen::Vector3d(1.5, -2, 20));
  fl.T_W_C.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const FrameLine ex = frameLineFromJson(json::parse(frameLineToJson(fl).dump()), "r");
  EXPECT_EQ(ex.i, 7u);
  EXPECT_EQ(ex.scene, "rubble");
  EXPECT_EQ(ex.frame_id, fl.frame_id);
  EXPECT_TRUE(ex.example);
  EXPECT_EQ(ex.height_m, 20);
  EXPECT_EQ(ex.tilt_deg, 60);
  EXPECT_EQ(ex.T_W_C.matrix(), fl.T_W_C.matrix()) << "the pose comes back bit for bit";
  EXPECT_FALSE(isFrameLine(entryLineToJson(7, handMadeRow(), {})));
  EXPECT_FALSE(hasFrameIndex(json{{"scene", "rubble"}}));
}

TEST(Records, StereoStatisticsRoundTrip) {
  sensor::StereoErrorStats s;
  s.frames = 3;
  s.bins[0].truth = 100;
  s.bins[0].measured = 90;
  s.bins.back().truth = 5;
  sensor::LogHistogram::Bins dz{};
  dz[10] = 4;
  dz[401] = 1;
  s.bins[2].abs_dz.addBins(dz);
  sensor::ErrorHistogram::Bins dd{};
  dd[0] = 2;
  dd[300] = 9;
  s.bins[2].dd.addBins(dd);
  s.dd_all.addBins(dd);
  s.class_dd[5].addBins(dd);
  s.texture_dd[40].addBins(dd);
  s.class_truth[3] = 12;
  s.class_measured[3] = 11;
  s.texture_truth[0] = 8;
  s.texture_measured[40] = 6;
  s.texture_off[1] = 2;
  s.texture_judged[1] = 4;
  const sensor::StereoErrorStats b = stereoStatsFromJson(json::parse(stereoStatsToJson(s).dump()), "stereo.json");
  EXPECT_EQ(b.frames, 3u);
  ASSERT_EQ(b.bins.size(), s.bins.size());
  for (std::size_t i = 0; i < s.bins.size(); ++i) {
    EXPECT_EQ(b.bins[i].truth, s.bins[i].truth) << i;
    EXPECT_EQ(b.bins[i].measured, s.bins[i].measured) << i;
    EXPECT_EQ(b.bins[i].abs_dz.bins(), s.bins[i].abs_dz.bins()) << i;
    EXPECT_EQ(b.bins[i].dd.bins(), s.bins[i].dd.bins()) << i;
  }
  EXPECT_EQ(b.bins[2].abs_dz.count(), 5u);
  EXPECT_EQ(b.dd_all.bins(), s.dd_all.bins());
  EXPECT_EQ(b.class_dd[5].bins(), s.class_dd[5].bins());
  EXPECT_EQ(b.texture_dd[40].bins(), s.texture_dd[40].bins());
  EXPECT_EQ(b.class_truth, s.class_truth);
  EXPECT_EQ(b.class_measured, s.class_measured);
  EXPECT_EQ(b.texture_truth, s.texture_truth);
  EXPECT_EQ(b.texture_measured, s.texture_measured);
  EXPECT_EQ(b.texture_off, s.texture_off);
  EXPECT_EQ(b.texture_judged, s.texture_judged);

  json other_bins = stereoStatsToJson(s);
  other_bins["range_bins"][1]["lo_m"] = 6.0;
  EXPECT_THROW(stereoStatsFromJson(other_bins, "stereo.json"), IoError);
  json foreign = stereoStatsToJson(s);
  foreign["format"] = "autoland-eval";
  EXPECT_THROW(stereoStatsFromJson(foreign, "stereo.json"), IoError);
}

class RepairRecords : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("autoland_records_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) const {
    writeFileAtomic(dir_ / "records.jsonl", text);
    return dir_ / "records.jsonl";
  }
  fs::path dir_;
};

// Two lines owed per frame (a frame line and one entry), as a shard with one entry writes them.
std::string group(int i) {
  return "{\"i\":" + std::to_string(i) + ",\"frame_line\":true}\n{\"i\":" + std::to_string(i) + ",\"entry\":\"mittal\"}\n";
}
const auto twoLines = [](std::size_t) -> std::size_t { return 2; };

TEST_F(RepairRecords, ATornLastLineIsCutAndCompleteGroupsKept) {
  const std::string complete = group(0) + group(1);
  const fs::path p = write(complete + "{\"i\":2,\"frame_li");  // killed in the middle of a line
  EXPECT_EQ(repairRecords(p, twoLines), (std::set<std::size_t>{0, 1}));
  EXPECT_EQ(readTextFile(p), complete);
  EXPECT_EQ(repairRecords(p, twoLines), (std::set<std::size_t>{0, 1})) << "a repaired file stays as it is";
  EXPECT_EQ(readTextFile(p), complete);
}

TEST_F(RepairRecords, ALastGroupShortOfLinesIsCutWhole) {
  const std::string complete = group(0) + group(1);
  const fs::path p = write(complete + "{\"i\":2,\"frame_line\":true}\n");  // killed between the lines of frame 2
  EXPECT_EQ(repairRecords(p, twoLines), (std::set<std::size_t>{0, 1}));
  EXPECT_EQ(readTextFile(p), complete);
  // Frames that owe no line are not in the file; the groups around them are complete.
  const auto skipOdd = [](std::size_t i) -> std::size_t { return i % 2 ? 0 : 2; };
  const fs::path q = write(group(0) + group(2) + group(4));
  EXPECT_EQ(repairRecords(q, skipOdd), (std::set<std::size_t>{0, 2, 4}));
}

TEST_F(RepairRecords, NothingThereIsNothingDoneAndDamageBeforeTheEndIsRefused) {
  EXPECT_TRUE(repairRecords(dir_ / "none.jsonl", twoLines).empty());
  const fs::path torn = write("{\"i\":0,\"frame_line\":true}\n{\"i\":0,\"entr\n" + group(1));
  EXPECT_THROW(repairRecords(torn, twoLines), IoError) << "a line that is not a record before the last";
  const fs::path short_group = write("{\"i\":0,\"frame_line\":true}\n" + group(1));
  try {
    repairRecords(short_group, twoLines);
    ADD_FAILURE() << "an earlier frame short of a line was taken for complete";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 0 has 1 records"), std::string::npos) << e.what();
  }
  EXPECT_THROW(repairRecords(write(group(1) + group(0)), twoLines), IoError) << "records out of order";
  EXPECT_THROW(repairRecords(write("{\"frame_line\":true}\n"), twoLines), IoError) << "a record without its frame index";
}

}  // namespace
}  // namespace autoland::eval
