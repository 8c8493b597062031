// The OctoMap map and its 2.5D view, built from synthetic scans (no Bullet).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <octomap/OcTree.h>

#include "fpas/common/error.h"
#include "fpas/planner/ground_surface.h"
#include "fpas/planner/occupancy_map.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

using testing::Box;
using testing::LidarLayout;
using testing::SimulateScan;
using testing::SyntheticWorld;

const Vec3 kSensor(0.15, 0.15, 0.75);  // 0.75 m above flat ground at z = 0, mid-cell

std::unique_ptr<OccupancyMap> MapOf(const SyntheticWorld& world, int scans = 1) {
  auto map = std::make_unique<OccupancyMap>();
  LidarLayout layout;
  layout.azimuth_samples = 900;
  for (int i = 0; i < scans; ++i) map->InsertScan(SimulateScan(world, kSensor + Vec3(0.1 * i, 0.0, 0.0), layout));
  return map;
}

TEST(OccupancyMap, HitsAreOccupiedAndRaysClearFreeSpace) {
  SyntheticWorld world;
  world.boxes.push_back(Box{Vec3(6.05, -5.0, 0.0), Vec3(6.35, 5.0, 2.5)});  // a wall 6 m east
  const auto owned = MapOf(world);
  const OccupancyMap& map = *owned;
  EXPECT_EQ(map.Voxel(Vec3(6.1, 0.15, 0.75)), VoxelState::kOccupied);
  EXPECT_EQ(map.Voxel(Vec3(3.0, 0.15, 0.75)), VoxelState::kFree);
  EXPECT_EQ(map.Voxel(Vec3(8.0, 0.15, 0.75)), VoxelState::kUnknown);   // behind the wall
  // No-returns clear free space out to free_range_m (15 m), not beyond. (z = 0.45: the -1 deg
  // ring crosses it there; no ring is horizontal.)
  EXPECT_EQ(map.Voxel(Vec3(-14.0, 0.15, 0.45)), VoxelState::kFree);
  EXPECT_EQ(map.Voxel(Vec3(-16.5, 0.15, 0.45)), VoxelState::kUnknown);
  // Outside the height band nothing is inserted.
  EXPECT_EQ(map.Voxel(Vec3(-3.0, 0.15, 3.0)), VoxelState::kUnknown);
  EXPECT_EQ(map.ReferenceGroundZ(), 0.0);
}

TEST(OccupancyMap, WallIsObstacleCeilingIsNot) {
  SyntheticWorld world;
  world.ceiling_z_m = 2.6;  // a tunnel roof above the vehicle
  world.boxes.push_back(Box{Vec3(6.05, -5.0, 0.0), Vec3(6.35, 5.0, 2.6)});
  const auto owned = MapOf(world, 3);
  const OccupancyMap& map = *owned;
  const TraversabilityGrid& grid = map.Grid();
  EXPECT_EQ(grid.CellAt(Vec2(6.1, 0.1)).state, CellState::kObstacle);
  EXPECT_EQ(grid.CellAt(Vec2(3.0, 0.1)).state, CellState::kFree);
  EXPECT_EQ(grid.CellAt(Vec2(-8.0, 0.1)).state, CellState::kFree);  // under the roof
  EXPECT_EQ(grid.CellAt(Vec2(8.0, 0.1)).state, CellState::kUnknown);
  // Inflation: cells next to the wall are free but not traversable.
  EXPECT_EQ(grid.CellAt(Vec2(5.8, 0.1)).state, CellState::kFree);
  EXPECT_FALSE(grid.IsTraversableAt(Vec2(5.8, 0.1)));
  EXPECT_TRUE(grid.IsTraversableAt(Vec2(5.0, 0.1)));
  EXPECT_FALSE(grid.SegmentTraversable(Vec2(3.0, 0.1), Vec2(7.0, 0.1)));
  EXPECT_TRUE(grid.SegmentTraversable(Vec2(3.0, 0.1), Vec2(3.0, 3.1)));
}

TEST(OccupancyMap, ObservedGroundGivesTheCellItsHeight) {
  SyntheticWorld world;
  const auto owned = MapOf(world);
  const OccupancyMap& map = *owned;
  // The -15 deg ring hits the ground at ~2.8 m: a ground voxel [-0.3, 0) or [0, 0.3).
  const GridCell& cell = map.Grid().CellAt(Vec2(2.8, 0.15));
  EXPECT_EQ(cell.state, CellState::kFree);
  EXPECT_TRUE(cell.ground_observed);
  EXPECT_NEAR(cell.ground_z_m, 0.0, 0.16);
}

TEST(OccupancyMap, LowBoxIsAStepTallBoxAnObstacle) {
  SyntheticWorld world;
  // Ground heights are voxel centres (0.3 m): a ledge of 0.3-0.6 m can read as a one-voxel rise,
  // the same as a slope crossing a voxel boundary (docs/algorithm.md, "2.5D view"); a ledge
  // beyond two voxels is refused, as a step or by its occupied face.
  world.boxes.push_back(Box{Vec3(3.05, -1.0, 0.0), Vec3(4.0, 1.0, 0.65)});  // a 0.65 m step
  world.boxes.push_back(Box{Vec3(-4.0, -1.0, 0.0), Vec3(-3.15, 1.0, 1.6)}); // a 1.6 m crate
  const auto owned = MapOf(world, 3);
  const OccupancyMap& map = *owned;
  const TraversabilityGrid& grid = map.Grid();
  EXPECT_EQ(grid.CellAt(Vec2(-3.1, 0.1)).state, CellState::kObstacle);
  // The step's top is seen with free space above: free, but too high to drive onto.
  const GridCell& top = grid.CellAt(Vec2(3.5, 0.1));
  EXPECT_NE(top.state, CellState::kUnknown);
  EXPECT_FALSE(grid.SegmentTraversable(Vec2(1.5, 0.1), Vec2(3.6, 0.1)));
}

CellIndex CellOf(double x, double y) {
  return {static_cast<std::int32_t>(std::floor(x / 0.3)), static_cast<std::int32_t>(std::floor(y / 0.3))};
}

// Hits on a 3 x 3 block of 0.3 m cells around the origin's cell, 5 x 5 per cell, at z(x, y).
template <class Height>
void AddBlock(GroundSurface& surface, Height z) {
  std::vector<CellIndex> changed;
  for (int i = -7; i < 8; ++i) {
    for (int j = -7; j < 8; ++j) {
      const double x = 0.15 + 0.06 * i;
      const double y = 0.15 + 0.06 * j;
      surface.AddHit(CellOf(x, y), Vec3(x, y, z(x, y)), changed);
    }
  }
}

TEST(GroundSurface, ARootStandsItsHeightAboveFlatGround) {
  GroundSurface surface(0.3);
  AddBlock(surface, [](double, double) { return 0.0; });
  std::vector<CellIndex> changed;
  surface.AddHit({0, 0}, Vec3(0.16, 0.14, 0.17), changed);  // a root tip in the middle cell
  ASSERT_EQ(changed.size(), 1U);  // a higher high hit: only its own cell fits anew
  EXPECT_EQ(changed[0], (CellIndex{0, 0}));
  changed.clear();
  surface.AddHit({0, 0}, Vec3(0.15, 0.15, -0.05), changed);  // a lower lowest hit: the block refits
  EXPECT_EQ(changed.size(), 9U);
  EXPECT_GT(surface.ProtrusionM({0, 0}).value(), 0.17);
  EXPECT_NEAR(surface.ProtrusionM({1, 0}).value(), 0.0, 0.02);
  EXPECT_FALSE(surface.ProtrusionM({5, 5}).has_value());  // never seen
}

TEST(GroundSurface, APlanarSlopeStandsNothingAboveItsPlane) {
  // 25 deg, the steepest slope the map lets the planners drive, along a diagonal: each cell's hits
  // span 0.24 m, more than the rover's 0.12 m clearance, yet nothing stands above the plane.
  GroundSurface surface(0.3);
  const double slope = std::tan(25.0 * M_PI / 180.0) / std::sqrt(2.0);
  AddBlock(surface, [&](double x, double y) { return slope * (x + y); });
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) EXPECT_NEAR(surface.ProtrusionM({x, y}).value(), 0.0, 0.02) << x << ", " << y;
  }
}

TEST(OccupancyMap, ARootLowerThanAVoxelButAboveTheBodyIsAnObstacle) {
  // A root 6 cm wide and 0.17 m high, 3 m east: in one 0.3 m voxel with the ground, it reads as
  // ground by its column; the rover's body clears 0.12 m. A 0.06 m kerb stays drivable.
  SyntheticWorld world;
  world.boxes.push_back(Box{Vec3(3.02, -1.0, 0.0), Vec3(3.08, 1.0, 0.17)});
  world.boxes.push_back(Box{Vec3(-3.08, -1.0, 0.0), Vec3(-3.02, 1.0, 0.06)});
  for (double low_obstacle_height_m : {0.10, 0.0}) {
    OccupancyMap map([&] {
      MapOptions options;
      options.low_obstacle_height_m = low_obstacle_height_m;
      return options;
    }());
    LidarLayout layout;
    layout.azimuth_samples = 900;
    for (int i = 0; i < 6; ++i) map.InsertScan(SimulateScan(world, kSensor + Vec3(0.3 * i, 0.0, 0.0), layout));
    const GridCell& root = map.Grid().CellAt(Vec2(3.05, 0.15));
    EXPECT_EQ(root.state, low_obstacle_height_m > 0.0 ? CellState::kObstacle : CellState::kFree)
        << "low_obstacle_height_m " << low_obstacle_height_m;
    EXPECT_EQ(map.Grid().CellAt(Vec2(-3.05, 0.15)).state, CellState::kFree);
    EXPECT_EQ(map.Grid().CellAt(Vec2(2.0, 0.15)).state, CellState::kFree);
  }
}

TEST(OccupancyMap, SaturatedFreeSpaceStillTakesNewHitsAndClearsAgain) {
  // Free space saturated over many scans, then a wall appears, then it goes away again: the
  // saturated-free shortcut must neither hide the hits nor keep the wall forever.
  SyntheticWorld empty;
  SyntheticWorld walled;
  walled.boxes.push_back(Box{Vec3(5.05, -3.0, 0.0), Vec3(5.35, 3.0, 2.5)});
  // The voxels only: the low-obstacle record keeps what it saw (a static world's assumption).
  MapOptions voxels_only;
  voxels_only.low_obstacle_height_m = 0.0;
  OccupancyMap map(voxels_only);
  const Vec2 wall_cell(4.95, 0.15);  // the voxel [4.8, 5.1) holds the face at x = 5.05
  for (int i = 0; i < 10; ++i) map.InsertScan(SimulateScan(empty, kSensor));
  EXPECT_EQ(map.Grid().CellAt(wall_cell).state, CellState::kFree);
  EXPECT_EQ(map.Voxel(Vec3(4.95, 0.15, 0.75)), VoxelState::kFree);
  for (int i = 0; i < 4; ++i) map.InsertScan(SimulateScan(walled, kSensor));
  EXPECT_EQ(map.Voxel(Vec3(4.95, 0.15, 0.75)), VoxelState::kOccupied);
  EXPECT_EQ(map.Grid().CellAt(wall_cell).state, CellState::kObstacle);
  for (int i = 0; i < 20; ++i) map.InsertScan(SimulateScan(empty, kSensor));
  EXPECT_EQ(map.Voxel(Vec3(4.95, 0.15, 0.75)), VoxelState::kFree);
  EXPECT_EQ(map.Grid().CellAt(wall_cell).state, CellState::kFree);
  EXPECT_TRUE(map.Grid().IsTraversableAt(wall_cell));
}

TEST(OccupancyMap, UpdateVoxelsDerivesColumnsDirectly) {
  OccupancyMap map;
  // A column at (1.05, 1.05): ground voxel occupied, free above -> free ground cell.
  map.UpdateVoxels({Vec3(1.05, 1.05, -0.15)}, {Vec3(1.05, 1.05, 0.45), Vec3(1.05, 1.05, 0.75)}, 0.0);
  EXPECT_EQ(map.Grid().CellAt(Vec2(1.05, 1.05)).state, CellState::kFree);
  EXPECT_TRUE(map.Grid().CellAt(Vec2(1.05, 1.05)).ground_observed);
  EXPECT_FLOAT_EQ(map.Grid().CellAt(Vec2(1.05, 1.05)).ground_z_m, -0.15F);
  // A column occupied in the body band -> obstacle.
  map.UpdateVoxels({Vec3(2.05, 1.05, 0.75)}, {}, 0.0);
  EXPECT_EQ(map.Grid().CellAt(Vec2(2.05, 1.05)).state, CellState::kObstacle);
  // Occupied only above the clearance (a canopy at 2 m) -> still unknown, not an obstacle.
  map.UpdateVoxels({Vec3(3.05, 1.05, 2.05)}, {}, 0.0);
  EXPECT_EQ(map.Grid().CellAt(Vec2(3.05, 1.05)).state, CellState::kUnknown);
}

// A 10 deg ramp rising away from 16 m (beyond the 15 m free range) as 0.3 m steps, and a wall
// 20 m the other way. Nothing is cleared out there, so every ramp column holds one hit.
int CountObstacleCells(const OccupancyMap& map, double x_from_m, double x_to_m) {
  int obstacles = 0;
  for (double x = x_from_m; x < x_to_m; x += 0.3) {
    for (double y = -2.85; y < 3.0; y += 0.3) obstacles += map.Grid().CellAt(Vec2(x, y)).state == CellState::kObstacle;
  }
  return obstacles;
}

TEST(OccupancyMap, FarRampHitsStayUnknownWhenFarObstaclesNeedASpan) {
  SyntheticWorld world;
  for (int i = 0; i < 40; ++i) {
    const double x0 = 16.0 + 0.3 * i;
    world.boxes.push_back(Box{Vec3(x0, -3.0, 0.0), Vec3(x0 + 0.3, 3.0, (x0 + 0.3 - 16.0) * std::tan(DegToRad(10.0)))});
  }
  world.boxes.push_back(Box{Vec3(-20.35, -3.0, 0.0), Vec3(-20.05, 3.0, 2.5)});
  auto map_of = [&](bool need_span) {
    MapOptions options;
    options.far_obstacles_need_span = need_span;
    auto map = std::make_unique<OccupancyMap>(options);
    LidarLayout layout;
    layout.azimuth_samples = 900;
    for (int i = 0; i < 3; ++i) map->InsertScan(SimulateScan(world, kSensor + Vec3(0.1 * i, 0.0, 0.0), layout));
    return map;
  };
  const auto hits_alone = map_of(false);
  const auto need_span = map_of(true);
  // Hits alone: the ramp reads as a wall across the way up.
  EXPECT_GT(CountObstacleCells(*hits_alone, 17.0, 28.0), 10);
  // Needing a span: the ramp stays unknown (a frontier to come back to), the wall is still a wall.
  EXPECT_EQ(CountObstacleCells(*need_span, 17.0, 28.0), 0);
  EXPECT_GT(CountObstacleCells(*need_span, -20.4, -19.9), 5);
  EXPECT_EQ(CountObstacleCells(*need_span, -20.4, -19.9), CountObstacleCells(*hits_alone, -20.4, -19.9));
}

// Voxel columns as the LiDAR leaves them on a ramp (reference ground z = 0): the deck over the
// lower level is hit at 1.05 m, rays passed under it, and its floor is too low to be seen.
TEST(OccupancyMap, AnOverhangOverUnseenGroundIsUnknownWhenAskedTo) {
  for (const bool overhangs_unknown : {false, true}) {
    SCOPED_TRACE(overhangs_unknown ? "overhangs unknown" : "overhangs obstacles");
    MapOptions options;
    options.overhangs_unknown = overhangs_unknown;
    OccupancyMap map(options);
    // The overhang: free at 0.45 and 0.75, occupied at 1.05.
    map.UpdateVoxels({Vec3(2.05, 1.05, 1.05)}, {Vec3(2.05, 1.05, 0.45), Vec3(2.05, 1.05, 0.75)}, 0.0);
    EXPECT_EQ(map.Grid().CellAt(Vec2(2.05, 1.05)).state, overhangs_unknown ? CellState::kUnknown : CellState::kObstacle);
    // A wall: occupied from 0.45 up, nothing passed under it.
    map.UpdateVoxels({Vec3(3.05, 1.05, 0.45), Vec3(3.05, 1.05, 0.75), Vec3(3.05, 1.05, 1.05)}, {}, 0.0);
    EXPECT_EQ(map.Grid().CellAt(Vec2(3.05, 1.05)).state, CellState::kObstacle);
    // A low beam over observed ground (occupied -0.15, free 0.45, occupied 1.05): the car does
    // not fit under it, so it stays an obstacle either way.
    map.UpdateVoxels({Vec3(4.05, 1.05, -0.15), Vec3(4.05, 1.05, 1.05)}, {Vec3(4.05, 1.05, 0.45)}, 0.0);
    EXPECT_EQ(map.Grid().CellAt(Vec2(4.05, 1.05)).state, CellState::kObstacle);
  }
}

TEST(OccupancyMap, WritesABinaryOctreeOctovisCanOpen) {
  SyntheticWorld world;
  world.boxes.push_back(Box{Vec3(6.05, -5.0, 0.0), Vec3(6.35, 5.0, 2.5)});
  auto owned = MapOf(world);
  OccupancyMap& map = *owned;
  const std::string path = (std::filesystem::temp_directory_path() / "fpas_map_test.bt").string();
  map.WriteBinary(path);
  octomap::OcTree read(0.1);
  ASSERT_TRUE(read.readBinary(path));
  EXPECT_DOUBLE_EQ(read.getResolution(), 0.3);
  const octomap::OcTreeNode* node = read.search(6.1, 0.15, 0.75);
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(read.isNodeOccupied(node));
  std::remove(path.c_str());
  EXPECT_THROW(map.WriteBinary("/nonexistent-dir/x.bt"), InputError);
}

TEST(OccupancyMap, DropsSelfHitsCloserThanTheMinimumRange) {
  OccupancyMap map;
  PointScan scan;
  scan.origin_world = kSensor;
  scan.points_world = {(kSensor + Vec3(0.2, 0.0, -0.1)).cast<float>(), (kSensor + Vec3(3.0, 0.0, 0.0)).cast<float>()};
  scan.is_return = {1, 1};
  map.InsertScan(scan);
  EXPECT_NE(map.Voxel(kSensor + Vec3(0.2, 0.0, -0.1)), VoxelState::kOccupied);
  EXPECT_EQ(map.Voxel(kSensor + Vec3(3.0, 0.0, 0.0)), VoxelState::kOccupied);
}

TEST(OccupancyMap, RejectsMismatchedScan) {
  OccupancyMap map;
  PointScan scan;
  scan.points_world.resize(3);
  scan.is_return.resize(2);
  EXPECT_THROW(map.InsertScan(scan), InputError);
}

TEST(TraversabilityGrid, InflationCountsFollowObstacleFlips) {
  TraversabilityGrid grid(0.3);
  testing::FillRect(grid, Vec2(-3, -3), Vec2(3, 3), CellState::kFree);
  const CellIndex wall{0, 0};
  grid.SetCell(wall, CellState::kObstacle, 0.0, true);
  EXPECT_EQ(grid.Cell({1, 1}).obstacles_near, 1);
  EXPECT_FALSE(grid.IsTraversable({1, 0}));
  EXPECT_TRUE(grid.IsTraversable({3, 0}));
  grid.SetCell(wall, CellState::kFree, 0.0, true);
  EXPECT_EQ(grid.Cell({1, 1}).obstacles_near, 0);
  EXPECT_TRUE(grid.IsTraversable({1, 0}));
}

TEST(TraversabilityGrid, ForEachCellVisitsStoredCellsWithTheirIndices) {
  TraversabilityGrid grid(0.5);
  grid.SetCell({-70, 3}, CellState::kFree, 1.25, true);
  grid.SetCell({5, -2}, CellState::kObstacle, 0.0, false);
  int free = 0;
  int obstacles = 0;
  grid.ForEachCell([&](const CellIndex& index, const GridCell& cell) {
    if (cell.state == CellState::kFree) {
      ++free;
      EXPECT_EQ(index, (CellIndex{-70, 3}));
      EXPECT_FLOAT_EQ(cell.ground_z_m, 1.25F);
    }
    if (cell.state == CellState::kObstacle) {
      ++obstacles;
      EXPECT_EQ(index, (CellIndex{5, -2}));
    }
  });
  EXPECT_EQ(free, 1);
  EXPECT_EQ(obstacles, 1);
  EXPECT_EQ(grid.CountState(CellState::kFree), 1U);
}

TEST(TraversabilityGrid, StepsAndUnknownBlockEdgesAndTheVehicleCanEscapeAWall) {
  TraversabilityGrid grid(0.3);
  testing::FillRect(grid, Vec2(0, 0), Vec2(6, 0.9), CellState::kFree);
  EXPECT_TRUE(grid.SegmentTraversable(Vec2(0.45, 0.45), Vec2(5.5, 0.45)));
  grid.SetCell(grid.IndexOf(Vec2(3.0, 0.45)), CellState::kFree, 0.5, true);  // a 0.5 m step
  EXPECT_FALSE(grid.SegmentTraversable(Vec2(0.45, 0.45), Vec2(5.5, 0.45)));
  EXPECT_FALSE(grid.SegmentTraversable(Vec2(0.45, 0.45), Vec2(0.45, 3.0)));  // into unknown
  // Standing next to an obstacle: only escape_from_start lets the vehicle leave.
  grid.SetCell(grid.IndexOf(Vec2(0.15, 0.45)), CellState::kObstacle, 0.0, true);
  EXPECT_FALSE(grid.IsTraversableAt(Vec2(0.45, 0.45)));
  EXPECT_FALSE(grid.SegmentTraversable(Vec2(0.45, 0.45), Vec2(2.5, 0.45)));
  EXPECT_TRUE(grid.SegmentTraversable(Vec2(0.45, 0.45), Vec2(2.5, 0.45), true));
}

// The footprint check (Nav2's footprint-checked band between the inscribed and the circumscribed
// radius). A rectangle sliding along its own heading sweeps a band of its half-width, which the
// inflation already keeps clear; what the cells alone miss are the ends: the nose of a vehicle
// that stops heading into a corner, and a body turned across a wall.
TEST(TraversabilityGrid, AnEdgeWhoseRectangleClipsACornerIsRejected) {
  TraversabilityGrid grid(0.3);
  testing::FillRect(grid, Vec2(-3, -3), Vec2(6, 6), CellState::kFree);
  const Vec2 corner(1.65, 1.65);  // one obstacle cell, [1.5, 1.8]^2
  grid.SetCell(grid.IndexOf(corner), CellState::kObstacle, 0.0, true);
  // 0.6 m short of the cell's centre: outside the inflation (0.4 m + half a cell = 0.55 m)...
  const Vec2 short_of_corner = corner - Vec2(0.0, 0.6);
  EXPECT_TRUE(grid.IsTraversableAt(short_of_corner));
  // ...but an edge ending there heading at the cell leaves the padded nose (0.5 m ahead) in it.
  EXPECT_FALSE(grid.SegmentTraversable(short_of_corner - Vec2(0.0, 2.0), short_of_corner));
  // Passing by at the same distance keeps it clear: the side is 0.4 m from the centre line.
  EXPECT_TRUE(grid.SegmentTraversable(short_of_corner - Vec2(2.0, 0.0), short_of_corner + Vec2(2.0, 0.0)));
  // Stopping 0.9 m short keeps the nose clear.
  EXPECT_TRUE(grid.SegmentTraversable(corner - Vec2(0.0, 2.9), corner - Vec2(0.0, 0.9)));
  // The pose check the follower's guard uses: along the wall it fits, across it not.
  EXPECT_TRUE(grid.FootprintClear(short_of_corner, 0.0));
  EXPECT_FALSE(grid.FootprintClear(short_of_corner, kPi / 2.0));
  // A bare 0.8 x 0.6 m body (the guard's, unpadded) fits there (its nose 0.4 m ahead stops
  // short of the cell's edge 0.45 m ahead), not 0.1 m nearer.
  EXPECT_TRUE(grid.FootprintClear(short_of_corner, kPi / 2.0, Footprint{0.8, 0.6, 0.0}));
  EXPECT_FALSE(grid.FootprintClear(corner - Vec2(0.0, 0.5), kPi / 2.0, Footprint{0.8, 0.6, 0.0}));
}

TEST(TraversabilityGrid, TheFootprintCheckLetsAVehicleBesideAWallLeave) {
  TraversabilityGrid grid(0.3);
  testing::FillRect(grid, Vec2(-3, -3), Vec2(6, 6), CellState::kFree);
  for (double x = -3.0; x < 6.0; x += 0.3) grid.SetCell(grid.IndexOf(Vec2(x + 0.15, 0.15)), CellState::kObstacle, 0.0, true);
  // 0.6 m from the wall row's centre, traversable. Heading straight away: the rear behind the
  // start is not checked (the vehicle came from there), so the edge passes either way.
  const Vec2 start(1.65, 0.75);
  EXPECT_TRUE(grid.IsTraversableAt(start));
  EXPECT_TRUE(grid.SegmentTraversable(start, Vec2(1.65, 3.5)));
  // Leaving at a shallow angle, the side of the rectangle at the start covers the wall row
  // (0.4 m padded half-width at 0.6 m from the row's centre, half a cell inside): only the escape
  // rule lets it go; further along it must be clear.
  const Vec2 shallow = start + 4.0 * HeadingVector(DegToRad(15.0));
  EXPECT_FALSE(grid.SegmentTraversable(start - Vec2(0.0, 0.15), shallow));
  EXPECT_TRUE(grid.SegmentTraversable(start - Vec2(0.0, 0.15), shallow, /*escape_from_start=*/true));
  // Parallel to the wall, 0.15 m nearer: clear of the cells, not of the padded rectangle.
  EXPECT_FALSE(grid.SegmentTraversable(start - Vec2(0.0, 0.15), start + Vec2(3.0, -0.15), true));
}

}  // namespace
}  // namespace fpas::planner
