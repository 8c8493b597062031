#include <gtest/gtest.h>

#include "fpas/planner/frontiers.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {


TEST(FrontierCell, BordersFreeAndUnknownButNotObstacles) {
  TraversabilityGrid grid(1.0);
  testing::FillGridFromAscii(grid, {
      "   ",
      "...",
      ".#.",
  });
  // Row 1 (y = 1) borders unknown row 2 above it; the middle cell also touches the obstacle.
  EXPECT_TRUE(grid.IsFrontierCell({0, 1}));
  EXPECT_FALSE(grid.IsFrontierCell({1, 1}));
  EXPECT_TRUE(grid.IsFrontierCell({2, 1}));
  EXPECT_FALSE(grid.IsFrontierCell({1, 2}));  // unknown itself
  // Bottom row: (0,0) borders unknown at x = -1 but also the obstacle at (1,0).
  EXPECT_FALSE(grid.IsFrontierCell({0, 0}));
}

TEST(FrontierCell, NoneAndNoTraversableCellsOutsideTheRegion) {
  TraversabilityOptions options;
  options.inflation_radius_m = 0.0;
  options.region_min_m = Vec2(0.0, 0.0);
  options.region_max_m = Vec2(10.0, 3.0);  // the world ends at x = 10
  TraversabilityGrid grid(1.0, options);
  testing::FillRect(grid, Vec2(0.0, 0.0), Vec2(12.0, 2.0), CellState::kFree);  // free ground seen past it
  EXPECT_TRUE(grid.IsTraversable(grid.IndexOf(Vec2(9.5, 0.5))));
  EXPECT_FALSE(grid.IsTraversable(grid.IndexOf(Vec2(10.5, 0.5))));
  EXPECT_FALSE(grid.IsFrontierCell(grid.IndexOf(Vec2(11.5, 0.5))));  // borders unknown, but outside
  EXPECT_TRUE(grid.IsFrontierCell(grid.IndexOf(Vec2(5.5, 1.5))));    // borders unknown row y = 2, inside
  EXPECT_FALSE(grid.SegmentTraversable(Vec2(8.5, 0.5), Vec2(11.5, 0.5)));
  // With inflation the region shrinks by the radius: the vehicle keeps its body inside.
  options.inflation_radius_m = 0.6;
  TraversabilityGrid inflated(1.0, options);
  testing::FillRect(inflated, Vec2(0.0, 0.0), Vec2(12.0, 2.0), CellState::kFree);
  EXPECT_FALSE(inflated.IsTraversable(inflated.IndexOf(Vec2(9.5, 1.5))));  // 0.5 m from the edge
  EXPECT_FALSE(inflated.IsTraversable(inflated.IndexOf(Vec2(8.5, 0.5))));  // 0.5 m from y = 0
  EXPECT_TRUE(inflated.IsTraversable(inflated.IndexOf(Vec2(8.5, 1.5))));
}

FrontierOptions SmallOptions() {
  FrontierOptions o;
  o.local_radius_m = 5.0;
  o.cluster_size_m = 2.0;
  o.min_cells_per_cluster = 2;
  o.global_merge_radius_m = 1.5;
  o.validate_radius_m = 1.0;
  return o;
}

// A 1 m grid: a free corridor along x from 0 to 19 (y = 0..1), unknown around, walls none.
TraversabilityGrid Corridor() {
  TraversabilityGrid grid(1.0);
  testing::FillRect(grid, Vec2(0.0, 0.0), Vec2(20.0, 2.0), CellState::kFree);
  return grid;
}

TEST(FrontierDetector, LocalFrontiersAreClusteredInsideTheRange) {
  const TraversabilityGrid grid = Corridor();
  FrontierDetector detector(SmallOptions());
  detector.Update(grid, Vec2(2.5, 1.0));
  // Free cells x = 0..19, y = 0..1 all border unknown (the corridor is 2 cells wide); within 5 m
  // of (2.5, 1) the cells x = 0..6 (2 m bins: x 0-1, 2-3, 4-5, 6) -> bins with >= 2 cells.
  ASSERT_EQ(detector.Local().size(), 4U);
  EXPECT_EQ(detector.Local()[0].position_m, Vec2(0.5, 0.5));
  EXPECT_EQ(detector.Local()[3].position_m, Vec2(6.5, 0.5));
  EXPECT_TRUE(detector.Global().empty());
}

TEST(FrontierDetector, LocalBecomesGlobalOutOfRangeAndIsDroppedWhenKnown) {
  TraversabilityGrid grid = Corridor();
  FrontierDetector detector(SmallOptions());
  detector.Update(grid, Vec2(2.5, 1.0));
  detector.Update(grid, Vec2(12.5, 1.0));  // drove 10 m east: the first four are out of range
  ASSERT_EQ(detector.Global().size(), 4U);
  EXPECT_EQ(detector.Global()[0].position_m, Vec2(0.5, 0.5));
  // The area around x = 0..1 gets observed: its unknown border becomes obstacle (walls).
  testing::FillRect(grid, Vec2(-2.0, -2.0), Vec2(2.0, -0.5), CellState::kObstacle);
  testing::FillRect(grid, Vec2(-2.0, 2.5), Vec2(2.0, 4.0), CellState::kObstacle);
  testing::FillRect(grid, Vec2(-2.0, -2.0), Vec2(-0.5, 4.0), CellState::kObstacle);
  detector.Update(grid, Vec2(12.5, 1.0));
  ASSERT_EQ(detector.Global().size(), 3U);
  EXPECT_EQ(detector.Global()[0].position_m, Vec2(2.5, 0.5));
  // Driving back brings them into range: they are local again, not global.
  detector.Update(grid, Vec2(4.5, 1.0));
  EXPECT_TRUE(detector.Global().empty() || detector.Global().front().position_m.x() > 9.0);
  detector.DropGlobal(0);
}

TEST(FrontierDetector, AVisitedFrontierIsDroppedAndNeverBecomesGlobalAgain) {
  const TraversabilityGrid grid = Corridor();
  FrontierDetector detector(SmallOptions());
  detector.Update(grid, Vec2(2.5, 1.0));
  detector.Update(grid, Vec2(12.5, 1.0));
  ASSERT_EQ(detector.Global().size(), 4U);
  // The vehicle stood at (0.5, 0.5) and the frontier is still one (nothing in the grid changed).
  detector.MarkVisited(Vec2(0.5, 0.5));
  ASSERT_EQ(detector.Global().size(), 3U);  // the one within global_merge_radius_m (1.5 m) goes
  EXPECT_EQ(detector.Global()[0].position_m, Vec2(2.5, 0.5));
  // Back and forth again: the local frontier there is reported, but never promoted once out of range.
  detector.Update(grid, Vec2(2.5, 1.0));
  detector.Update(grid, Vec2(12.5, 1.0));
  for (const Frontier& g : detector.Global()) EXPECT_GE((g.position_m - Vec2(0.5, 0.5)).norm(), 1.5);
  EXPECT_EQ(detector.Visited().size(), 1U);
}

// The bin x 4-5 of the corridor loses its y = 0 frontier cells (a wall is seen below them), so
// it falls under min_cells_per_cluster = 3 while two of its cells still border unknown space.
TEST(FrontierDetector, AThinnedLocalFrontierStaysLocalInRangeWhenAskedTo) {
  for (const bool until_out_of_range : {false, true}) {
    SCOPED_TRACE(until_out_of_range ? "local until out of range" : "thinned becomes global");
    TraversabilityGrid grid = Corridor();
    FrontierOptions options = SmallOptions();
    options.min_cells_per_cluster = 3;
    options.local_until_out_of_range = until_out_of_range;
    FrontierDetector detector(options);
    detector.Update(grid, Vec2(2.5, 1.0));
    auto in_bin = [](const std::vector<Frontier>& set) {
      int n = 0;
      for (const Frontier& f : set) n += f.position_m.x() >= 4.0 && f.position_m.x() < 6.0;
      return n;
    };
    ASSERT_EQ(in_bin(detector.Local()), 1);
    testing::FillRect(grid, Vec2(4.0, -1.0), Vec2(6.0, -0.4), CellState::kObstacle);
    detector.Update(grid, Vec2(2.5, 1.0));
    EXPECT_EQ(in_bin(detector.Local()), until_out_of_range ? 1 : 0);
    EXPECT_EQ(in_bin(detector.Global()), until_out_of_range ? 0 : 1);
    detector.Update(grid, Vec2(2.6, 1.0));  // and it stays put as the vehicle rocks in place
    EXPECT_EQ(in_bin(detector.Local()), until_out_of_range ? 1 : 0);
    // Out of range it is global either way.
    detector.Update(grid, Vec2(14.5, 1.0));
    EXPECT_EQ(in_bin(detector.Local()), 0);
    EXPECT_EQ(in_bin(detector.Global()), 1);
  }
}

}  // namespace
}  // namespace fpas::planner
