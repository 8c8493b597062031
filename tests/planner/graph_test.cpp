#include <gtest/gtest.h>

#include <cmath>

#include "fpas/common/rng.h"
#include "fpas/planner/graph.h"
#include "fpas/planner/grid_search.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

// 0 -- 1 -- 2
// |         |
// 3 ------- 4      plus an isolated node 5
Graph Square() {
  Graph g;
  g.AddNode({0, 0, 0});
  g.AddNode({1, 0, 0});
  g.AddNode({2, 0, 0});
  g.AddNode({0, -1, 0});
  g.AddNode({2, -1, 0});
  g.AddNode({9, 9, 0});
  g.AddEdge(0, 1, 1.0);
  g.AddEdge(1, 2, 1.0);
  g.AddEdge(0, 3, 1.0);
  g.AddEdge(3, 4, 2.5);
  g.AddEdge(4, 2, 1.0);
  return g;
}

TEST(Dijkstra, FindsTheShortestPathOnAKnownGraph) {
  Graph g = Square();
  EXPECT_EQ(DijkstraPath(g, 0, 4), (std::vector<int>{0, 1, 2, 4}));  // 3 < 1 + 2.5
  g.RemoveEdge(1, 2);
  EXPECT_EQ(DijkstraPath(g, 0, 4), (std::vector<int>{0, 3, 4}));
  EXPECT_EQ(DijkstraPath(g, 2, 2), (std::vector<int>{2}));
}

TEST(Dijkstra, ReportsDisconnectedAndInvalidNodes) {
  const Graph g = Square();
  EXPECT_FALSE(DijkstraPath(g, 0, 5).has_value());
  EXPECT_FALSE(DijkstraPath(g, 0, 17).has_value());
  EXPECT_FALSE(DijkstraPath(g, -1, 2).has_value());
}

TEST(Graph, EdgesAreUndirectedAndUnique) {
  Graph g = Square();
  g.AddEdge(1, 0, 5.0);  // already there
  g.AddEdge(2, 2, 1.0);  // self edge ignored
  EXPECT_EQ(g.EdgeCount(), 5U);
  EXPECT_TRUE(g.HasEdge(4, 3));
  EXPECT_EQ(g.EdgeList().front(), (std::pair<int, int>{0, 1}));
}

TEST(Graph, NearestAndWithinUseThePlane) {
  const Graph g = Square();
  EXPECT_EQ(g.NearestNode(Vec2(1.9, -0.8)), 4);
  EXPECT_EQ(g.NodesWithin(Vec2(0.1, 0.0), 1.05), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(Graph().NearestNode(Vec2::Zero()), -1);
}

TEST(Graph, SpatialHashAgreesWithBruteForce) {
  Graph g;
  Rng rng(8);
  for (int i = 0; i < 400; ++i) g.AddNode({rng.Uniform(-30, 30), rng.Uniform(-30, 30), 0});
  g.AddNode({500, 500, 0});  // far outlier: the linear fallback
  for (int q = 0; q < 200; ++q) {
    const Vec2 p(rng.Uniform(-60, 60), rng.Uniform(-60, 60));
    int brute = 0;
    for (std::size_t i = 1; i < g.NodeCount(); ++i) {
      if ((g.Node(static_cast<int>(i)).head<2>() - p).squaredNorm() < (g.Node(brute).head<2>() - p).squaredNorm()) {
        brute = static_cast<int>(i);
      }
    }
    ASSERT_EQ(g.NearestNode(p), brute);
    std::size_t within = 0;
    for (std::size_t i = 0; i < g.NodeCount(); ++i) within += (g.Node(static_cast<int>(i)).head<2>() - p).norm() <= 5.0;
    ASSERT_EQ(g.NodesWithin(p, 5.0).size(), within);
  }
  EXPECT_EQ(g.NearestNode(Vec2(480, 470)), 400);
}

}  // namespace
}  // namespace fpas::planner


namespace fpas::planner {
namespace {

TEST(ShortestKnownPath, GoesThroughTheGapInAWall) {
  TraversabilityOptions options;
  options.inflation_radius_m = 0.0;
  TraversabilityGrid grid(1.0, options);
  testing::FillGridFromAscii(grid, {
      "..........",
      "..........",
      "#######.##",
      "..........",
      "..........",
  });
  // From (0.5, 0.5) below the wall to (0.5, 4.5) above it: the only way is the gap at x = 7.
  const auto path = ShortestKnownPath(grid, Vec2(0.5, 0.5), Vec2(0.5, 4.5));
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), Vec2(0.5, 0.5));
  EXPECT_EQ(path->back(), Vec2(0.5, 4.5));
  bool through_gap = false;
  for (const Vec2& p : *path) {
    EXPECT_NE(grid.State(grid.IndexOf(p)), CellState::kObstacle);
    through_gap = through_gap || grid.IndexOf(p) == CellIndex{7, 2};
  }
  EXPECT_TRUE(through_gap);
  // The 8-connected optimum, by hand: diagonals may not cut a wall's corner, so the gap cell is
  // entered and left straight: (0,0) -> (7,1) is one diagonal and six straight steps, then two
  // straight steps through (7,2) to (7,3), then the mirror image to (0,4).
  EXPECT_NEAR(PathLength(*path), 2.0 * (6.0 + std::sqrt(2.0)) + 2.0, 1e-9);
}

TEST(ShortestKnownPath, NoneThroughUnknownOrToAnObstacle) {
  TraversabilityOptions options;
  options.inflation_radius_m = 0.0;
  TraversabilityGrid grid(1.0, options);
  testing::FillGridFromAscii(grid, {
      ".....",
      "     ",
      ".....",
  });
  EXPECT_FALSE(ShortestKnownPath(grid, Vec2(0.5, 0.5), Vec2(0.5, 2.5)).has_value());  // unknown row between
  testing::FillGridFromAscii(grid, {"..#.."});
  EXPECT_FALSE(ShortestKnownPath(grid, Vec2(0.5, 0.5), Vec2(2.5, 0.5)).has_value());  // goal on an obstacle
}

}  // namespace
}  // namespace fpas::planner

namespace fpas::planner {
namespace {

TEST(Graph, RevisionMovesWithEveryChangeAndOnlyThen) {
  // FPAS copies its graph into the diagnostics only when the revision moved.
  Graph g;
  const std::uint64_t r0 = g.revision();
  const int a = g.AddNode(Vec3(0, 0, 0));
  const int b = g.AddNode(Vec3(1, 0, 0));
  const std::uint64_t r1 = g.revision();
  EXPECT_GT(r1, r0);
  g.AddEdge(a, b, 1.0);
  const std::uint64_t r2 = g.revision();
  EXPECT_GT(r2, r1);
  g.AddEdge(a, b, 1.0);  // already there: nothing changes
  g.AddEdge(a, a, 0.0);  // a self-edge is ignored
  EXPECT_EQ(g.revision(), r2);
  g.RemoveEdge(a, b);
  EXPECT_GT(g.revision(), r2);
  EXPECT_EQ(g.EdgeCount(), 0U);
}

}  // namespace
}  // namespace fpas::planner
