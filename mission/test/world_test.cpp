#include "small_world.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace autoland::mission {
namespace {

// The box keeps the margin inside the terrain, its flight altitude clears the house by the exploration's inflation
// and 2 m, and the metric counts the air between the top surface and that altitude only.
TEST(MissionWorld, TheBoxClearsTheTallestGeometryAndCountsTheAirAboveTheSurface) {
  MissionJob job;
  job.altitude_m = 4.0;  // below what the house needs: the altitude is raised
  const World w = smallWorld(job);
  EXPECT_NEAR(w.box.min().x(), -10.0, 1e-6);
  EXPECT_NEAR(w.box.max().y(), 10.0, 1e-6);
  EXPECT_NEAR(w.tallest_z, 3.0, 1e-6);
  EXPECT_NEAR(w.ground_z, 0.0, 1e-6);
  EXPECT_GE(w.fly_z, w.tallest_z + job.nbv.rho_m + 2.0);
  EXPECT_TRUE(w.box.contains(w.start));
  EXPECT_NEAR(w.start.z(), w.fly_z, 1e-12);
  EXPECT_TRUE(w.measured({0.25, 0.25, 3.75}));    // above the roof
  EXPECT_FALSE(w.measured({0.25, 0.25, 2.25}));   // inside the house
  EXPECT_TRUE(w.measured({6.25, 6.25, 0.25}));    // above the ground beside it
  EXPECT_FALSE(w.measured({6.25, 6.25, w.fly_z + 0.25}));  // above the flight altitude
  EXPECT_FALSE(w.measured({12.25, 0.25, 1.25}));  // outside the box
}

TEST(MissionWorld, CollisionsAreGeometryWithinReachButNotTheTouchdown) {
  MissionJob job;
  const World w = smallWorld(job);
  EXPECT_TRUE(w.collides({0, 0, 1.5}, 0.1));    // inside the house
  EXPECT_TRUE(w.collides({0, 0, 3.3}, 0.5));    // 0.3 m above its roof
  EXPECT_FALSE(w.collides({0, 0, 4.0}, 0.5));
  EXPECT_FALSE(w.collides({6, 6, 2.0}, 1.5));
  const Eigen::Vector3d site(0, 0, 3);
  EXPECT_FALSE(w.collidesApproaching({0, 0, 3.05}, site));  // the touchdown touches the roof
  EXPECT_TRUE(w.collidesApproaching({1.0, 0, 3.05}, site));  // a metre off it does not
  EXPECT_FALSE(w.collidesApproaching({1.0, 0, 3.5}, site));
}

TEST(MissionWorld, AStartOutsideTheBoxOrInTheGeometryIsRefused) {
  MissionJob job;
  job.start_W = Eigen::Vector3d(0, 0, 1.5);  // in the house
  EXPECT_THROW(smallWorld(job), std::invalid_argument);
  job.start_W = Eigen::Vector3d(0, 0, 4.0);  // 1 m above the roof: within the cleared air and the UAV
  EXPECT_THROW(smallWorld(job), std::invalid_argument);
  job.start_W = Eigen::Vector3d(15, 0, 10);  // outside the box
  EXPECT_THROW(smallWorld(job), std::invalid_argument);
  job.start_W = Eigen::Vector3d(6, 6, 6);
  EXPECT_NO_THROW(smallWorld(job));
  job.start_W.reset();
  job.margin_m = 18.5;  // leaves 3 m of box
  EXPECT_THROW(smallWorld(job), std::invalid_argument);
}

}  // namespace
}  // namespace autoland::mission
