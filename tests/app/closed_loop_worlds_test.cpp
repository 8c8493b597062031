// Closed-loop FPAS on the real Bullet vehicle in small hand-made worlds: a maze with a dead end
// and a garage-like hall, with and without injected odometry drift (issue 4's "planner against
// physics drift"). Each test drives one short episode; the optimum comes from the ground truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "../support/test_worlds.h"
#include "fpas/app/harness/episode.h"
#include "fpas/worlds/ground_truth.h"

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

}  // namespace
}  // namespace fpas::app
