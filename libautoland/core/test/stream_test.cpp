// LandingSiteStream: the same candidates, sites, clusters and choices as the detector and the site list run
// frame by frame; the capacity and the eviction policy; bad input leaves the stream as it was.
#include <autoland/core/pose.hpp>
#include <autoland/core/selection.hpp>
#include <autoland/core/stream.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace autoland {
namespace {

struct Frame {
  cv::Mat depth;
  Eigen::Isometry3d T_W_C;
};

const std::vector<Frame>& mixedFlight() {
  static const std::vector<Frame> frames = [] {
    std::vector<Frame> out;
    const auto world = sim::AnalyticWorld::named("mixed", 1);
    const PinholeCamera cam = PinholeCamera::defaultCamera();
    for (const sim::ViewSpec& v : sim::namedSequence("mixed")) {
      const Eigen::Isometry3d T = cameraPoseFromMount({v.x_m, v.y_m, v.height_m}, degToRad(v.tilt_deg), degToRad(v.pan_deg));
      out.push_back({world.render(cam, T).depth_m, T});
    }
    return out;
  }();
  return frames;
}

TEST(Stream, EqualsTheDetectorAndTheSiteListFrameByFrame) {
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  StreamOptions options;
  options.situation = LandingSituation::kLostLink;
  options.remote_station_W = Eigen::Vector3d(-20, 3, 0);
  LandingSiteStream stream(MittalParams::sim(), options);
  MittalDetector detector(MittalParams::sim());
  SiteList list(MittalParams::sim().sites);
  double stamp = 0;
  for (std::size_t i = 0; i < mixedFlight().size(); ++i) {
    const Frame& f = mixedFlight()[i];
    const StreamFrameStats& s = stream.process(f.depth, cam, f.T_W_C, stamp += 0.5);
    const MittalResult r = detector.detect(f.depth, cam, f.T_W_C);
    ASSERT_EQ(stream.candidates().size(), r.candidates.size()) << i;
    for (std::size_t k = 0; k < r.candidates.size(); ++k) {
      EXPECT_EQ(stream.candidates()[k].u, r.candidates[k].u);
      EXPECT_EQ(stream.candidates()[k].v, r.candidates[k].v);
      EXPECT_EQ(stream.candidates()[k].score, r.candidates[k].score);
    }
    EXPECT_EQ(s.new_sites, list.add(r.candidates, static_cast<int>(i)));
    EXPECT_EQ(s.frame_index, i);
    EXPECT_FALSE(s.compacted);
    const std::vector<Cluster> batch = list.clusters();
    ASSERT_EQ(stream.clusters().size(), batch.size());
    for (std::size_t k = 0; k < batch.size(); ++k) {
      EXPECT_EQ(stream.clusters()[k].members, batch[k].members);
      EXPECT_EQ(stream.clusters()[k].score, batch[k].score);
    }
    const auto lost = chooseLostLink(batch, options.remote_station_W, MittalParams::sim().threshold);
    ASSERT_EQ(stream.selected() != nullptr, lost.has_value());
    if (lost) {
      EXPECT_EQ(stream.selected()->members, lost->members);
    }
  }
  EXPECT_GT(stream.clusters().size(), 0u);
  EXPECT_EQ(stream.frames(), mixedFlight().size());
}

TEST(Stream, SituationsChooseAsTheSelectionFunctions) {
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  for (LandingSituation situation : {LandingSituation::kPlanned, LandingSituation::kLowBattery}) {
    StreamOptions options;
    options.situation = situation;
    LandingSiteStream stream(MittalParams::emergency(), options);
    double stamp = 0;
    for (const Frame& f : mixedFlight()) stream.process(f.depth, cam, f.T_W_C, stamp += 1);
    const std::vector<Cluster> all(stream.clusters().begin(), stream.clusters().end());
    ASSERT_FALSE(all.empty());
    const Cluster expected = situation == LandingSituation::kPlanned ? rankForOperator(all, 1).front() : *chooseLowBattery(all);
    ASSERT_NE(stream.selected(), nullptr);
    EXPECT_EQ(stream.selected()->members, expected.members) << situationName(situation);
  }
  EXPECT_EQ(situationFromName("lost-link"), LandingSituation::kLostLink);
  EXPECT_THROW(situationFromName("hover"), std::invalid_argument);
}

TEST(Stream, CapacityHoldsAndCompactionKeepsTheBestSitePerCell) {
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  StreamOptions options;
  options.site_capacity = 600;  // about four frames of candidates
  options.eviction_cell_m = 0.5;
  LandingSiteStream stream(MittalParams::sim(), options);
  double stamp = 0;
  std::size_t compactions = 0;
  for (int lap = 0; lap < 3; ++lap) {
    for (const Frame& f : mixedFlight()) {
      Eigen::Isometry3d T = f.T_W_C;
      T.translation().y() += 40.0 * lap;  // new ground on every lap
      const std::vector<Site> before = stream.sites().sites();
      const StreamFrameStats& s = stream.process(f.depth, cam, T, stamp += 0.5);
      ASSERT_LE(stream.sites().size(), options.site_capacity);
      EXPECT_EQ(stream.sites().droppedCount(), 0u);  // compaction makes room before a frame, never after
      if (!s.compacted) continue;
      ++compactions;
      // Every site evicted has a kept site with at least its score in its cell, at some cell size
      // 0.5 * 2^k, and no two sites kept from before share a cell of that size.
      const std::vector<Site>& after = stream.sites().sites();
      const std::size_t kept_old = after.size() - s.new_sites;
      ASSERT_LE(kept_old, options.site_capacity / 2);
      bool some_size_explains = false;
      for (double cell = 0.5; cell < 1e3 && !some_size_explains; cell *= 2) {
        std::map<std::tuple<long long, long long, long long>, double> best;
        const auto key = [cell](const Eigen::Vector3d& p) {
          return std::make_tuple(static_cast<long long>(std::floor(p.x() / cell)), static_cast<long long>(std::floor(p.y() / cell)),
                                 static_cast<long long>(std::floor(p.z() / cell)));
        };
        for (const Site& b : before) {
          auto [it, fresh] = best.emplace(key(b.p_W), b.score);
          if (!fresh) it->second = std::max(it->second, b.score);
        }
        bool ok = best.size() == kept_old;
        for (std::size_t k = 0; k < kept_old && ok; ++k) ok = best.at(key(after[k].p_W)) == after[k].score;
        some_size_explains = ok;
      }
      EXPECT_TRUE(some_size_explains) << "frame " << s.frame_index;
      EXPECT_GT(stream.clusters().size(), 0u);
    }
  }
  EXPECT_GT(compactions, 2u);
  EXPECT_EQ(stream.compactions(), compactions);
}

TEST(Stream, BadInputThrowsAndLeavesTheStreamAsItWas) {
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  LandingSiteStream stream;
  const Frame& f = mixedFlight().front();
  stream.process(f.depth, cam, f.T_W_C, 10.0);
  const std::size_t sites = stream.sites().size();
  EXPECT_THROW(stream.process(f.depth, cam, f.T_W_C, 9.0), std::invalid_argument);  // back in time
  EXPECT_THROW(stream.process(f.depth, cam, f.T_W_C, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(stream.process(cv::Mat(10, 10, CV_32FC1, cv::Scalar(5)), cam, f.T_W_C, 11.0), std::invalid_argument);
  EXPECT_THROW(stream.process(cv::Mat(480, 640, CV_16UC1, cv::Scalar(5)), cam, f.T_W_C, 11.0), std::invalid_argument);
  EXPECT_THROW(stream.process(f.depth, cam, f.T_W_C, 11.0, cv::Mat(480, 640, CV_8UC1)), std::invalid_argument);
  Eigen::Isometry3d bad = f.T_W_C;
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(stream.process(f.depth, cam, bad, 11.0), std::invalid_argument);
  EXPECT_EQ(stream.frames(), 1u);
  EXPECT_EQ(stream.sites().size(), sites);
  EXPECT_EQ(stream.process(f.depth, cam, f.T_W_C, 10.0).new_sites, 0u);  // the same stamp again is fine
  // All-invalid depth is a frame with nothing in it, not an error.
  EXPECT_EQ(stream.process(cv::Mat(480, 640, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN())), cam, f.T_W_C, 12.0).candidates, 0u);
  stream.reset();
  EXPECT_EQ(stream.frames(), 0u);
  EXPECT_EQ(stream.sites().size(), 0u);
  EXPECT_EQ(stream.selected(), nullptr);
}

TEST(Stream, OptionsAreChecked) {
  StreamOptions o;
  o.site_capacity = 100;  // below two frames of 256 candidates
  EXPECT_THROW(LandingSiteStream(MittalParams::sim(), o), std::invalid_argument);
  o = StreamOptions();
  o.eviction_cell_m = 0;
  EXPECT_THROW(LandingSiteStream(MittalParams::sim(), o), std::invalid_argument);
  o = StreamOptions();
  o.remote_station_W.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(LandingSiteStream(MittalParams::sim(), o), std::invalid_argument);
}

TEST(Stream, TheTerrainMapGivesTheCandidatesTheirStateAndKeepsItsMapOnBadInput) {
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  StreamOptions o;
  o.terrain_map = true;
  LandingSiteStream stream(MittalParams::sim(), o);
  const Frame& f = mixedFlight().front();  // exact depth over the flat roof among rubble
  stream.process(f.depth, cam, f.T_W_C, 1.0);
  ASSERT_NE(stream.terrainMap(), nullptr);
  ASSERT_FALSE(stream.candidates().empty());
  EXPECT_EQ(stream.candidates().front().state, SiteState::kResolvedSafe);
  EXPECT_FALSE(stream.terrainSites().empty());
  ASSERT_NE(stream.selected(), nullptr);
  const std::size_t known = stream.terrainMap()->knownCells();
  Eigen::Isometry3d skew = f.T_W_C;
  skew.linear() *= 1.5;  // not a rotation
  EXPECT_THROW(stream.process(f.depth, cam, skew, 2.0), std::invalid_argument);
  EXPECT_THROW(stream.process(f.depth, cam, f.T_W_C, 2.0, cv::Mat(), cv::Mat(4, 4, CV_32FC1)), std::invalid_argument);
  EXPECT_EQ(stream.terrainMap()->knownCells(), known);
  EXPECT_EQ(stream.frames(), 1u);
  Eigen::Isometry3d far = f.T_W_C;
  far.translation().x() += 100.0;  // a relocalisation: the map starts over
  stream.process(f.depth, cam, far, 3.0);
  EXPECT_EQ(stream.mapResets(), 1u);
  StreamOptions bad = o;
  bad.map.cells = 1;
  EXPECT_THROW(LandingSiteStream(MittalParams::sim(), bad), std::invalid_argument);
}

TEST(SiteList, ClustersIntoReusesStorageAndEqualsClusters) {
  SiteList list;
  std::vector<Cluster> storage;
  for (int f = 0; f < 20; ++f) {
    std::vector<Candidate> c;
    for (int k = 0; k < 10; ++k) {
      Candidate x;
      x.p_W = Eigen::Vector3d(0.3 * k + 0.05 * f, 0.7 * (f % 5), 1.0);
      x.score = 0.5 + 0.02 * k;
      c.push_back(x);
    }
    list.add(c, f);
    const std::size_t n = list.clustersInto(storage);
    const std::vector<Cluster> batch = list.clusters();
    ASSERT_EQ(n, batch.size());
    EXPECT_GE(storage.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_EQ(storage[k].members, batch[k].members);
      EXPECT_EQ(storage[k].p_W, batch[k].p_W);
    }
  }
  EXPECT_THROW(list.compact(0.0, 10), std::invalid_argument);
  const std::size_t before = list.size();
  list.compact(1.0, before);  // nothing to evict at 1 m? some: cells hold several sites
  EXPECT_LE(list.size(), before);
  list.compact(1.0, 1);  // doubles the cell until one site is left
  EXPECT_EQ(list.size(), 1u);
}

}  // namespace
}  // namespace autoland
