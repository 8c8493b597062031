// The baselines' pieces on hand-made maps (no Bullet): FAR's contours and nodes, the far planner
// around a wall, DSVP's graph rules, the oracle against the ground truth, and the registry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../support/test_worlds.h"
#include "fpas/common/error.h"
#include "fpas/planner/dsvp_graph.h"
#include "fpas/planner/far_contours.h"
#include "fpas/planner/far_planner.h"
#include "fpas/planner/registry.h"
#include "fpas/planner/oracle_planner.h"
#include "fpas/planner/testing/synthetic_scan.h"
#include "fpas/worlds/ground_truth.h"

namespace fpas::planner {
namespace {

using testing::FillDisc;
using testing::FillRect;

constexpr double kRes = 0.3;

bool HasPoint(const std::vector<Vec2>& points, const Vec2& p, double tolerance_m = 1e-9) {
  return std::any_of(points.begin(), points.end(), [&](const Vec2& q) { return (q - p).norm() <= tolerance_m; });
}

// ---- FAR: contours of a square obstacle ----------------------------------------------------------

TEST(FarContours, ASquareObstacleGivesItsFourCornersAndFourNodesPushedOut) {
  TraversabilityGrid grid(kRes);
  // Cells 15..24 x -5..4: centres 4.65 .. 7.35 and -1.35 .. 1.35 (a 3 m square).
  FillRect(grid, Vec2(4.5, -1.5), Vec2(7.5, 1.5), CellState::kObstacle);
  ObstacleLayer layer(grid, 15.0);
  layer.Update(Vec2::Zero());
  const ContourExtraction extraction = ExtractObstaclePolygons(layer, Vec2::Zero(), ContourOptions{});
  ASSERT_EQ(extraction.polygons.size(), 1U);
  const ObstaclePolygon& square = extraction.polygons[0];
  EXPECT_FALSE(square.is_hole);
  EXPECT_FALSE(square.is_pillar);
  EXPECT_NEAR(square.perimeter_m, 4 * 2.7, 1e-9);  // through the border cells' centres
  ASSERT_EQ(square.vertices_m.size(), 4U);
  for (const Vec2& corner : {Vec2(4.65, -1.35), Vec2(7.35, -1.35), Vec2(7.35, 1.35), Vec2(4.65, 1.35)}) {
    EXPECT_TRUE(HasPoint(square.vertices_m, corner)) << corner.transpose();
  }
  // Nodes: each corner moved `clearance` away from both of its edges (diagonally out).
  const double clearance = 0.85;
  const std::vector<Vec2> nodes = NodeCandidates(extraction.polygons, clearance, ContourOptions{});
  ASSERT_EQ(nodes.size(), 4U);
  for (const Vec2& node : {Vec2(4.65 - clearance, -1.35 - clearance), Vec2(7.35 + clearance, -1.35 - clearance),
                           Vec2(7.35 + clearance, 1.35 + clearance), Vec2(4.65 - clearance, 1.35 + clearance)}) {
    EXPECT_TRUE(HasPoint(nodes, node, 1e-9)) << node.transpose();
  }
  // No pillar cells in the window.
  EXPECT_EQ(std::count(extraction.pillar.begin(), extraction.pillar.end(), 1), 0);
}

TEST(FarContours, ATrunkIsAPillarWithNodesAroundItAndAThinWallIsNot) {
  TraversabilityGrid grid(kRes);
  FillRect(grid, Vec2(3.0, 3.0), Vec2(3.6, 3.6), CellState::kObstacle);      // 2 x 2 cells: a trunk
  FillRect(grid, Vec2(-6.0, -4.5), Vec2(-5.7, -1.5), CellState::kObstacle);  // 1 x 10 cells: a wall
  ObstacleLayer layer(grid, 15.0);
  layer.Update(Vec2::Zero());
  const ContourExtraction extraction = ExtractObstaclePolygons(layer, Vec2::Zero(), ContourOptions{});
  ASSERT_EQ(extraction.polygons.size(), 2U);
  const auto trunk = std::find_if(extraction.polygons.begin(), extraction.polygons.end(),
                                  [](const ObstaclePolygon& p) { return p.is_pillar; });
  ASSERT_NE(trunk, extraction.polygons.end());
  EXPECT_NEAR(trunk->centroid_m.x(), 3.3, 1e-9);
  EXPECT_NEAR(trunk->centroid_m.y(), 3.3, 1e-9);
  const auto wall = std::find_if(extraction.polygons.begin(), extraction.polygons.end(),
                                 [](const ObstaclePolygon& p) { return !p.is_pillar; });
  ASSERT_NE(wall, extraction.polygons.end());
  EXPECT_GT(wall->perimeter_m, 3.2);  // both sides of a 2.7 m run

  const double clearance = 0.85;
  const std::vector<Vec2> nodes = NodeCandidates(extraction.polygons, clearance, ContourOptions{});
  int around_trunk = 0;
  for (const Vec2& n : nodes) {
    if ((n - trunk->centroid_m).norm() < 3.0) {
      ++around_trunk;
      // On the circle whose chords between neighbours keep `clearance` from the trunk's cells.
      EXPECT_NEAR((n - trunk->centroid_m).norm(), (std::hypot(0.15, 0.15) + clearance) / std::cos(kPi / 4), 1e-9);
    }
  }
  EXPECT_EQ(around_trunk, 4);
  EXPECT_EQ(nodes.size(), 8U);  // + two beside each end of the wall
  for (int r = 0; r < extraction.height; ++r) {
    for (int c = 0; c < extraction.width; ++c) {
      const CellIndex cell{extraction.lo.x + c, extraction.lo.y + r};
      const bool in_trunk = cell.x >= 10 && cell.x <= 11 && cell.y >= 10 && cell.y <= 11;
      EXPECT_EQ(extraction.pillar[static_cast<std::size_t>(r) * extraction.width + c] != 0, in_trunk);
    }
  }
}

TEST(ObstacleLayer, ObstaclesSeenOnlyFromFarAwayAreNotTrustedUntilSeenFromClose) {
  TraversabilityGrid grid(kRes);
  FillRect(grid, Vec2(20.0, -1.0), Vec2(21.0, 1.0), CellState::kObstacle);  // 20 m away
  ObstacleLayer layer(grid, 15.0);
  layer.Update(Vec2::Zero());
  EXPECT_FALSE(layer.IsConfirmedObstacle(grid.IndexOf(Vec2(20.5, 0.0))));
  EXPECT_TRUE(layer.IsPassable(grid.IndexOf(Vec2(20.5, 0.0))));  // a hill's edge or a wall: unknown yet
  layer.Update(Vec2(10.0, 0.0));                                 // seen again from 10 m
  EXPECT_TRUE(layer.IsConfirmedObstacle(grid.IndexOf(Vec2(20.5, 0.0))));
  EXPECT_FALSE(layer.SegmentPassable(Vec2(15, 0), Vec2(25, 0)));
  grid.SetCell(grid.IndexOf(Vec2(20.5, 0.0)), CellState::kFree, 0.0, true);  // the map changes its mind
  layer.Update(Vec2(10.0, 0.0));
  EXPECT_FALSE(layer.IsConfirmedObstacle(grid.IndexOf(Vec2(20.5, 0.0))));
}

// ---- FAR: the planner around a wall ----------------------------------------------------------------

TEST(FarPlanner, GoesAroundAWallThroughItsCornerNodes) {
  FarPlanner planner;
  TraversabilityGrid& grid = planner.MutableMap().MutableGrid();
  FillDisc(grid, Vec2::Zero(), 15.0, CellState::kFree);
  FillRect(grid, Vec2(6.0, -4.0), Vec2(6.3, 4.0), CellState::kObstacle);  // a wall across the way
  const Pose2 at{Vec2(0, 0), 0.0};
  const Vec2 goal(14, 0);
  PlanResult r;
  for (int cycle = 0; cycle < 4; ++cycle) {  // corners become nodes after confirm_votes cycles
    planner.ObserveAt(at.position_m);
    r = planner.Plan(at, goal);
  }
  ASSERT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_EQ(planner.NodeCount(), 4U);  // the wall's two ends, two nodes each
  EXPECT_EQ(r.path.back(), goal);
  EXPECT_TRUE(planner.PathSafe(r.path));
  // Around one end: longer than the straight line, shorter than a wide detour.
  const double around_m = 2.0 * std::hypot(6.15, 4.0 + 0.15 + 0.85);
  EXPECT_GT(PathLength(r.path), 14.0);
  EXPECT_LT(PathLength(r.path), around_m + 1.5);
  // The graph is in the diagnostics (nodes and edges for the renderer).
  EXPECT_EQ(planner.Diagnostics().graph_node_count, 4U);
  EXPECT_EQ(planner.Diagnostics().graph_nodes.size(), 4U);
  EXPECT_FALSE(planner.Diagnostics().graph_edges.empty());
}

// ---- DSVP's global-graph rules ------------------------------------------------------------------

class DsvpGraphRules : public ::testing::Test {
 protected:
  DsvpGraphRules() : grid_(kRes) { FillDisc(grid_, Vec2::Zero(), 15.0, CellState::kFree); }
  int Add(double x, double y) { return builder_.AddPathVertex(graph_, grid_, Vec3(x, y, 0.0)); }
  TraversabilityGrid grid_;
  Graph graph_;
  DsvpGraphBuilder builder_;
};

TEST_F(DsvpGraphRules, SpacingAndLongestEdge) {
  EXPECT_EQ(Add(0, 0), 0);
  EXPECT_EQ(Add(0.8, 0), -1);  // closer than 1 m to the graph: a duplicate
  EXPECT_EQ(Add(7.0, 0), -1);  // farther than 6 m: too long an edge
  EXPECT_EQ(Add(1.5, 0), 1);
  EXPECT_TRUE(graph_.HasEdge(0, 1));  // the edge to the nearest vertex
}

TEST_F(DsvpGraphRules, AnEdgeWithinThreeMetresOnlyWhereTheGraphPathIsAtLeast1Point4TimesLonger) {
  ASSERT_EQ(Add(0, 0), 0);    // Q
  ASSERT_EQ(Add(1.5, 0), 1);  // P, joined to Q
  // X nearly in line behind P: the path X-P-Q is 1.003 x |XQ| (< 1.4): no X-Q edge.
  const int x = Add(2.9, 0.2);
  ASSERT_GE(x, 0);
  EXPECT_TRUE(graph_.HasEdge(x, 1));
  EXPECT_FALSE(graph_.HasEdge(x, 0));
  // Y beside P: the path Y-P-Q is 2.7 m, 1.41 x |YQ| = 1.92 m: the Y-Q edge is added.
  const int y = Add(1.5, -1.2);
  ASSERT_GE(y, 0);
  EXPECT_TRUE(graph_.HasEdge(y, 1));
  EXPECT_TRUE(graph_.HasEdge(y, 0));
}

TEST_F(DsvpGraphRules, EdgesAreCheckedOnTheMapAndKeyposesChainTheRoute) {
  FillRect(grid_, Vec2(0.9, 0.6), Vec2(1.2, 3.0), CellState::kObstacle);  // a wall between two vertices
  ASSERT_EQ(Add(0, 2), 0);
  EXPECT_EQ(Add(2.1, 2), -1);  // its only edge would cross the wall: no isolated vertex
  // Keyposes (the vehicle's positions) every 0.5 m, chained by unchecked edges.
  Graph route;
  const int k0 = builder_.AddKeypose(route, grid_, Vec3(0, -2, 0));
  const int k1 = builder_.AddKeypose(route, grid_, Vec3(0.6, -2, 0));
  EXPECT_EQ(builder_.AddKeypose(route, grid_, Vec3(0.9, -2, 0)), -1);  // 0.3 m on: too close
  const int k2 = builder_.AddKeypose(route, grid_, Vec3(1.2, -2, 0));
  EXPECT_TRUE(route.HasEdge(k0, k1));
  EXPECT_TRUE(route.HasEdge(k1, k2));
}

TEST(DsvpRrt, GrowsAFixedSpacingGraphWithEdgesOfAtMostSixMetres) {
  auto planner = MakePlanner("dsvp-rrt", PlannerConfig{});
  EXPECT_EQ(planner->Name(), "dsvp-rrt");
  auto& fpas = dynamic_cast<FpasPlanner&>(*planner);
  FillDisc(fpas.MutableMap().MutableGrid(), Vec2::Zero(), 15.0, CellState::kFree);
  for (int i = 0; i < 10; ++i) planner->Plan({Vec2(0.2 * i, 0), 0.0}, Vec2(60, 0));
  const Graph& graph = fpas.GlobalGraph();
  ASSERT_GT(graph.NodeCount(), 5U);
  for (const auto& [a, b] : graph.EdgeList()) EXPECT_LE((graph.Node(a) - graph.Node(b)).head<2>().norm(), 6.0 + 1e-9);
  for (std::size_t a = 0; a < graph.NodeCount(); ++a) {
    for (std::size_t b = a + 1; b < graph.NodeCount(); ++b) {
      EXPECT_GE((graph.Node(static_cast<int>(a)) - graph.Node(static_cast<int>(b))).head<2>().norm(), 0.5 - 1e-9);
    }
  }
}

// ---- The oracle --------------------------------------------------------------------------------

TEST(Oracle, PlansTheGroundTruthsOptimum) {
  const worlds::WorldSpec world = fpas::testing::WallWorld();
  const worlds::GroundTruth truth = worlds::ComputeGroundTruth(world);
  ASSERT_TRUE(truth.all_reachable);
  OracleOptions exact;  // the ground truth's own inflation for both searches
  exact.inflation_radius_m = exact.min_inflation_radius_m = worlds::kDefaultVehicleRadius_m;
  OraclePlanner oracle(truth.obstacles, exact);
  const PlanResult r = oracle.Plan(world.start, world.goals[0]);  // no scan needed
  ASSERT_EQ(r.status, PlanStatus::kPathFound);
  EXPECT_NEAR(PathLength(r.path), truth.legs[0].optimum.length_m, 1e-9);
  EXPECT_GT(truth.legs[0].optimum.length_m, 20.0);  // around the wall
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_LE((r.path[i] - r.path[i - 1]).norm(), 1.0 + 1e-9);

  // The default keeps more room (0.7 m) where that costs little: a little longer, never shorter.
  OraclePlanner roomy(truth.obstacles);
  const double roomy_m = PathLength(roomy.Plan(world.start, world.goals[0]).path);
  EXPECT_GT(roomy_m, truth.legs[0].optimum.length_m);
  EXPECT_LT(roomy_m, 1.05 * truth.legs[0].optimum.length_m);
}

TEST(Oracle, FollowsItsPlanAndReplansOnlyWhenFarOff) {
  const worlds::WorldSpec world = fpas::testing::WallWorld();
  OraclePlanner oracle(worlds::RasterizeObstacles(world, {}));
  const PlanResult first = oracle.Plan(world.start, world.goals[0]);
  ASSERT_EQ(first.status, PlanStatus::kPathFound);
  const PlanResult later = oracle.Plan({first.path[5], 0.0}, world.goals[0]);  // 5 m along
  EXPECT_EQ(oracle.Plans(), 1);
  EXPECT_NEAR(PathLength(later.path),
              PathLength(first.path) - PathLength(Path2(first.path.begin(), first.path.begin() + 6)), 1e-6);
  oracle.Plan({first.path[5] + Vec2(0, -3.0), 0.0}, world.goals[0]);  // pushed 3 m off
  EXPECT_EQ(oracle.Plans(), 2);
  EXPECT_EQ(oracle.Plan({world.goals[0] + Vec2(0.5, 0), 0.0}, world.goals[0]).status, PlanStatus::kGoalReached);
}

// ---- The registry ------------------------------------------------------------------------------

TEST(MakePlanner, BuildsEveryBaselineAndNamesThemAll) {
  const worlds::WorldSpec world = fpas::testing::WallWorld();
  const OccupancyGrid2 truth = worlds::RasterizeObstacles(world, {});
  PlannerPrior prior;
  prior.ground_truth_obstacles = &truth;
  for (const std::string& name : PlannerNames()) EXPECT_EQ(MakePlanner(name, PlannerConfig{}, prior)->Name(), name);
  EXPECT_EQ(PlannerNames().size(), 7U);
  EXPECT_TRUE(NeedsGroundTruth("oracle"));
  EXPECT_FALSE(NeedsGroundTruth("grid"));
  EXPECT_THROW(MakePlanner("oracle", PlannerConfig{}), InputError);  // no ground truth given
  try {
    MakePlanner("rrt-star", PlannerConfig{});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("far, grid, oracle"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fpas::planner
