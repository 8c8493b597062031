// Planner episodes on the real Bullet vehicle ("planner against physics drift"), in small worlds.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/test_worlds.h"
#include "fpas/app/episode.h"
#include "fpas/app/episode_video.h"
#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {
namespace {

/// Flat ground with a 10 m wall across the straight line to the goal.
worlds::WorldSpec WallWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.name = "wall";
  testing::AddBox(world, Vec3(10, -5, 0), Vec3(10.4, 5, 2.5), "wall");
  world.goals = {Vec2(20, 0)};
  return world;
}

EpisodeOptions ShortEpisode() {
  EpisodeOptions o;
  o.max_sim_time_s = 90.0;
  return o;
}

TEST(Episode, GoesAroundAWallToTheGoalWithoutCollision) {
  const EpisodeResult r = RunEpisode(WallWorld(), ShortEpisode(), {22.0});
  ASSERT_EQ(r.goals.size(), 1u);
  EXPECT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.goals[0].travel_distance_m, 20.0);  // the wall forces a detour
  EXPECT_LT(r.goals[0].travel_distance_m, 2.0 * 22.0);
  EXPECT_GT(r.goals[0].planner_cycles, 10);
  EXPECT_EQ(r.goals[0].optimal_distance_m, 22.0);
}

TEST(Episode, TheDefaultWorldForestSmallReachesAllThreeGoals) {
  // The README's main job, as a test: every goal, no collision (seed 1; see docs/performance.md).
  const worlds::WorldSpec world = worlds::MakeBuiltinWorld("forest-small", 1);
  EpisodeOptions o;
  o.record_trajectory = false;
  const EpisodeResult r = RunEpisode(world, o);
  EXPECT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_EQ(r.goals.size(), 3u);
  for (const GoalMetrics& g : r.goals) EXPECT_TRUE(g.reached) << "goal " << g.index << ": " << g.status;
  EXPECT_LT(r.travel_distance_m, 1.5 * 88.35);  // the omniscient optimum is 88.35 m
}

TEST(Episode, SameSeedSameMetrics) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(12, 4)};
  EpisodeOptions o = ShortEpisode();
  o.lidar.range_noise_stddev_m = 0.01;
  const EpisodeResult a = RunEpisode(world, o), b = RunEpisode(world, o);
  ASSERT_TRUE(a.success) << a.end_reason;
  EXPECT_EQ(a.travel_distance_m, b.travel_distance_m);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.goals[0].graph_nodes, b.goals[0].graph_nodes);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_EQ(a.trajectory.back().position_m, b.trajectory.back().position_m);
}

TEST(Episode, ReachesTheGoalWithInjectedOdometryDrift) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(15, 5)};
  EpisodeOptions o = ShortEpisode();
  o.drift.scale_error = 0.02;           // 2 % odometry scale error
  o.drift.yaw_drift_rad_per_m = 0.002;  // ~0.1 deg of heading error per metre
  const EpisodeResult r = RunEpisode(world, o);
  ASSERT_TRUE(r.success) << r.end_reason;
  // The planner believes it is within 1 m of the goal; the truth is off by the accumulated drift
  // (~2 % of 16 m plus the heading error's sweep): within 1.5 m.
  EXPECT_LT(r.goals[0].final_distance_to_goal_m, 1.5);
}

TEST(Episode, EndsAsStalledWhenTheVehicleStaysInOnePlace) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(30, 0)};
  EpisodeOptions o = ShortEpisode();
  o.stall_timeout_s = 4.0;
  o.stall_radius_m = 50.0;  // 30 m away, so "staying in one place" for 4 s is certain
  const EpisodeResult r = RunEpisode(world, o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.goals[0].status, "stalled");
  EXPECT_NEAR(r.sim_time_s, 4.0, 0.05);
  EXPECT_NE(r.end_reason.find("stalled"), std::string::npos) << r.end_reason;
  o.stall_radius_m = 0.0;
  EXPECT_THROW(RunEpisode(world, o), InputError);
}

TEST(Episode, MetricsJsonCarriesTheDocumentedFields) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(6, 0)};
  const EpisodeResult r = RunEpisode(world, ShortEpisode(), {6.0});
  const nlohmann::json json = nlohmann::json::parse(MetricsJson(r));
  for (const char* key : {"world", "planner", "seed", "collisions", "success", "wall_time_s", "sim_time_s"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  ASSERT_EQ(json["goals"].size(), 1u);
  for (const char* key : {"reached", "travel_distance_m", "planner_time_ms_mean", "planner_time_ms_median",
                          "map_update_ms_median", "graph_nodes", "sim_time_s", "optimal_distance_m"}) {
    EXPECT_TRUE(json["goals"][0].contains(key)) << key;
  }
  EXPECT_EQ(json["goals"][0]["reached"], true);
  EXPECT_EQ(json["world"], "flat");
}

TEST(Episode, RejectsAWorldWithoutGoalsAndAnUnknownPlanner) {
  EXPECT_THROW(RunEpisode(worlds::MakeFlatWorld(), ShortEpisode()), InputError);
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(5, 0)};
  EpisodeOptions o = ShortEpisode();
  o.planner = "astar-magic";
  EXPECT_THROW(RunEpisode(world, o), InputError);
}

}  // namespace
}  // namespace fpas::app

namespace fpas::app {
namespace {

TEST(EpisodeVideo, FilmingDoesNotChangeTheRunAndWritesTheClip) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(6, 2)};
  EpisodeOptions o;
  o.max_sim_time_s = 60.0;
  const EpisodeResult plain = RunEpisode(world, o);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_episode_video_test.mp4";
  std::filesystem::remove(file);
  EpisodeVideo video(world, {file, 5, 96, 64, CameraMode::kTop});
  const EpisodeResult filmed = RunEpisode(world, o, {}, &video);
  video.Finish();
  ASSERT_TRUE(plain.success) << plain.end_reason;
  EXPECT_EQ(plain.travel_distance_m, filmed.travel_distance_m);
  EXPECT_EQ(plain.sim_time_s, filmed.sim_time_s);
  EXPECT_EQ(plain.goals[0].graph_nodes, filmed.goals[0].graph_nodes);
  const render::VideoInfo info = render::ProbeVideo(file);
  EXPECT_EQ(info.width, 96);
  EXPECT_EQ(info.height, 64);
  EXPECT_NEAR(info.frames, filmed.sim_time_s * 5.0, 1.5);  // one frame per 0.2 s of sim time
}

TEST(EpisodeVideo, BadSettingsAreInputErrors) {
  int w = 0, h = 0;
  EXPECT_THROW(ParseResolution("1281x720", &w, &h), InputError);
  EXPECT_THROW(ParseResolution("big", &w, &h), InputError);
  ParseResolution("1280x720", &w, &h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  EXPECT_THROW(ParseCameraMode("drone"), InputError);
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  EXPECT_THROW(EpisodeVideo(world, {"/tmp/clip.avi", 30, 64, 48, CameraMode::kChase}), InputError);
  EXPECT_THROW(EpisodeVideo(world, {"/proc/none/clip.mp4", 30, 64, 48, CameraMode::kChase}), InputError);
}

}  // namespace
}  // namespace fpas::app
