// The seeded procedural worlds: deterministic per seed, different across seeds, shaped like
// their description, and every default goal reachable with full knowledge.

#include <gtest/gtest.h>

#include <sstream>

#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/procedural.h"
#include "fpas/worlds/registry.h"

namespace fpas::worlds {
namespace {

/// Every number of a world, printed: equal strings <=> identical worlds.
std::string Fingerprint(const WorldSpec& w) {
  std::ostringstream os;
  os.precision(17);
  os << w.name << w.bounds.min_m.transpose() << w.bounds.max_m.transpose() << w.terrain.cols << w.terrain.rows;
  for (float h : w.terrain.heights_m) os << ' ' << h;
  for (const auto& b : w.boxes) os << b.T_world_box.matrix() << b.half_extents_m.transpose() << b.name;
  for (const auto& c : w.cylinders) os << c.center_m.transpose() << c.radius_m << c.height_m << c.name;
  os << w.start.position_m.transpose() << w.start.yaw_rad;
  for (const auto& g : w.goals) os << g.transpose();
  return os.str();
}

class BuiltinWorldTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinWorldTest, SameSeedSameWorldOtherSeedOtherWorld) {
  const std::string a = Fingerprint(MakeBuiltinWorld(GetParam(), 7));
  EXPECT_EQ(a, Fingerprint(MakeBuiltinWorld(GetParam(), 7)));
  EXPECT_NE(a, Fingerprint(MakeBuiltinWorld(GetParam(), 8)));
}

TEST_P(BuiltinWorldTest, DefaultGoalsAreReachable) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const WorldSpec w = LoadWorld(GetParam(), seed);  // also checks start and goals are free
    const GroundTruth t = ComputeGroundTruth(w);
    for (const GoalLeg& leg : t.legs) EXPECT_TRUE(leg.optimum.reachable) << GetParam() << " seed " << seed << ": " << leg.problem;
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, BuiltinWorldTest, ::testing::Values("forest", "forest-small", "tunnel", "garage"));

TEST(Forest, ShapedLikeAede) {
  const WorldSpec w = MakeBuiltinWorld("forest", 1);
  EXPECT_EQ(w.bounds.Size(), Vec2(150, 150));
  EXPECT_EQ(w.goals.size(), 3u);
  EXPECT_EQ(w.cylinders.size(), 2u * 340);  // trunk + canopy per tree
  EXPECT_EQ(w.boxes.size(), 24u + 3);        // walls + buildings
  const auto [lo, hi] = std::minmax_element(w.terrain.heights_m.begin(), w.terrain.heights_m.end());
  EXPECT_GT(*hi - *lo, 0.3f);  // uneven...
  GroundTruthOptions gentle;
  gentle.max_slope_rad = DegToRad(6.0);  // docs/worlds.md promises < 6 deg
  gentle.clearance_m = 1e9;  // only the slope test: a band no obstacle reaches
  gentle.band_top_m = 2e9;
  EXPECT_EQ(RasterizeObstacles(w, gentle).OccupiedCount(), 0u);  // ... but gentle
  for (std::size_t k = 1; k < w.cylinders.size(); k += 2) {
    EXPECT_GE(w.cylinders[k].center_m.z() - 0.5 * w.cylinders[k].height_m - w.terrain.HeightAt(w.cylinders[k].center_m.head<2>()), 2.2 - 1e-9);
  }
  // Mostly open: well under a tenth of the ground is blocked at the vehicle's height.
  const OccupancyGrid2 grid = RasterizeObstacles(w, GroundTruthOptions{});
  EXPECT_LT(static_cast<double>(grid.OccupiedCount()) / grid.occupied.size(), 0.05);
}

TEST(Tunnel, CorridorsWithCeilingsAndDeadEnds) {
  const WorldSpec w = MakeBuiltinWorld("tunnel", 1);
  EXPECT_EQ(w.goals.size(), 4u);
  EXPECT_GT(w.bounds.Size().minCoeff(), 150.0);
  std::size_t ceilings = 0;
  for (const BoxObstacle& b : w.boxes) {
    if (b.name.rfind("ceiling", 0) == 0) {
      ++ceilings;
      EXPECT_NEAR(b.T_world_box.translation().z() - b.half_extents_m.z(), 2.8, 1e-9);
    }
  }
  EXPECT_GT(ceilings, 20u);
  // Under a ceiling is free space; corridors are 3-6 m wide: the start's corridor leaves room
  // for the vehicle but not 3 m of it sideways both ways.
  GroundTruthOptions options;
  const OccupancyGrid2 grid = RasterizeObstacles(w, options);
  EXPECT_FALSE(grid.BlockedAt(w.start.position_m));
  // Each goal is a dead end: of the 4 directions, 3 hit a wall within 3.5 m (half the widest
  // corridor plus a margin), the fourth runs on down the corridor.
  for (const Vec2& g : w.goals) {
    int walls = 0;
    for (const Vec2& d : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)}) {
      bool hit = false;
      for (double r = 0.1; r <= 3.5 && !hit; r += 0.1) hit = grid.BlockedAt(g + r * d);
      walls += hit ? 1 : 0;
    }
    EXPECT_EQ(walls, 3) << g.transpose();
  }
  // The optimum is far longer than the straight lines: a maze.
  const GroundTruth t = ComputeGroundTruth(w);
  double straight = 0.0;
  for (const GoalLeg& leg : t.legs) straight += (leg.to - leg.from).norm();
  EXPECT_GT(t.total_length_m, 2.0 * straight);
}

TEST(Garage, TheNarrowPassageIsTheShortcut) {
  const WorldSpec w = MakeBuiltinWorld("garage", 1);
  ASSERT_EQ(w.goals.size(), 2u);
  const double with_passage = ComputeGroundTruth(w).legs[0].optimum.length_m;
  // A vehicle too wide for the 1.3 m passage (radius 0.7 m) must take the doors round the back.
  GroundTruthOptions wide;
  wide.inflation_radius_m = 0.7;
  const GroundTruth detour = ComputeGroundTruth(w, wide);
  ASSERT_TRUE(detour.legs[0].optimum.reachable) << detour.legs[0].problem;
  EXPECT_GT(detour.legs[0].optimum.length_m, 1.5 * with_passage);
  // Goal 2 is up on the deck, reached by the ramp.
  EXPECT_NEAR(w.terrain.HeightAt(w.goals[1]), 1.5, 1e-6);
}

TEST(Garage, RampIsClimbable) {
  const WorldSpec w = MakeBuiltinWorld("garage", 1);
  const double slope = (w.terrain.HeightAt(Vec2(-29, 29)) - w.terrain.HeightAt(Vec2(-29, 23))) / 6.0;
  EXPECT_NEAR(RadToDeg(std::atan(slope)), RadToDeg(std::atan(1.5 / 8.0)), 1e-6);
  EXPECT_LE(RadToDeg(std::atan(slope)), 12.0);
}

TEST(ForestSmall, IsSmall) {
  const WorldSpec w = MakeBuiltinWorld("forest-small", 1);
  EXPECT_EQ(w.bounds.Size(), Vec2(40, 40));
  EXPECT_LT(ComputeGroundTruth(w).total_length_m, 120.0);
}

}  // namespace
}  // namespace fpas::worlds
