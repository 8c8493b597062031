// The motion guard's map: obstacle cells as precise as their hits (sub-cells), from a synthetic
// scan of a wall (no Bullet).

#include <gtest/gtest.h>

#include <memory>

#include "fpas/app/harness/grid_footprint_map.h"
#include "fpas/planner/occupancy_map.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::app {
namespace {

using planner::testing::Box;
using planner::testing::LidarLayout;
using planner::testing::SimulateScan;
using planner::testing::SyntheticWorld;

// A wall whose face at x = 6.05 m lies inside the obstacle cell [6.0, 6.3) (0.3 m cells).
std::unique_ptr<planner::OccupancyMap> ScannedWall() {
  SyntheticWorld world;
  world.boxes.push_back(Box{Vec3(6.05, -5.0, 0.0), Vec3(6.35, 5.0, 2.6)});
  auto map = std::make_unique<planner::OccupancyMap>();
  LidarLayout layout;
  layout.azimuth_samples = 900;
  for (int i = 0; i < 3; ++i) map->InsertScan(SimulateScan(world, Vec3(0.15 + 0.1 * i, 0.15, 0.75), layout));
  return map;
}

TEST(SubCellHits, AWallFaceSetsOnlyTheSubCellsItLiesIn) {
  const auto owned = ScannedWall();
  const planner::OccupancyMap& map = *owned;
  const planner::CellIndex wall_cell = map.Grid().IndexOf(Vec2(6.1, 0.1));
  ASSERT_EQ(map.Grid().State(wall_cell), planner::CellState::kObstacle);
  const std::uint64_t mask = map.BodyHits().Mask(wall_cell);
  ASSERT_NE(mask, 0U);
  // The face at 6.05 m is 0.05 m into the cell: sub-column 1 of 8 (0.0375-0.075 m), nothing else.
  for (int bit = 0; bit < 64; ++bit) {
    if ((mask >> bit & 1U) != 0) {
      EXPECT_EQ(bit % planner::SubCellHits::kSide, 1) << "bit " << bit;
    }
  }
  EXPECT_EQ(map.BodyHits().Mask(map.Grid().IndexOf(Vec2(3.0, 0.1))), 0U);  // free floor: no body-height hits
}

TEST(GridFootprintMap, AnObstacleCellBlocksOnlyWhereItsHitsAre) {
  const auto owned = ScannedWall();
  const planner::OccupancyMap& map = *owned;
  vehicles::VehicleParams rover;  // 0.8 x 0.6 m body, 0.6 m wheelbase: the nose 0.7 m ahead of the rear axle
  GridFootprintMap footprint(map, rover, 0.0);
  footprint.BeginCheck({Vec2(0.0, 0.1), 0.0});
  // The nose 1 cm into the wall's cell but short of its face: the cell alone would block it.
  const Pose2 nose_in_the_cell{Vec2(6.01 - 0.7, 0.1), 0.0};
  EXPECT_FALSE(map.Grid().FootprintClear(nose_in_the_cell.position_m + Vec2(0.3, 0.0), 0.0, planner::Footprint{0.8, 0.6, 0.0}));
  EXPECT_FALSE(footprint.Blocked(nose_in_the_cell));
  // At the face, it blocks.
  EXPECT_TRUE(footprint.Blocked({Vec2(6.06 - 0.7, 0.1), 0.0}));
  // Turned along the wall just in front of it: clear.
  EXPECT_FALSE(footprint.Blocked({Vec2(5.6, -1.0), kPi / 2.0}));
}

TEST(GridFootprintMap, WhatTheBodyTouchesAlreadyDoesNotHoldItThere) {
  const auto owned = ScannedWall();
  const planner::OccupancyMap& map = *owned;
  vehicles::VehicleParams rover;
  GridFootprintMap footprint(map, rover, 0.05);
  // Side-on to the wall, the padded body reaching 2 cm into the face.
  const Pose2 beside{Vec2(6.05 - 0.35 + 0.02, -1.0), kPi / 2.0};
  ASSERT_TRUE(footprint.Blocked(beside));
  footprint.BeginCheck(beside);
  EXPECT_FALSE(footprint.Blocked(beside));
  // Sliding along it touches new sub-cells of the same face: still blocked...
  EXPECT_TRUE(footprint.Blocked({beside.position_m + Vec2(0.0, 0.5), kPi / 2.0}));
  // ...moving away from it does not...
  EXPECT_FALSE(footprint.Blocked({beside.position_m + Vec2(-0.3, 0.0), kPi / 2.0}));
  // ...and pushing further into it does, however far (what it touched stays an obstacle).
  for (double push_m : {0.05, 0.1, 0.2, 0.3}) EXPECT_TRUE(footprint.Blocked({beside.position_m + Vec2(push_m, 0.0), kPi / 2.0})) << push_m;
}

}  // namespace
}  // namespace fpas::app
