// Closed-loop FPAS on the real Bullet vehicle in small hand-made worlds: a maze with a dead end
// and a garage-like hall, with and without injected odometry drift (issue 4's "planner against
// physics drift"). Each test drives one short episode; the optimum comes from the ground truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/test_worlds.h"
#include "fpas/app/harness/episode.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {
namespace {

std::vector<double> OptimalLegs(const worlds::WorldSpec& world) {
  std::vector<double> legs;
  for (const worlds::GoalLeg& leg : worlds::ComputeGroundTruth(world, {}).legs) {
    EXPECT_TRUE(leg.optimum.reachable) << leg.problem;
    EXPECT_TRUE(leg.problem.empty()) << leg.problem;
    legs.push_back(leg.optimum.length_m);
  }
  return legs;
}

EpisodeOptions Budget(double sim_time_s) {
  EpisodeOptions o;
  o.max_sim_time_s = sim_time_s;
  o.record_trajectory = false;
  return o;
}

TEST(ClosedLoop, BacksOutOfTheMazesDeadEndAndReachesTheGoal) {
  const worlds::WorldSpec world = testing::MazeWithDeadEndWorld();
  const std::vector<double> optimal = OptimalLegs(world);
  EpisodeOptions o = Budget(240.0);
  o.record_trajectory = true;
  const EpisodeResult r = RunEpisode(world, o, optimal);
  std::printf("maze: travel %.1f m, optimal %.1f m, sim %.1f s, %d replanning cycles\n", r.travel_distance_m, optimal[0],
              r.sim_time_s, r.goals[0].replanning_cycles);
  ASSERT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  // The vehicle went into the corridor's far end (where the pocket is seen to be closed)...
  double deepest_x_in_corridor_m = -1e9;
  for (const TrajectorySample& s : r.trajectory) {
    if (s.position_m.y() < 2.0) deepest_x_in_corridor_m = std::max(deepest_x_in_corridor_m, s.position_m.x());
  }
  EXPECT_GT(deepest_x_in_corridor_m, 10.0) << "the dead end was never entered: this test no longer tests backing out";
  // ...and came back out: the detour costs about twice the corridor, not a wander.
  EXPECT_LT(r.travel_distance_m, 3.5 * optimal[0]);
}

TEST(ClosedLoop, FindsTheGoalBehindTheLongerBranchPastTwoDeadEndsAndALoop) {
  const worlds::WorldSpec world = testing::TwoDeadEndsAndALoopWorld();
  const std::vector<double> optimal = OptimalLegs(world);
  const EpisodeResult r = RunEpisode(world, Budget(300.0), optimal);
  std::printf("two dead ends and a loop: travel %.1f m, optimal %.1f m, sim %.1f s, %d replanning cycles, %d "
              "collisions\n",
              r.travel_distance_m, optimal[0], r.sim_time_s, r.goals[0].replanning_cycles, r.collisions);
  ASSERT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LT(r.travel_distance_m, 4.0 * optimal[0]) << "a wander, not two dead ends";
}

TEST(ClosedLoop, CrossesTheGarageHallUnderItsCeilingThroughTheDoorAndBack) {
  const worlds::WorldSpec world = testing::GarageLikeWorld();
  const std::vector<double> optimal = OptimalLegs(world);
  const EpisodeResult r = RunEpisode(world, Budget(200.0), optimal);
  std::printf("garage-like: travel %.1f m, optimal %.1f m, sim %.1f s\n", r.travel_distance_m, optimal[0] + optimal[1], r.sim_time_s);
  ASSERT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_EQ(r.goals.size(), 2u);
  // The ceiling is not an obstacle and the door is wide enough: close to the optimum both ways.
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(r.goals[i].travel_distance_m, 1.6 * optimal[i]) << "goal " << i + 1;
}

TEST(ClosedLoop, TheMazeWithOdometryDriftEndsWithinTheDriftTolerance) {
  const worlds::WorldSpec world = testing::MazeWithDeadEndWorld();
  EpisodeOptions o = Budget(240.0);
  // The maze's map is drawn with the drifting estimate, walls seen twice drift apart, and the
  // U-turn at the corridor's end leaves little room: at 0.5 % and 0.0005 rad/m, seeds 1-4 all
  // reach the goal (one touches the corridor wall); at 1 % and 0.001 rad/m, 3 of 4 do.
  o.drift.scale_error = 0.005;           // 0.5 % odometry scale error
  o.drift.yaw_drift_rad_per_m = 0.0005;  // 0.03 deg of heading error per metre driven
  const EpisodeResult r = RunEpisode(world, o, OptimalLegs(world));
  ASSERT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  // The planner stops within 1 m of the goal in its own (drifted) frame. After ~55 m, 0.5 % of
  // scale and ~0.03 rad of heading put the truth up to ~0.8 m further: within 2 m in all.
  EXPECT_LT(r.goals[0].final_distance_to_goal_m, 2.0);
}

TEST(ClosedLoop, TheGarageWithOdometryDriftEndsWithinTheDriftTolerance) {
  const worlds::WorldSpec world = testing::GarageLikeWorld();
  EpisodeOptions o = Budget(200.0);
  o.drift.scale_error = 0.01;
  o.drift.yaw_drift_rad_per_m = 0.001;
  const EpisodeResult r = RunEpisode(world, o, OptimalLegs(world));
  ASSERT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  for (const GoalMetrics& g : r.goals) EXPECT_LT(g.final_distance_to_goal_m, 2.5) << "goal " << g.index;
}

// The office floor (worlds/examples/office.yaml): a start facing a dead end, 1.82 m corridors,
// 90-degree turns, a 1.22 m door. Every planner drives it without touching anything; every
// planner but far reaches the goal (far follows corridor A toward the goal's x past the turn
// north and then finds no path: the FPAS-robustness issue's, not the driving's).
class OfficeLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(OfficeLoop, DrivesTheOfficeWithoutTouchingAnything) {
  const worlds::WorldSpec world =
      worlds::LoadWorld((std::filesystem::path(FPAS_SOURCE_DIR) / "worlds" / "examples" / "office.yaml").string(), 1);
  const std::vector<double> optimal = OptimalLegs(world);
  EpisodeOptions o = Budget(120.0);
  o.planner = GetParam();
  const EpisodeResult r = RunEpisode(world, o, optimal);
  std::printf("office, %s: %s, travel %.1f m (optimal %.1f m), %d collisions, min clearance %.2f m, sim %.1f s\n",
              o.planner.c_str(), r.end_reason.c_str(), r.travel_distance_m, optimal[0], r.collisions, r.min_clearance_m,
              r.sim_time_s);
  EXPECT_EQ(r.collisions, 0);
  if (o.planner != "far") {
    EXPECT_TRUE(r.success) << r.end_reason;
    EXPECT_LT(r.travel_distance_m, 1.5 * optimal[0]);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, OfficeLoop,
                         ::testing::Values("fpas", "fpas-paper", "fpas-fixed", "dsvp-rrt", "far", "grid", "oracle"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// Every world file under worlds/examples drives: within 30 s of simulated time the vehicle gets
// at least 10 m closer to its first goal (grid planner, seed 1). A world whose data lives in
// ../shared is skipped, with a message, when ../shared is absent.
TEST(ClosedLoop, EveryExampleWorldDrivesTenMetresTowardItsFirstGoalIn30s) {
  const std::filesystem::path examples = std::filesystem::path(FPAS_SOURCE_DIR) / "worlds" / "examples";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(examples)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  std::vector<std::string> skipped;
  for (const std::filesystem::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().find("shared/") != std::string::npos && !std::filesystem::exists(FPAS_SHARED_DIR)) {
      skipped.push_back(file.filename().string());
      continue;
    }
    const worlds::WorldSpec world = worlds::LoadWorld(file.string(), 1);
    ASSERT_FALSE(world.goals.empty());
    EpisodeOptions o = Budget(30.0);
    o.planner = "grid";
    o.record_trajectory = true;
    const EpisodeResult r = RunEpisode(world, o);
    const Vec2 goal = world.goals.front();
    const double start_distance = (world.start.position_m - goal).norm();
    double closest = start_distance;
    for (const TrajectorySample& s : r.trajectory) closest = std::min(closest, (s.position_m.head<2>() - goal).norm());
    std::printf("%s: %.1f m closer to goal 1 (of %.1f m) in %.1f s, %d collisions, %s\n", file.filename().c_str(),
                start_distance - closest, start_distance, r.sim_time_s, r.collisions, r.end_reason.c_str());
    EXPECT_GE(start_distance - closest, std::min(10.0, start_distance - 0.5)) << r.end_reason;
  }
  if (!skipped.empty()) {
    std::string names;
    for (const std::string& name : skipped) names += " " + name;
    GTEST_SKIP() << "data not found at " << FPAS_SHARED_DIR << " for" << names
                 << " (public data; place it beside the project to run them)";
  }
}

}  // namespace
}  // namespace fpas::app
