#include <gtest/gtest.h>

#include "fpas/planner/dynamic_rrt.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

TraversabilityGrid OpenWithWall() {
  TraversabilityGrid grid(0.3);
  testing::FillDisc(grid, Vec2::Zero(), 16.0, CellState::kFree);
  testing::FillRect(grid, Vec2(3.0, -5.0), Vec2(3.3, 5.0), CellState::kObstacle);
  return grid;
}

TEST(DynamicRrt, EdgesAreTraversableAndNodesSpacedOut) {
  const TraversabilityGrid grid = OpenWithWall();
  DynamicRrt tree;
  Rng rng(3);
  tree.Reroot(grid, Vec2::Zero());
  const int added = tree.Expand(grid, std::nullopt, rng);
  EXPECT_EQ(added, tree.options().max_new_nodes_per_cycle);
  const auto& nodes = tree.Nodes();
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const RrtNode& parent = nodes[static_cast<std::size_t>(nodes[i].parent)];
    EXPECT_LT(nodes[i].parent, static_cast<int>(i));
    EXPECT_TRUE(grid.SegmentTraversable(parent.position_m, nodes[i].position_m));
    EXPECT_LE((parent.position_m - nodes[i].position_m).norm(), tree.options().extension_m + 1e-9);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((nodes[j].position_m - nodes[i].position_m).norm(), tree.options().min_node_spacing_m);
    }
  }
}

TEST(DynamicRrt, IsDeterministicForASeed) {
  const TraversabilityGrid grid = OpenWithWall();
  auto build = [&](std::uint64_t seed) {
    DynamicRrt tree;
    Rng rng(seed);
    tree.Reroot(grid, Vec2::Zero());
    tree.Expand(grid, Vec2(8.0, 0.0), rng);
    return tree.Nodes();
  };
  const auto a = build(11);
  const auto b = build(11);
  const auto c = build(12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position_m, b[i].position_m);
  EXPECT_NE(a.back().position_m, c.back().position_m);
}

TEST(DynamicRrt, BiasPullsSamplesTowardTheTarget) {
  const TraversabilityGrid grid = OpenWithWall();
  RrtOptions options;
  options.bias_probability = 0.9;
  DynamicRrt tree(options);
  Rng rng(5);
  tree.Reroot(grid, Vec2::Zero());
  tree.Expand(grid, Vec2(-8.0, 0.0), rng);
  int west = 0;
  for (const RrtNode& n : tree.Nodes()) west += n.position_m.x() < -4.0 ? 1 : 0;
  EXPECT_GT(west, 20);
}

TEST(DynamicRrt, RerootKeepsNearbyNodesAndPrunesFarOnes) {
  const TraversabilityGrid grid = OpenWithWall();
  RrtOptions options;
  options.keep_radius_m = 6.0;
  DynamicRrt tree(options);
  Rng rng(9);
  tree.Reroot(grid, Vec2::Zero());
  tree.Expand(grid, std::nullopt, rng);
  const std::size_t before = tree.Nodes().size();
  tree.Reroot(grid, Vec2(-1.0, 0.0));
  const auto& nodes = tree.Nodes();
  EXPECT_EQ(nodes.front().position_m, Vec2(-1.0, 0.0));
  EXPECT_GT(nodes.size(), 5U);
  EXPECT_LT(nodes.size(), before);
  for (const RrtNode& n : nodes) EXPECT_LE((n.position_m - Vec2(-1.0, 0.0)).norm(), 6.0);
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const RrtNode& parent = nodes[static_cast<std::size_t>(nodes[i].parent)];
    EXPECT_NEAR(nodes[i].cost_m, parent.cost_m + (nodes[i].position_m - parent.position_m).norm(), 1e-9);
  }
}

// Re-root attaches each kept node to the nearest node already in the new tree (of equally near
// ones, the latest) within 1.5 extensions whose edge is traversable: checked against every
// earlier node, over several re-roots of a tree grown around a wall.
TEST(DynamicRrt, RerootAttachesEachKeptNodeToTheNearestReachableEarlierNode) {
  const TraversabilityGrid grid = OpenWithWall();
  DynamicRrt tree;
  Rng rng(21);
  const double reach_m = 1.5 * tree.options().extension_m;
  int checked = 0;
  for (const Vec2& root : {Vec2(0.0, 0.0), Vec2(1.1, 0.4), Vec2(1.9, -0.7), Vec2(0.6, 1.3)}) {
    tree.Reroot(grid, root);
    const auto& nodes = tree.Nodes();
    for (std::size_t i = 1; i < nodes.size(); ++i) {
      const auto p = static_cast<std::size_t>(nodes[i].parent);
      ASSERT_LT(p, i);
      const double parent_d2 = (nodes[p].position_m - nodes[i].position_m).squaredNorm();
      EXPECT_LE(parent_d2, reach_m * reach_m);
      for (std::size_t j = 0; j < i; ++j) {
        const double d2 = (nodes[j].position_m - nodes[i].position_m).squaredNorm();
        if (d2 > reach_m * reach_m || j == p) continue;
        if (!grid.SegmentTraversable(nodes[j].position_m, nodes[i].position_m, j == 0)) continue;
        EXPECT_TRUE(d2 > parent_d2 || (d2 == parent_d2 && j < p)) << "node " << i << ": " << j << " is nearer than " << p;
      }
      ++checked;
    }
    for (int cycle = 0; cycle < 3; ++cycle) tree.Expand(grid, std::nullopt, rng);
  }
  EXPECT_GT(checked, 100);
}

TEST(DynamicRrt, PathGainSumsGainsFromTheRootsChild) {
  const TraversabilityGrid grid = OpenWithWall();
  DynamicRrt tree;
  Rng rng(1);
  tree.Reroot(grid, Vec2::Zero());
  tree.Expand(grid, std::nullopt, rng);
  auto& nodes = tree.MutableNodes();
  for (auto& n : nodes) n.gain = 1.0;
  tree.UpdatePathValues();
  const int last = static_cast<int>(nodes.size()) - 1;
  EXPECT_DOUBLE_EQ(nodes.front().path_gain, 0.0);
  EXPECT_DOUBLE_EQ(nodes.back().path_gain, static_cast<double>(tree.PathTo(last).size() - 1));
}

}  // namespace
}  // namespace fpas::planner
