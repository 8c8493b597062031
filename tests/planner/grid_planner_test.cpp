// The grid baseline's D* Lite on hand-made 2.5D maps: a known shortest path, replanning after a
// newly seen wall (the incremental result equals a search from scratch), and the planner on top.
#include "fpas/planner/grid_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fpas/common/rng.h"
#include "fpas/planner/d_star_lite.h"
#include "fpas/planner/grid_search.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

using testing::FillGridFromAscii;
using testing::FillRect;

constexpr double kRes = 0.3;

// No inflation: cells are exactly what the ASCII art says.
TraversabilityGrid BareGrid() {
  TraversabilityOptions options;
  options.inflation_radius_m = 0.0;
  return TraversabilityGrid(kRes, options);
}

// The free-space view of a hand-made map, as if every cell had been seen from close by.
struct Seen {
  explicit Seen(const TraversabilityGrid& grid) : layer(grid, 25.0) { layer.Update(Vec2::Zero()); }
  ObstacleLayer& Refresh() {
    layer.Update(Vec2::Zero());
    return layer;
  }
  ObstacleLayer layer;
};

// Sum of the move costs along a cell path, checking every move is between passable neighbours.
double CellPathCost(const DStarLite& search, const std::vector<CellIndex>& path) {
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = std::abs(path[i].x - path[i - 1].x), dy = std::abs(path[i].y - path[i - 1].y);
    EXPECT_LE(std::max(dx, dy), 1);
    EXPECT_TRUE(search.Passable(path[i]));
    cost += (dx + dy == 2 ? std::sqrt(2.0) : 1.0) * kRes;
  }
  return cost;
}

double FromScratch(const TraversabilityGrid& grid, const CellIndex& lo, int w, int h, const CellIndex& start,
                   const CellIndex& goal) {
  Seen seen(grid);
  DStarLite scratch;
  scratch.Reset(seen.layer, lo, w, h, goal);
  return scratch.Plan(start);
}

TEST(DStarLite, FindsTheKnownShortestPath) {
  TraversabilityGrid grid = BareGrid();
  Seen seen(grid);
  // Open ground: the octile distance. (0,0) -> (5,3): 2 straight + 3 diagonal moves.
  DStarLite open;
  open.Reset(seen.layer, {0, 0}, 10, 10, {5, 3});
  EXPECT_NEAR(open.Plan({0, 0}), (2.0 + 3.0 * std::sqrt(2.0)) * kRes, 1e-12);
  EXPECT_NEAR(CellPathCost(open, open.Path({0, 0})), open.Plan({0, 0}), 1e-12);

  // A wall with one gap at the top: around it, no corner cutting. Row 0 of the art is y = 6.
  FillGridFromAscii(grid, {
                              "..........",
                              "....#.....",
                              "....#.....",
                              "....#.....",
                              "....#.....",
                              "....#.....",
                              "....#.....",
                          });
  DStarLite search;
  search.Reset(seen.Refresh(), {0, 0}, 10, 7, {8, 0});
  const double cost = search.Plan({0, 0});
  // By hand: the only way through is (3,6) -> (4,6) -> (5,6) along the top row (a diagonal into or
  // out of (4,6) would cut the wall's top corner (4,5)). (0,0) -> (3,6) and (5,6) -> (8,0) are 3
  // straight + 3 diagonal moves each: 8 straight + 6 diagonal moves in all. The independent A*
  // (grid_search.h, same move model) agrees.
  EXPECT_NEAR(cost, (8.0 + 6.0 * std::sqrt(2.0)) * kRes, 1e-9);
  const std::optional<Path2> astar = ShortestKnownPath(grid, grid.CenterOf({0, 0}), grid.CenterOf({8, 0}));
  ASSERT_TRUE(astar.has_value());
  EXPECT_NEAR(cost, PathLength(*astar), 1e-9);
  const std::vector<CellIndex> path = search.Path({0, 0});
  EXPECT_NEAR(CellPathCost(search, path), cost, 1e-9);
  for (const CellIndex& c : path) EXPECT_NE(grid.State(c), CellState::kObstacle);
}

TEST(DStarLite, UnknownCellsAreFreeAndObservedObstaclesAreInflated) {
  TraversabilityGrid grid(kRes);  // the default 0.4 m inflation
  Seen seen(grid);
  DStarLite search;
  search.Reset(seen.layer, {-20, -20}, 60, 40, {30, 0});
  EXPECT_NEAR(search.Plan({0, 0}), 30 * kRes, 1e-12);  // nothing known: a straight line
  grid.SetCell({15, 0}, CellState::kObstacle, 0.0, true);
  search.Sync(seen.Refresh(), {-20, -20}, {39, 19});
  EXPECT_FALSE(search.Passable({15, 0}));
  EXPECT_FALSE(search.Passable({16, 0}));  // within 0.4 m + half a cell of the obstacle
  EXPECT_FALSE(search.Passable({15, 1}));
  EXPECT_GT(search.Plan({0, 0}), 30 * kRes);
}

TEST(DStarLite, ReplanningAfterANewlySeenWallEqualsASearchFromScratch) {
  TraversabilityGrid grid = BareGrid();
  FillRect(grid, Vec2(0, 0), Vec2(12, 9), CellState::kFree);  // all known free: A* can check it
  const CellIndex lo{0, 0}, start{2, 15}, goal{37, 15};
  const int w = 40, h = 30;
  Seen seen(grid);
  DStarLite search;
  search.Reset(seen.layer, lo, w, h, goal);
  EXPECT_NEAR(search.Plan(start), 35 * kRes, 1e-12);
  const std::size_t first_expansions = search.last_expansions();

  // The vehicle moves 4 cells along its path, then sees a wall across it (x = 20, y 5..25).
  const CellIndex moved{6, 15};
  FillRect(grid, Vec2(20 * kRes, 5 * kRes), Vec2(21 * kRes - 1e-6, 25.99 * kRes), CellState::kObstacle);
  search.MoveStart(moved);
  EXPECT_GT(search.Sync(seen.Refresh(), lo, {w - 1, h - 1}), 0U);
  const double incremental = search.Plan(moved);
  const std::size_t repair_expansions = search.last_expansions();

  DStarLite scratch;
  scratch.Reset(seen.layer, lo, w, h, goal);
  EXPECT_NEAR(incremental, scratch.Plan(moved), 1e-9);
  const std::optional<Path2> astar = ShortestKnownPath(grid, grid.CenterOf(moved), grid.CenterOf(goal));
  ASSERT_TRUE(astar.has_value());
  EXPECT_NEAR(incremental, PathLength(*astar), 1e-9);
  EXPECT_GT(incremental, (37 - 6) * kRes);  // the wall costs a detour
  EXPECT_NEAR(CellPathCost(search, search.Path(moved)), incremental, 1e-9);
  std::printf("D* Lite: first search %zu expansions; after the wall: repair %zu, from scratch %zu\n", first_expansions,
              repair_expansions, scratch.last_expansions());
}

// Random obstacle blobs appear (and some are cleared) while the start drives along the path: at
// every step the repaired search equals a fresh one, and both equal A* (grid_search.h).
void RandomChangesAndMoves(std::uint64_t seed) {
  TraversabilityGrid grid = BareGrid();
  const CellIndex lo{0, 0}, goal{45, 40};
  const int w = 50, h = 45;
  FillRect(grid, Vec2(0, 0), Vec2(w * kRes, h * kRes), CellState::kFree);  // known, so A* can referee
  CellIndex start{2, 2};
  Seen seen(grid);
  DStarLite search;
  search.Reset(seen.layer, lo, w, h, goal);
  search.Plan(start);
  Rng rng(seed);
  for (int step = 0; step < 60; ++step) {
    for (int k = 0; k < 3; ++k) {
      const int x = static_cast<int>(rng.Uniform(0, w)), y = static_cast<int>(rng.Uniform(0, h));
      const CellState state = rng.Uniform(0, 1) < 0.85 ? CellState::kObstacle : CellState::kFree;
      for (int dy = 0; dy < 3; ++dy) {
        for (int dx = 0; dx < 3; ++dx) {
          const CellIndex c{x + dx, y + dy};
          if (!(c == goal) && !(c == start)) grid.SetCell(c, state, 0.0, true);
        }
      }
    }
    search.MoveStart(start);
    search.Sync(seen.Refresh(), lo, {w - 1, h - 1});
    const double incremental = search.Plan(start);
    const double scratch = FromScratch(grid, lo, w, h, start, goal);
    const std::optional<Path2> astar =
        ShortestKnownPath(grid, grid.CenterOf(start), grid.CenterOf(goal), {100.0, 1000000});
    if (!astar) {
      EXPECT_TRUE(std::isinf(scratch) && std::isinf(incremental)) << "seed " << seed << " step " << step;
      return;
    }
    ASSERT_NEAR(scratch, PathLength(*astar), 1e-9) << "seed " << seed << " step " << step;
    ASSERT_NEAR(incremental, scratch, 1e-9) << "seed " << seed << " step " << step;
    const std::vector<CellIndex> path = search.Path(start);
    ASSERT_GE(path.size(), 2U);
    EXPECT_NEAR(CellPathCost(search, path), incremental, 1e-9) << "seed " << seed << " step " << step;
    start = path[std::min<std::size_t>(path.size() - 1, 3)];  // drive 3 cells on
    if (start == goal) return;
  }
}

TEST(DStarLite, StaysEqualToScratchOverRandomMapChangesAndMoves) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) RandomChangesAndMoves(seed);
}

TEST(GridPlanner, PlansThroughUnknownSpaceAndAroundANewWall) {
  GridPlanner planner;
  TraversabilityGrid& grid = planner.MutableMap().MutableGrid();
  FillRect(grid, Vec2(-2, -2), Vec2(2, 2), CellState::kFree);  // a map, however small
  const Pose2 at{Vec2(0, 0), 0.0};
  planner.ObserveAt(at.position_m);
  PlanResult r = planner.Plan(at, Vec2(20, 0));
  ASSERT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_NEAR(PathLength(r.path), 20.0, 0.05);  // straight through the unknown
  FillRect(grid, Vec2(10, -4), Vec2(10.3, 4), CellState::kObstacle);
  planner.ObserveAt(at.position_m);  // the wall is 10 m away: within the 15 m trust range
  r = planner.Plan(at, Vec2(20, 0));
  ASSERT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_EQ(planner.SearchResets(), 1);  // repaired, not restarted
  EXPECT_GT(PathLength(r.path), 2.0 * std::hypot(10.0, 4.4));
  for (std::size_t i = 1; i < r.path.size(); ++i)
    EXPECT_TRUE(planner.Layer().SegmentPassable(r.path[i - 1], r.path[i], i == 1));
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_LE((r.path[i] - r.path[i - 1]).norm(), 1.0 + 1e-9);
}

TEST(GridPlanner, AnEnclosedGoalIsUnreachableAfterTheGracePeriod) {
  GridPlannerOptions options;
  options.shared.unreachable_after_cycles = 5;
  GridPlanner planner(options);
  TraversabilityGrid& grid = planner.MutableMap().MutableGrid();
  FillRect(grid, Vec2(-2, -2), Vec2(2, 2), CellState::kFree);
  // A closed box of walls around the goal.
  FillRect(grid, Vec2(8, -3), Vec2(14, -2.7), CellState::kObstacle);
  FillRect(grid, Vec2(8, 2.7), Vec2(14, 3), CellState::kObstacle);
  FillRect(grid, Vec2(8, -3), Vec2(8.3, 3), CellState::kObstacle);
  FillRect(grid, Vec2(13.7, -3), Vec2(14, 3), CellState::kObstacle);
  planner.ObserveAt(Vec2(0, 0));
  PlanResult r;
  for (int i = 0; i < 5; ++i) r = planner.Plan({Vec2(0, 0), 0.0}, Vec2(11, 0));
  EXPECT_EQ(r.status, PlanStatus::kUnreachable);
}

}  // namespace
}  // namespace fpas::planner
