// eval states as a library call (jobs/states.hpp) on the smallest analytic world: a level ground seen exactly.
#include <autoland/jobs/analytic.hpp>
#include <autoland/jobs/states.hpp>
#include <autoland/testing/scratch.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace autoland::jobs {
namespace {

TEST(StatesJob, TheMapsResolvedSafeSitesOnLevelGroundAreSafeAndEachFrameHasATop1) {
  AnalyticDatasetJob data;
  data.world = "ground";  // 3 frames from 10 m, tilts 0, 30 and 55 degrees
  data.out = testing::scratchDir("states_test", "ground");
  writeAnalyticDataset(data);
  StatesJob job;
  job.dataset = data.out;
  job.methods = {"mittal+map"};
  const std::vector<StatesRow> rows = runStatesJob(job);
  ASSERT_FALSE(rows.empty());
  const StatesRow& all = rows.front();
  EXPECT_EQ(all.group, "all");
  EXPECT_EQ(all.frames, 3);
  EXPECT_EQ(all.top1.n, 3);
  ASSERT_TRUE(all.by_state.count("resolved-safe"));
  const SafeCount& safe = all.by_state.at("resolved-safe");
  EXPECT_GT(safe.n, 100);
  EXPECT_EQ(safe.safe, safe.n);
  EXPECT_EQ(safe.share, 1.0);
  EXPECT_LT(safe.lo, 1.0);  // Wilson: below 1 however many sites
  EXPECT_GT(safe.lo, 0.95);
  writeStatesJson(rows, job, data.out / "states.json");
  EXPECT_TRUE(std::filesystem::exists(data.out / "states.json"));
  StatesJob unknown = job;
  unknown.methods = {"no-such-method"};
  EXPECT_THROW(runStatesJob(unknown), std::invalid_argument);
}

}  // namespace
}  // namespace autoland::jobs
