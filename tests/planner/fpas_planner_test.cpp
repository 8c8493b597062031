// FpasPlanner end to end on hand-made 2.5D maps (0.3 m cells, ground z = 0): no Bullet, no scans.
#include <gtest/gtest.h>

#include <cmath>

#include "fpas/common/error.h"
#include "fpas/planner/registry.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

using testing::FillDisc;
using testing::FillRect;

Pose2 At(double x, double y) { return Pose2{Vec2(x, y), 0.0}; }

// Open space: a known-free disc of 15 m around the origin, unknown beyond.
void OpenMap(TraversabilityGrid& grid) { FillDisc(grid, Vec2::Zero(), 15.0, CellState::kFree); }

// A 2.4 m wide corridor along x in [x0, x1] with walls at |y| in [1.2, 1.8]; unknown beyond the
// open ends; closed_east puts a wall across the east end.
void Corridor(TraversabilityGrid& grid, double x0, double x1, bool closed_east) {
  FillRect(grid, Vec2(x0, -1.2), Vec2(x1, 1.2), CellState::kFree);
  FillRect(grid, Vec2(x0, 1.2), Vec2(x1 + 0.6, 1.8), CellState::kObstacle);
  FillRect(grid, Vec2(x0, -1.8), Vec2(x1 + 0.6, -1.2), CellState::kObstacle);
  if (closed_east) FillRect(grid, Vec2(x1, -1.8), Vec2(x1 + 0.6, 1.8), CellState::kObstacle);
}

double MinPairwiseDistance(const std::vector<Vec3>& nodes) {
  double best = 1e9;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes.size(); ++j) best = std::min(best, (nodes[i] - nodes[j]).head<2>().norm());
  }
  return best;
}

void ExpectSpacedAndStartingAt(const Path2& path, const Vec2& start, double spacing_m) {
  ASSERT_GE(path.size(), 2U);
  EXPECT_EQ(path.front(), start);
  for (std::size_t i = 1; i < path.size(); ++i) EXPECT_LE((path[i] - path[i - 1]).norm(), spacing_m + 1e-9);
}

TEST(FpasPlanner, NoMapMeansNoPathAndAtTheGoalMeansReached) {
  FpasPlanner planner;
  EXPECT_EQ(planner.Plan(At(0, 0), Vec2(10, 0)).status, PlanStatus::kNoPath);
  EXPECT_EQ(planner.Plan(At(0, 0), Vec2(0.5, 0.5)).status, PlanStatus::kGoalReached);
}

TEST(FpasPlanner, DrivesStraightToAKnownGoal) {
  FpasPlanner planner;
  OpenMap(planner.MutableMap().MutableGrid());
  const PlanResult r = planner.Plan(At(0, 0), Vec2(8, 3));
  EXPECT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_EQ(r.stage, Stage::kDirectToGoal);
  ExpectSpacedAndStartingAt(r.path, Vec2(0, 0), 1.0);
  EXPECT_EQ(r.path.back(), Vec2(8, 3));
  EXPECT_NEAR(PathLength(r.path), std::hypot(8.0, 3.0), 1e-9);
}

TEST(FpasPlanner, AGoalNextToAWallIsApproachedToWithinTheTolerance) {
  FpasPlanner planner;
  TraversabilityGrid& grid = planner.MutableMap().MutableGrid();
  OpenMap(grid);
  FillRect(grid, Vec2(8.1, -3.0), Vec2(8.4, 3.0), CellState::kObstacle);
  const Vec2 goal(7.9, 0.0);  // inside the wall's inflation
  ASSERT_FALSE(grid.IsTraversableAt(goal));
  const PlanResult r = planner.Plan(At(0, 0), goal);
  EXPECT_EQ(r.stage, Stage::kDirectToGoal);
  EXPECT_LT((r.path.back() - goal).norm(), planner.options().shared.goal_tolerance_m);
  EXPECT_TRUE(grid.IsTraversableAt(r.path.back()));
}

TEST(FpasPlanner, OpennessIsHighInTheOpenAndLowInACorridor) {
  FpasPlanner open;
  OpenMap(open.MutableMap().MutableGrid());
  open.Plan(At(0, 0), Vec2(60, 0));
  FpasPlanner corridor;
  Corridor(corridor.MutableMap().MutableGrid(), -12.0, 12.0, false);
  corridor.Plan(At(0, 0), Vec2(60, 0));
  // The 15 m ring of 2 m bins vs the corridor's two open ends.
  EXPECT_EQ(open.Diagnostics().local_frontiers.size(), 52U);
  EXPECT_EQ(corridor.Diagnostics().local_frontiers.size(), 4U);
  EXPECT_DOUBLE_EQ(open.Diagnostics().openness, 1.0);
  EXPECT_DOUBLE_EQ(corridor.Diagnostics().openness, 4.0 / 50.0);
}

TEST(FpasPlanner, ReactiveStageHeadsForTheFrontierTowardTheGoal) {
  FpasPlanner planner;
  OpenMap(planner.MutableMap().MutableGrid());
  const PlanResult r = planner.Plan(At(0, 0), Vec2(60, 0));
  EXPECT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_EQ(r.stage, Stage::kReactive);
  ExpectSpacedAndStartingAt(r.path, Vec2(0, 0), 1.0);
  EXPECT_GT(r.path.back().x(), 8.0);
  EXPECT_LT(std::abs(r.path.back().y()), 6.0);
  EXPECT_LT(planner.Diagnostics().best_objective, 0.0);
  EXPECT_EQ(planner.Diagnostics().tree_node_count, planner.Diagnostics().tree_parents.size());
}

TEST(FpasPlanner, ReactiveStageIgnoresPathsWithoutGainEvenTowardTheGoal) {
  // Everything within 25 m is known except an unknown pocket 6 m west; the goal is far east.
  // Only paths near the pocket have I != 0 (Eq. 5), so the path goes west, away from the goal.
  // Alg. 1 as the paper prints it (straight-line distances) picks the reactive stage here.
  FpasOptions options;
  options.goal_distance = FpasOptions::GoalDistanceRule::kStraightLine;
  const auto known_but_a_pocket = [](FpasPlanner& p) {
    TraversabilityGrid& grid = p.MutableMap().MutableGrid();
    FillRect(grid, Vec2(-25, -25), Vec2(25, 25), CellState::kFree);
    FillRect(grid, Vec2(-7.5, -1.5), Vec2(-5.5, 1.5), CellState::kUnknown);
    return p.Plan(At(0, 0), Vec2(80, 0));
  };
  FpasPlanner planner(options);
  const PlanResult r = known_but_a_pocket(planner);
  ASSERT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_EQ(r.stage, Stage::kReactive);
  EXPECT_LT(r.path.back().x(), -1.0);
  EXPECT_FALSE(planner.Diagnostics().local_frontiers.empty());

  // Through the map (the default), the drive to the goal leaves known space at the east edge,
  // 25 m away: beyond the local range, so the replanning stage drives there along it.
  FpasPlanner through_map;
  const PlanResult east = known_but_a_pocket(through_map);
  ASSERT_EQ(east.status, PlanStatus::kPathFound);
  EXPECT_EQ(east.stage, Stage::kReplanning);
  EXPECT_GT(east.path.back().x(), 24.0);
}

TEST(FpasPlanner, AdaptiveSamplingSpacesGraphNodesByOpenness) {
  // Same open map, same seed: with adaptive sampling the spacing is > delta_min (1 + open) = 2 m;
  // without it (fpas-fixed) only > delta_min = 1 m, so the graph is denser.
  auto adaptive = MakePlanner("fpas", PlannerConfig{});
  auto fixed = MakePlanner("fpas-fixed", PlannerConfig{});
  for (Planner* p : {adaptive.get(), fixed.get()}) {
    OpenMap(dynamic_cast<FpasPlanner*>(p)->MutableMap().MutableGrid());
    // The vehicle stays put, so openness stays 1 (52 local frontiers > N_max) every cycle.
    for (int i = 0; i < 5; ++i) p->Plan(At(0, 0), Vec2(60, 0));
  }
  const auto& a = adaptive->Diagnostics();
  const auto& f = fixed->Diagnostics();
  ASSERT_GT(a.graph_node_count, 3U);
  EXPECT_DOUBLE_EQ(a.openness, 1.0);
  EXPECT_GT(MinPairwiseDistance(a.graph_nodes), 2.0);
  EXPECT_GT(MinPairwiseDistance(f.graph_nodes), 1.0);
  EXPECT_LT(MinPairwiseDistance(f.graph_nodes), 2.0);
  EXPECT_GT(f.graph_node_count, a.graph_node_count);
}

TEST(FpasPlanner, DiagnosticsHoldTheGraphAsItIsAfterEveryCycle) {
  // The graph is copied into the diagnostics only when it changed (its revision): after every
  // cycle, growing or not, the copy must be the graph itself.
  FpasPlanner planner;
  Corridor(planner.MutableMap().MutableGrid(), -10.0, 30.0, false);
  bool grew = false, held = false;
  std::size_t last_nodes = 0;
  for (double x = -4.0; x <= 20.0; x += 0.5) {
    for (int repeat = 0; repeat < 2; ++repeat) {  // the second cycle at a spot rarely adds anything
      planner.Plan(At(x, 0), Vec2(60, 0));
      const Graph& graph = planner.GlobalGraph();
      const PlannerDiagnostics& d = planner.Diagnostics();
      ASSERT_EQ(d.graph_nodes, graph.Nodes());
      ASSERT_EQ(d.graph_edges, graph.EdgeList());
      grew = grew || graph.NodeCount() > last_nodes;
      held = held || (last_nodes > 0 && graph.NodeCount() == last_nodes);
      last_nodes = graph.NodeCount();
    }
  }
  EXPECT_TRUE(grew);
  EXPECT_TRUE(held);
}

// West end open at x = -10, east end closed at x = 20; the goal (40, 0) lies beyond the east
// wall. The vehicle has driven from x = -4 into the dead end at x = 18.
void DriveIntoTheDeadEnd(FpasPlanner& planner, const Vec2& goal) {
  Corridor(planner.MutableMap().MutableGrid(), -10.0, 20.0, true);
  for (double x = -4.0; x <= 18.0; x += 0.5) planner.Plan(At(x, 0), goal);
}

TEST(FpasPlanner, DeadEndTriggersReplanningBackToTheGlobalFrontier) {
  FpasPlanner planner{FpasOptions{}};
  const Vec2 goal(40, 0);
  DriveIntoTheDeadEnd(planner, goal);
  const PlanResult r = planner.Plan(At(18.0, 0), goal);
  EXPECT_TRUE(planner.Diagnostics().local_frontiers.empty());
  ASSERT_FALSE(planner.Diagnostics().global_frontiers.empty());
  EXPECT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_EQ(r.stage, Stage::kReplanning);
  ASSERT_TRUE(planner.Diagnostics().subgoal.has_value());
  EXPECT_LT(planner.Diagnostics().subgoal->x(), -9.0);
  ExpectSpacedAndStartingAt(r.path, Vec2(18, 0), 1.0);
  EXPECT_LT(r.path.back().x(), 0.0);  // heads back west along the graph
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(planner.Map().Grid().SegmentTraversable(r.path[i - 1], r.path[i], i == 1));
  }
}

TEST(FpasPlanner, AVehicleOffTheGraphDoesNotDropFrontiersAsUnreachable) {
  FpasPlanner planner{FpasOptions{}};
  const Vec2 goal(40, 0);
  DriveIntoTheDeadEnd(planner, goal);
  ASSERT_FALSE(planner.Frontiers().Global().empty());
  const std::size_t global_before = planner.Frontiers().Global().size();
  // Now the vehicle believes it is 8 m north of the corridor, in unknown space (as on a ramp
  // whose cells are in flux): no graph node can be joined, so no search can succeed.
  const PlanResult lost = planner.Plan(At(10.0, 8.0), goal);
  EXPECT_NE(lost.stage, Stage::kDirectToGoal);
  EXPECT_EQ(planner.Frontiers().Global().size(), global_before);
  // Back in the corridor, the west frontier is still there to be driven to.
  const PlanResult back = planner.Plan(At(18.0, 0), goal);
  EXPECT_EQ(back.stage, Stage::kReplanning);
  ASSERT_TRUE(planner.Diagnostics().subgoal.has_value());
  EXPECT_LT(planner.Diagnostics().subgoal->x(), -9.0);
}

TEST(FpasPlanner, EnclosedRoomWithNoFrontierIsUnreachable) {
  FpasOptions options;
  options.shared.unreachable_after_cycles = 3;
  FpasPlanner planner(options);
  TraversabilityGrid& grid = planner.MutableMap().MutableGrid();
  FillRect(grid, Vec2(-5.1, -5.1), Vec2(5.1, 5.1), CellState::kObstacle);
  FillRect(grid, Vec2(-4.5, -4.5), Vec2(4.5, 4.5), CellState::kFree);
  EXPECT_EQ(planner.Plan(At(0, 0), Vec2(20, 0)).status, PlanStatus::kNoPath);
  EXPECT_EQ(planner.Plan(At(0, 0), Vec2(20, 0)).status, PlanStatus::kNoPath);
  // The obstacle layer never read the walls (no scan, no ObserveAt), so the goal is not known to
  // be enclosed; but nothing is left to explore.
  const PlanResult verdict = planner.Plan(At(0, 0), Vec2(20, 0));
  EXPECT_EQ(verdict.status, PlanStatus::kUnreachable);
  EXPECT_EQ(verdict.unreachable_reason, "no frontier left");
  // A new goal inside the room is reached directly: the map persists across goals.
  const PlanResult r = planner.Plan(At(0, 0), Vec2(3, 3));
  EXPECT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_EQ(r.stage, Stage::kDirectToGoal);
}

TEST(FpasPlanner, IsDeterministicForASeed) {
  auto run = [](std::uint64_t seed) {
    FpasOptions options;
    options.shared.seed = seed;
    FpasPlanner planner(options);
    OpenMap(planner.MutableMap().MutableGrid());
    planner.Plan(At(0, 0), Vec2(0, 60));
    return planner.Plan(At(0.5, 0.5), Vec2(0, 60)).path;
  };
  EXPECT_EQ(run(4), run(4));
  EXPECT_NE(run(4), run(5));
}

TEST(MakePlanner, KnowsItsNamesAndRejectsOthers) {
  EXPECT_EQ(MakePlanner("fpas", PlannerConfig{})->Name(), "fpas");
  EXPECT_EQ(MakePlanner("fpas-fixed", PlannerConfig{})->Name(), "fpas-fixed");
  EXPECT_THROW(MakePlanner("astar", PlannerConfig{}), InputError);
  FpasOptions bad;
  bad.delta_max_m = 0.5;
  EXPECT_THROW(FpasPlanner{bad}, InputError);
}

}  // namespace
}  // namespace fpas::planner
