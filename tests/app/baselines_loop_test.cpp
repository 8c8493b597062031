// Every baseline planner in the closed loop on the real Bullet vehicle, in the small test worlds:
// the wall world (a detour around a 10 m wall) and forest-small (the README's main job, three
// goals). FPAS itself is covered by episode_test.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "../support/test_worlds.h"
#include "fpas/app/harness/episode.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {
namespace {

class BaselineLoop : public ::testing::TestWithParam<std::string> {};

void Print(const EpisodeResult& r) {
  std::printf("%s in %s: %s, travel %.2f m (optimal %.2f m), %d collisions, sim %.1f s, wall %.1f s\n",
              r.planner.c_str(), r.world.c_str(), r.end_reason.c_str(), r.travel_distance_m, r.optimal_distance_m,
              r.collisions, r.sim_time_s, r.wall_time_s);
  for (const GoalMetrics& g : r.goals) {
    std::printf("  goal %d: %s, %.2f m (optimal %.2f m), plan median %.2f ms, graph %zu nodes\n", g.index,
                ToString(g.status), g.travel_distance_m, g.optimal_distance_m, g.planner_time_ms_median, g.graph_nodes);
  }
}

std::vector<double> Optimum(const worlds::WorldSpec& world) {
  std::vector<double> legs;
  for (const worlds::GoalLeg& leg : worlds::ComputeGroundTruth(world).legs) legs.push_back(leg.optimum.length_m);
  return legs;
}

TEST_P(BaselineLoop, GoesAroundAWallToTheGoalWithoutCollision) {
  const worlds::WorldSpec world = testing::WallWorld();
  EpisodeOptions o;
  o.planner = GetParam();
  o.max_sim_time_s = 90.0;
  o.record_trajectory = false;
  const EpisodeResult r = RunEpisode(world, o, Optimum(world));
  Print(r);
  ASSERT_EQ(r.goals.size(), 1U);
  EXPECT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.travel_distance_m, 20.0);  // the wall forces a detour
  EXPECT_LT(r.travel_distance_m, 2.0 * r.optimal_distance_m);
}

TEST_P(BaselineLoop, ReachesEveryGoalOfForestSmall) {
  const worlds::WorldSpec world = worlds::MakeBuiltinWorld("forest-small", 1);
  EpisodeOptions o;
  o.planner = GetParam();
  o.record_trajectory = false;
  const EpisodeResult r = RunEpisode(world, o, Optimum(world));
  Print(r);
  EXPECT_TRUE(r.success) << r.end_reason;
  ASSERT_EQ(r.goals.size(), 3U);
  for (const GoalMetrics& g : r.goals) EXPECT_TRUE(g.reached) << "goal " << g.index << ": " << ToString(g.status);
  EXPECT_LT(r.travel_distance_m, 2.0 * r.optimal_distance_m);
}

TEST(OracleLoop, DrivesWithinAFewPercentOfTheOptimum) {
  // The reference line: the ground truth's path, driven by the real vehicle (the goal tolerance
  // of 1 m per goal may make it a little shorter than the optimum; corner rounding longer).
  const worlds::WorldSpec world = worlds::MakeBuiltinWorld("forest-small", 1);
  EpisodeOptions o;
  o.planner = "oracle";
  o.record_trajectory = false;
  const EpisodeResult r = RunEpisode(world, o, Optimum(world));
  ASSERT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_NEAR(r.travel_distance_m, r.optimal_distance_m, 0.05 * r.optimal_distance_m);
}

INSTANTIATE_TEST_SUITE_P(Planners, BaselineLoop, ::testing::Values("fpas-fixed", "dsvp-rrt", "far", "grid", "oracle"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace fpas::app
