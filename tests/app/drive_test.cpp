// "fpas drive" closed loops on the real Bullet vehicle: tracking, collisions, determinism.

#include <gtest/gtest.h>

#include "../support/test_paths.h"

#include <cmath>
#include <cstdio>

#include "../support/test_worlds.h"
#include "fpas/app/harness/drive.h"
#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {
namespace {

DriveOptions NoLidar() {
  DriveOptions o;
  o.lidar_enabled = false;
  return o;
}

/// The vehicle's rear axle starts 0.3 m behind the origin; paths start at the origin, so the first
/// metre is the approach, excluded from the error bound by starting paths a little behind.
constexpr double kStartX = -0.3;

TEST(DriveLoop, TracksAStraightLine) {
  const DriveResult r = RunDrive(worlds::MakeFlatWorld(), {Vec2(kStartX, 0), Vec2(40, 0)}, NoLidar());
  ASSERT_TRUE(r.reached_end);
  std::printf("straight: max %.4f m, RMS %.4f m\n", r.max_cross_track_error_m, r.rms_cross_track_error_m);
  EXPECT_LT(r.max_cross_track_error_m, 0.02);  // measured < 0.0001 m
  EXPECT_NEAR(r.travel_distance_m, 40.3, 0.35);
  EXPECT_TRUE(r.collisions.empty());
}

TEST(DriveLoop, TracksACircleOfRadiusFiveAtCruiseSpeed) {
  // Start at the bottom of a circle centred at (kStartX, 5), counter-clockwise, one full turn.
  const Path2 path = testing::CircleArc(Vec2(kStartX, 5), 5.0, -kPi / 2, 2 * kPi, 120);
  const DriveResult r = RunDrive(worlds::MakeFlatWorld(), path, NoLidar());
  ASSERT_TRUE(r.reached_end);
  std::printf("circle r=5: max %.4f m, RMS %.4f m\n", r.max_cross_track_error_m, r.rms_cross_track_error_m);
  EXPECT_LT(r.max_cross_track_error_m, 0.10);  // measured 0.035 m (pure pursuit cuts inside)
  EXPECT_LT(r.rms_cross_track_error_m, 0.04);  // measured 0.013 m
  // Most of the lap is at the 2 m/s cruise speed: r = 5 m is gentle enough not to slow down.
  int at_cruise = 0;
  for (const TrajectorySample& s : r.trajectory) at_cruise += std::abs(s.speed_mps - 2.0) < 0.1;
  EXPECT_GT(at_cruise, static_cast<int>(0.7 * r.trajectory.size()));
}

TEST(DriveLoop, TracksAFigureEight) {
  Path2 path = testing::CircleArc(Vec2(kStartX, 5), 5.0, -kPi / 2, 2 * kPi, 120);
  const Path2 lower = testing::CircleArc(Vec2(kStartX, -5), 5.0, kPi / 2, -2 * kPi, 120);
  path.insert(path.end(), lower.begin() + 1, lower.end());
  const DriveResult r = RunDrive(worlds::MakeFlatWorld(), path, NoLidar());
  ASSERT_TRUE(r.reached_end);
  std::printf("figure-eight: max %.4f m, RMS %.4f m, travel %.2f m\n", r.max_cross_track_error_m,
              r.rms_cross_track_error_m, r.travel_distance_m);
  EXPECT_LT(r.max_cross_track_error_m, 0.30);  // measured 0.158 m, where the curvature flips
  EXPECT_LT(r.rms_cross_track_error_m, 0.08);  // measured 0.032 m
  EXPECT_NEAR(r.travel_distance_m, PathLength(path), 0.05 * PathLength(path));  // no shortcut
}

TEST(DriveLoop, ContactMonitorSeesACrashIntoAWall) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddBox(world, Vec3(8, -5, 0), Vec3(9, 5, 2), "north wall");
  DriveOptions o = NoLidar();
  o.max_sim_time_s = 15.0;
  const DriveResult r = RunDrive(world, {Vec2(kStartX, 0), Vec2(20, 0)}, o);
  EXPECT_FALSE(r.reached_end);
  ASSERT_GE(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions.front().obstacle_name, "north wall");
  // The body's nose (0.4 m ahead of the centre) reaches x = 8 after ~3.8 s at 2 m/s.
  EXPECT_GT(r.collisions.front().start_time_s, 3.0);
  EXPECT_LT(r.collisions.front().start_time_s, 5.5);
  EXPECT_NEAR(r.collisions.front().position_world.x(), 8.0, 0.05);
}

TEST(DriveLoop, NoContactOnAClearDriveAlongAWall) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  // A wall 0.5 m beside the body's flank the whole way.
  testing::AddBox(world, Vec3(-5, 0.8, 0), Vec3(30, 1.8, 2), "side wall");
  const DriveResult r = RunDrive(world, {Vec2(kStartX, 0), Vec2(25, 0)}, NoLidar());
  EXPECT_TRUE(r.reached_end);
  EXPECT_TRUE(r.collisions.empty());
}

TEST(DriveLoop, IdenticalRunsGiveIdenticalTrajectories) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddCylinder(world, Vec2(10, 4), 0.4, 3.0, "tree");
  DriveOptions o;  // LiDAR on, with noise, to cover the sensor path too
  o.lidar.range_noise_stddev_m = 0.02;
  o.lidar.azimuth_samples = 180;
  const Path2 path = testing::CircleArc(Vec2(kStartX, 5), 5.0, -kPi / 2, kPi, 60);
  const DriveResult a = RunDrive(world, path, o);
  const DriveResult b = RunDrive(world, path, o);
  ASSERT_TRUE(a.reached_end);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    ASSERT_EQ(a.trajectory[i].position_m, b.trajectory[i].position_m) << i;
    ASSERT_EQ(a.trajectory[i].yaw_rad, b.trajectory[i].yaw_rad) << i;
    ASSERT_EQ(a.trajectory[i].speed_mps, b.trajectory[i].speed_mps) << i;
  }
  EXPECT_EQ(a.travel_distance_m, b.travel_distance_m);
  EXPECT_GT(a.lidar_scans, 0);
}

TEST(DriveLoop, RejectsWaypointsOutsideTheWorldAndBadRates) {
  EXPECT_THROW(RunDrive(worlds::MakeFlatWorld(), {Vec2(0, 0), Vec2(500, 0)}, NoLidar()), InputError);
  DriveOptions o = NoLidar();
  o.control_rate_hz = 33.0;  // does not divide 200 Hz
  EXPECT_THROW(RunDrive(worlds::MakeFlatWorld(), {Vec2(0, 0), Vec2(5, 0)}, o), InputError);
}

}  // namespace
}  // namespace fpas::app
