#include "flight.hpp"
#include "small_world.hpp"

#include <autoland/core/pose.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/plan/exploration.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace autoland::mission {
namespace {

const Eigen::AlignedBox3d kBox(Eigen::Vector3d(-10, -10, 0), Eigen::Vector3d(10, 10, 10));

MissionJob batteryJob(const std::string& situation) {
  MissionJob job;
  job.confirm = false;  // the confirmation's part of the reserve: MissionBattery.TheReserveHoldsTheConfirmationsStages
  job.situation = situation;
  job.duration_s = 100.0;
  job.v_max_mps = 2.0;
  return job;
}

// The default capacity is the budget (1.2 of it; the low-battery situation half of it) plus the reserve to land from
// the far corner: 1.5 (diagonal / (v_max / 2) + 10 s). Hovering costs 1 per second, full speed 1.2.
// With descend-and-confirm the reserve (and so the capacity) holds its stages, one for each halving of the height
// above the site down to 1.5 m, 10 s each, and its looks at the confirmation height.
TEST(MissionBattery, TheReserveHoldsTheConfirmationsStages) {
  MissionJob job = batteryJob("planned");
  job.confirm = true;
  job.confirm_looks = 8;
  job.rate_hz = 2.0;
  const Battery b(job, kBox);
  const double looks = 8 / 2.0;
  // 6 m above the site: two halvings (6 to 3 to 1.5).
  EXPECT_NEAR(b.reserveFor({0, 0, 6}, {20, 0, 0}), 1.5 * (std::sqrt(436.0) + 10.0 + 2 * 10.0 + looks), 1e-9);
  // At the confirmation height already: the looks only.
  EXPECT_NEAR(b.reserveFor({0, 0, 1.5}, {0, 0, 0}), 1.5 * (1.5 + 10.0 + looks), 1e-9);
  // The capacity: from the far corner, the box's 10 m above: three halvings (10 / 1.5 = 6.7).
  EXPECT_NEAR(b.capacity(), 120.0 + 1.5 * (std::sqrt(800.0) + 10.0 + 3 * 10.0 + looks), 1e-9);
}

TEST(MissionBattery, CapacityFromTheBudgetAndDrainBySpeed) {
  const double reserve = 1.5 * (std::sqrt(800.0) / 1.0 + 10.0);
  EXPECT_NEAR(Battery(batteryJob("planned"), kBox).capacity(), 120.0 + reserve, 1e-9);
  EXPECT_NEAR(Battery(batteryJob("lost-link"), kBox).capacity(), 120.0 + reserve, 1e-9);
  EXPECT_NEAR(Battery(batteryJob("low-battery"), kBox).capacity(), 50.0 + reserve, 1e-9);
  MissionJob given = batteryJob("low-battery");
  given.battery_s = 70.0;
  Battery b(given, kBox);
  EXPECT_DOUBLE_EQ(b.capacity(), 70.0);
  b.drain(10.0, 0.0);
  EXPECT_NEAR(b.charge(), 60.0, 1e-12);
  b.drain(10.0, 2.0);
  EXPECT_NEAR(b.charge(), 48.0, 1e-12);
  b.drain(10.0, 1.0);
  EXPECT_NEAR(b.charge(), 37.5, 1e-12);
  EXPECT_NEAR(b.left(), 37.5 / 70.0, 1e-12);
  // The reserve to reach a site 20 m away at half the top speed and descend, with 50 % margin.
  EXPECT_NEAR(b.reserveFor({0, 0, 0}, {20, 0, 0}), 1.5 * (20.0 + 10.0), 1e-12);
}

// When each situation ends the exploration of a UAV that hovers at one corner of the box with the best cluster at
// the far one: planned flies the whole budget, low-battery stops at about half of it (the battery down to the
// reserve), lost-link at exactly half (the link).
double stopTime(const MissionJob& job, std::string* why) {
  Battery b(job, kBox);
  const Eigen::Vector3d p(-10, -10, 5), target(10, 10, 5);
  for (double t = 0; t < job.duration_s; t += 0.5) {
    *why = situationStop(job, t, b, p, target);
    if (!why->empty()) return t;
    b.drain(0.5, 0.0);
  }
  return -1;
}

TEST(MissionSituations, PlannedFliesTheBudgetLowBatteryAndLostLinkLandAtHalf) {
  std::string why;
  EXPECT_EQ(stopTime(batteryJob("planned"), &why), -1) << why;
  EXPECT_NEAR(stopTime(batteryJob("low-battery"), &why), 50.0, 1.0);
  EXPECT_EQ(why.rfind("battery at ", 0), 0u) << why;
  EXPECT_NE(why.find("the reserve to land"), std::string::npos) << why;
  EXPECT_EQ(stopTime(batteryJob("lost-link"), &why), 50.0);
  EXPECT_EQ(why.rfind("the link was lost at t = 50.0 s", 0), 0u) << why;
  // A planned flight whose battery runs low lands too: a capacity below the budget.
  MissionJob small = batteryJob("planned");
  small.battery_s = 80.0;
  EXPECT_NEAR(stopTime(small, &why), 80.0 - 1.5 * (std::sqrt(800.0) / 1.0 + 10.0), 0.5);
  EXPECT_EQ(why.rfind("battery at ", 0), 0u) << why;
}

// The small world's job with slow limits and the frames recorded (the legs' and the frontier's tests).
MissionJob recordedJob(const std::string& strategy, double duration_s) {
  MissionJob job;
  job.strategy = strategy;
  job.duration_s = duration_s;
  job.rate_hz = 2.0;
  job.v_max_mps = 2.0;
  job.a_max_mps2 = 1.0;
  job.yaw_rate_max_rps = 0.5;
  job.altitude_m = 8.0;
  job.mesh = false;
  job.confirm = false;
  job.save_frames = true;
  return job;
}

// Flies one strategy over the small world with the frames recorded: the frames as the dataset reader reads them back,
// and the flight's result (its series has a point per frame).
struct Recorded {
  std::vector<io::FrameRecord> frames;
  FlownStrategy flown;
};
Recorded flyRecorded(const World& w, const MissionJob& job, const std::string& name) {
  const std::filesystem::path dir = missionScratch(name);
  Flight flight(w, job, job.strategy, dir);
  Recorded r;
  r.flown = flight.run();
  r.frames = io::DatasetReader(dir / "frames").frames("small");
  return r;
}

// Frontier exploration over the small world, its frames recorded: the same limits as the lawn-mower's legs, and it
// keeps moving between the viewpoints (no frame at rest after the take-off until the braking at its end); the
// exploration ends by itself when no frontier is left, or at the budget. A box smaller than the camera's footprint is
// refused before flying.
TEST(MissionFrontier, FramesKeepTheLimitsAndTheUavKeepsMoving) {
  MissionJob job = recordedJob("frontier", 20.0);
  const World w = smallWorld(job);
  const Recorded r = flyRecorded(w, job, "frontier");
  const std::vector<io::FrameRecord>& frames = r.frames;
  const auto& series = r.flown.result.series;
  ASSERT_EQ(frames.size(), series.size());
  ASSERT_GE(frames.size(), 10u);
  const double end_t = series.back().t_s;
  int moving = 0, judged = 0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const Eigen::Vector3d p = frames[k].T_W_C.translation(), q = frames[k - 1].T_W_C.translation();
    EXPECT_NEAR(p.z(), w.fly_z, 1e-6) << k;
    EXPECT_TRUE(w.box.contains(p)) << k;
    const double dt = series[k].t_s - series[k - 1].t_s;
    if (dt == 0.0) {  // the first frame, at the start, is the series' first point again
      EXPECT_EQ(k, 1u);
      EXPECT_NEAR((p - q).norm(), 0.0, 1e-9);
      continue;
    }
    EXPECT_NEAR(dt, 1.0 / job.rate_hz, 1e-6) << k;
    EXPECT_LE((p - q).norm() / dt, job.v_max_mps + 1e-6) << k;
    const double dyaw = std::remainder(degToRad(frames[k].pan_deg - frames[k - 1].pan_deg), 2 * kPi);
    EXPECT_LE(std::fabs(dyaw) / dt, job.yaw_rate_max_rps + 1e-6) << k;
    if (k >= 3) {
      const Eigen::Vector3d a = (p - 2.0 * q + frames[k - 2].T_W_C.translation()) / (dt * dt);
      EXPECT_LE(a.norm(), job.a_max_mps2 + 1e-6) << k;
    }
    if (series[k].t_s > 2.5 && series[k].t_s < end_t - 2.5) {
      ++judged;
      moving += (p - q).norm() / dt > 0.3;
    }
  }
  ASSERT_GT(judged, 5);
  EXPECT_EQ(moving, judged);
  EXPECT_LT(series.back().u, series.front().u);
  job.altitude_m = 40.0;  // a footprint of about 60 m over the 20 m box
  const World high = smallWorld(job);
  Flight refused(high, job, "frontier", missionScratch("frontier_high"));
  EXPECT_THROW(refused.run(), std::invalid_argument);
}

// The landing objective on a terrain map of exact depth, which resolves a site of the flat ground safe in the first
// frames: the volume objective records when and flies on; the landing objective, the same flight up to then, ends the
// exploration at the first such site the landing planner reaches, and its landing tries that site first.
TEST(MissionObjective, LandingEndsTheExplorationAtTheFirstSiteResolvedSafe) {
  MissionJob job = recordedJob("frontier", 20.0);
  job.methods = {"mittal+map"};
  job.save_frames = false;
  const World w = smallWorld(job);
  Flight volume(w, job, "frontier", missionScratch("objective_volume"));
  const FlownStrategy v = volume.run();
  ASSERT_GE(v.result.t_first_safe_s, 0.0);
  EXPECT_TRUE(volume.stopReason().empty()) << volume.stopReason();
  job.objective = "landing";
  Flight landing(w, job, "frontier", missionScratch("objective_landing"));
  const FlownStrategy l = landing.run();
  EXPECT_EQ(landing.stopReason().rfind("landing objective: resolved safe by the terrain map", 0), 0u) << landing.stopReason();
  EXPECT_DOUBLE_EQ(l.result.t_first_safe_s, v.result.t_first_safe_s);
  EXPECT_GE(l.result.series.back().t_s, l.result.t_first_safe_s);
  EXPECT_LT(l.result.series.size(), v.result.series.size());
  ASSERT_TRUE(l.result.landed);
  EXPECT_TRUE(l.result.first_safe_in_truth);
  const nlohmann::ordered_json& tries = landing.landingJson()["tries"];
  ASSERT_FALSE(tries.empty());
  EXPECT_EQ(tries[0]["why"].get<std::string>().rfind("the landing objective's site", 0), 0u) << tries[0]["why"];
  EXPECT_EQ(tries[0]["outcome"], "landed");  // the planner was asked before the exploration ended
  EXPECT_TRUE(l.result.safe);
}

// On stereo depth from 12 m the terrain map resolves no site; the landing objective flies down to look at its most
// promising unresolved one, within the limits, and that look resolves a site safe (safe in the truth too).
TEST(MissionObjective, FrontierFliesDownToLookAtTheMostPromisingSite) {
  MissionJob job = recordedJob("frontier", 60.0);
  job.altitude_m = 12.0;
  job.depth = "stereo";
  job.methods = {"mittal+map"};
  job.objective = "landing";
  const World w = smallWorld(job);
  const Recorded r = flyRecorded(w, job, "objective_look");
  const StrategyResult& res = r.flown.result;
  EXPECT_GE(res.site_looks, 1);
  ASSERT_GE(res.t_first_safe_s, 0.0);
  EXPECT_TRUE(res.first_safe_in_truth);
  EXPECT_GE(res.series.back().t_s, res.t_first_safe_s);
  double lowest = w.fly_z;
  for (std::size_t k = 1; k < r.frames.size(); ++k) {
    const Eigen::Vector3d p = r.frames[k].T_W_C.translation(), q = r.frames[k - 1].T_W_C.translation();
    lowest = std::min(lowest, p.z());
    const double dt = res.series[k].t_s - res.series[k - 1].t_s;
    if (dt > 0.0) {
      EXPECT_LE((p - q).norm() / dt, job.v_max_mps + 1e-6) << k;
    }
  }
  EXPECT_LT(lowest, w.fly_z - 5.0);
}

// The landing's flights view the world into the map at every state (the camera's 2 Hz), or with descent_view_hz at
// that rate and at the flight's last state.
TEST(MissionDescent, ViewsEveryStateOrAtTheDescentViewRateAndTheLastState) {
  std::vector<plan::TrajectoryState> states(11);  // 5 s at 2 Hz, along x at 8 m
  for (std::size_t i = 0; i < states.size(); ++i) {
    states[i].t = 0.5 * static_cast<double>(i);
    states[i].p = Eigen::Vector3d(-5.0 + 0.5 * static_cast<double>(i), -6.0, 8.0);
  }
  const auto viewsAt = [&](double hz) {
    MissionJob job = batteryJob("planned");
    job.descent_view_hz = hz;
    const World w = smallWorld(job);
    Flight f(w, job, "lawnmower", missionScratch("descent_views_" + std::to_string(hz)));
    f.flyStates(states, states.size() - 1, Eigen::Vector3d(0, -6, 0));
    EXPECT_NEAR(f.time(), 5.0, 1e-9);
    EXPECT_TRUE(f.position().isApprox(states.back().p));
    return f.descentViews();
  };
  EXPECT_EQ(viewsAt(0.0), 10);  // every state after the first
  EXPECT_EQ(viewsAt(1.0), 5);   // t = 1, 2, 3, 4, 5 s
  EXPECT_EQ(viewsAt(0.4), 2);   // t = 2.5 s and the last, 5 s
  EXPECT_EQ(viewsAt(0.3), 2);   // t = 3.5 s (3.33 s is not a state) and the last
}

// A lawn-mower exploration over the small world, its frames recorded: between frames the UAV moves no faster than
// v_max, its velocity changes no faster than a_max and its yaw no faster than the yaw-rate limit; every frame is at
// the flight altitude inside the box.
TEST(MissionLegs, FramesKeepTheJobsSpeedAccelerationAndYawRate) {
  MissionJob job = recordedJob("lawnmower", 8.0);
  // The first row starts at (-10, -4.4): the first leg turns 2.4 rad on 5.4 m (the yaw rate limits it), the row
  // turns back and accelerates along x (the acceleration does).
  job.start_W = Eigen::Vector3d(-6, -8, 8);
  const World w = smallWorld(job);
  const Recorded r = flyRecorded(w, job, "legs");
  const std::vector<io::FrameRecord>& frames = r.frames;
  const auto& series = r.flown.result.series;
  ASSERT_EQ(frames.size(), series.size());
  ASSERT_GE(frames.size(), 10u);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Eigen::Vector3d p = frames[k].T_W_C.translation();
    EXPECT_NEAR(p.z(), w.fly_z, 1e-6) << k;
    EXPECT_TRUE(w.box.contains(p)) << k;
    if (k == 0) continue;
    const double dt = series[k].t_s - series[k - 1].t_s;
    const Eigen::Vector3d q = frames[k - 1].T_W_C.translation();
    if (dt == 0.0) {  // the first leg's frame at its start is the first frame again
      EXPECT_NEAR((p - q).norm(), 0.0, 1e-9) << k;
      continue;
    }
    EXPECT_LE((p - q).norm() / dt, job.v_max_mps + 1e-6) << k;
    const double dyaw = std::remainder(degToRad(frames[k].pan_deg - frames[k - 1].pan_deg), 2 * kPi);
    EXPECT_LE(std::fabs(dyaw) / dt, job.yaw_rate_max_rps + 1e-6) << k;
    if (k >= 2 && std::fabs(series[k - 1].t_s - series[k - 2].t_s - dt) < 1e-9) {
      const Eigen::Vector3d a = (p - 2.0 * q + frames[k - 2].T_W_C.translation()) / (dt * dt);
      EXPECT_LE(a.norm(), job.a_max_mps2 + 1e-6) << k;
    }
  }
  // The UAV turned on the way (the rows' heading is not the start's) and flew: the limits were exercised.
  EXPECT_GT(std::fabs(frames.back().pan_deg - frames.front().pan_deg), 1.0);
  EXPECT_GT(r.flown.result.series.back().path_m, 3.0);
}

}  // namespace
}  // namespace autoland::mission
