// The cost-to-go field (cost_to_go.h): D* Lite's exhaustive mode prices every cell exactly, stays
// exact through repairs (in one go or spread over cycles by a budget), and walls off what the map
// encloses; and FPAS's use of it (an honest "unreachable", a stage that does not flip).
#include "fpas/planner/cost_to_go.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fpas/common/rng.h"
#include "fpas/planner/fpas_planner.h"
#include "fpas/planner/grid_search.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

using testing::FillRect;

constexpr double kRes = 0.3;

TraversabilityGrid BareGrid() {
  TraversabilityOptions options;
  options.inflation_radius_m = 0.0;
  options.region_min_m = Vec2(0, 0);
  options.region_max_m = Vec2(12, 9);
  return TraversabilityGrid(kRes, options);
}

// Random blobs on a fully known free map: A* over known cells (grid_search.h, the same moves) is
// the reference for every cell's cost.
void RandomBlobs(TraversabilityGrid& grid, std::uint64_t seed, int count) {
  Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    const Vec2 c(rng.Uniform(1.0, 11.0), rng.Uniform(1.0, 8.0));
    FillRect(grid, c - Vec2(0.5, 0.5), c + Vec2(0.5, 0.5), CellState::kObstacle);
  }
}

void ExpectMatchesAStar(const CostToGoField& field, const TraversabilityGrid& grid, const Vec2& goal) {
  int compared = 0;
  for (double x = 0.45; x < 12.0; x += 1.5) {
    for (double y = 0.45; y < 9.0; y += 1.2) {
      const Vec2 p = grid.CenterOf(grid.IndexOf(Vec2(x, y)));
      if (!grid.IsTraversableAt(p)) continue;
      const std::optional<double> cost = field.At(p);
      ASSERT_TRUE(cost.has_value());
      const std::optional<Path2> astar = ShortestKnownPath(grid, p, goal, {.window_margin_m = 20.0, .max_expansions = 1000000});
      if (!astar) {
        EXPECT_FALSE(std::isfinite(*cost)) << "at " << p.transpose();
        continue;
      }
      EXPECT_NEAR(*cost, PathLength(*astar), 1e-6) << "at " << p.transpose();
      ++compared;
    }
  }
  EXPECT_GT(compared, 20);
}

TEST(CostToGoField, PricesEveryCellAsAStarDoesAndStaysExactThroughBudgetedRepairs) {
  TraversabilityGrid grid = BareGrid();
  FillRect(grid, Vec2(0, 0), Vec2(12, 9), CellState::kFree);
  RandomBlobs(grid, 3, 6);
  ObstacleLayer layer(grid, 25.0);
  layer.Update(Vec2(6, 4.5));
  const Vec2 goal = grid.CenterOf(grid.IndexOf(Vec2(11.2, 8.2)));
  CostToGoField field(40.0, 1'000'000, /*repair_budget=*/50);
  field.Update(layer, Vec2(0.5, 0.5), goal, 0.1, 30.0);
  ASSERT_TRUE(field.valid());
  EXPECT_TRUE(field.settled());  // a new search always runs to the end
  ExpectMatchesAStar(field, grid, goal);

  // More blobs (a wall across most of the map among them): the repair takes many budgeted
  // cycles, and once settled every cost equals A*'s again.
  RandomBlobs(grid, 8, 5);
  FillRect(grid, Vec2(5.0, 0.0), Vec2(5.6, 7.5), CellState::kObstacle);
  layer.Update(Vec2(6, 4.5));
  int cycles = 0;
  do {
    field.Update(layer, Vec2(0.5, 0.5), goal, 0.1, 30.0);
    ++cycles;
  } while (!field.settled() && cycles < 10000);
  EXPECT_GT(cycles, 2) << "the budget did not spread the repair: the test no longer tests it";
  ExpectMatchesAStar(field, grid, goal);
}

TEST(CostToGoField, UnknownSpaceIsOpenAndAGoalTheMapEnclosesIsInfinite) {
  TraversabilityGrid grid = BareGrid();
  ObstacleLayer layer(grid, 25.0);
  const Vec2 goal(9.15, 4.65);
  CostToGoField field(40.0, 1'000'000, 100000);
  field.Update(layer, Vec2(1.05, 4.65), goal, 0.1, 30.0);
  // Nothing known: the straight line (8 m along a row).
  EXPECT_NEAR(field.At(Vec2(1.05, 4.65)).value(), 8.1, 1e-6);
  // A closed box around the goal, seen: every cell outside is walled off from it.
  FillRect(grid, Vec2(7.5, 3.0), Vec2(10.8, 6.3), CellState::kObstacle);
  FillRect(grid, Vec2(8.1, 3.6), Vec2(10.2, 5.7), CellState::kFree);
  layer.Update(Vec2(6, 4.5));
  field.Update(layer, Vec2(1.05, 4.65), goal, 0.1, 30.0);
  ASSERT_TRUE(field.settled());
  EXPECT_FALSE(std::isfinite(field.At(Vec2(1.05, 4.65)).value()));
  EXPECT_TRUE(field.PathFrom(Vec2(1.05, 4.65)).empty());
  EXPECT_NEAR(field.At(Vec2(8.55, 4.65)).value(), 0.6, 1e-6);  // inside the box: two cells
}

// FPAS on hand-made maps whose cells the obstacle layer has been shown (ObserveAt).
Pose2 At(double x, double y) { return Pose2{Vec2(x, y), 0.0}; }

TEST(FpasCostToGo, AWalledInGoalIsUnreachableWithReasonEnclosedOnceTheEnclosureIsSeen) {
  FpasOptions options;
  options.shared.unreachable_after_cycles = 3;
  // A bounded world (the loop sets the region from the world's bounds): only then is an infinite
  // cost the map's doing and not the search window's edge.
  options.shared.map.traversability.region_min_m = Vec2(-30, -30);
  options.shared.map.traversability.region_max_m = Vec2(30, 30);
  FpasPlanner planner(options);
  TraversabilityGrid& grid = planner.MutableMap().MutableGrid();
  // The vehicle in open known ground with frontiers all round; the goal 12 m east inside a
  // closed 4 m box.
  testing::FillDisc(grid, Vec2::Zero(), 14.0, CellState::kFree);
  FillRect(grid, Vec2(10.0, -2.0), Vec2(14.0, 2.0), CellState::kObstacle);
  FillRect(grid, Vec2(10.6, -1.4), Vec2(13.4, 1.4), CellState::kFree);
  const Vec2 goal(12.0, 0.0);
  // Before the layer has read the box, the goal looks reachable: no verdict, whatever happens.
  for (int i = 0; i < 5; ++i) EXPECT_NE(planner.Plan(At(0, 0), goal).status, PlanStatus::kUnreachable);
  planner.ObserveAt(Vec2(6.0, 0.0));
  // Walling the goal off raises every cell of the field: the repair takes many budgeted cycles.
  PlanResult r;
  for (int i = 0; i < 500 && r.status != PlanStatus::kUnreachable; ++i) r = planner.Plan(At(0, 0), goal);
  EXPECT_EQ(r.status, PlanStatus::kUnreachable);
  EXPECT_EQ(r.unreachable_reason, "enclosed");
}

// The tunnel junction (issue "FPAS reaches every reachable goal"): a corridor from the west meets
// a north-south one; the goal lies north-east behind the corridors' walls, much nearer in a
// straight line to the south branch's frontier than the drive through the map says. The vehicle
// rocks about the junction: the stage must not flip.
TEST(FpasCostToGo, AtATunnelJunctionTheStageDoesNotFlipAsTheVehicleRocks) {
  FpasPlanner planner;
  TraversabilityGrid& grid = planner.MutableMap().MutableGrid();
  FillRect(grid, Vec2(-30.0, -1.5), Vec2(0.0, 1.5), CellState::kFree);  // the west corridor
  FillRect(grid, Vec2(-30.0, 1.5), Vec2(0.0, 2.1), CellState::kObstacle);
  FillRect(grid, Vec2(-30.0, -2.1), Vec2(0.0, -1.5), CellState::kObstacle);
  FillRect(grid, Vec2(0.0, -14.0), Vec2(3.0, 14.0), CellState::kFree);  // the north-south one
  FillRect(grid, Vec2(3.0, -14.0), Vec2(3.6, 14.0), CellState::kObstacle);
  FillRect(grid, Vec2(-0.6, 2.1), Vec2(0.0, 14.0), CellState::kObstacle);
  FillRect(grid, Vec2(-0.6, -14.0), Vec2(0.0, -2.1), CellState::kObstacle);
  planner.ObserveAt(Vec2(1.5, 0.0));
  planner.ObserveAt(Vec2(-12.0, 0.0));
  const Vec2 goal(25.0, -4.0);
  Stage first = Stage::kNone;
  int flips = 0;
  for (int i = 0; i < 30; ++i) {
    const double dx = 0.3 * std::sin(0.7 * i), dy = 0.3 * std::cos(1.3 * i);
    const PlanResult r = planner.Plan(Pose2{Vec2(1.5 + dx, dy), 0.0}, goal);
    ASSERT_EQ(r.status, PlanStatus::kPathFound);
    if (i == 0) first = r.stage;
    flips += r.stage != first ? 1 : 0;
  }
  EXPECT_EQ(flips, 0);
}

}  // namespace
}  // namespace fpas::planner
