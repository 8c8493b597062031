#pragma once
// An undirected, weighted graph of 3D waypoints with Dijkstra search: FPAS's global graph, and
// reusable by the baselines (DSVP's fixed-spacing graph, visibility graphs).

#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "fpas/common/geometry.h"

namespace fpas::planner {

class Graph {
 public:
  struct Edge {
    int to;
    double cost_m;
  };

  int AddNode(const Vec3& p_world);
  /// Undirected edge; a repeated edge updates nothing. Self-edges are ignored.
  void AddEdge(int a, int b, double cost_m);
  void RemoveEdge(int a, int b);
  bool HasEdge(int a, int b) const;

  /// Nearest node in the x-y plane, or -1 for an empty graph (ties: the lower index). A spatial
  /// hash of 2 m buckets keeps this and NodesWithin independent of the graph's size.
  int NearestNode(const Vec2& p_world) const;
  /// Nodes within radius_m in the x-y plane, nearest first.
  std::vector<int> NodesWithin(const Vec2& p_world, double radius_m) const;

  std::size_t NodeCount() const { return nodes_.size(); }
  std::size_t EdgeCount() const;
  const Vec3& Node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const std::vector<Vec3>& Nodes() const { return nodes_; }
  const std::vector<Edge>& Neighbours(int i) const { return adjacency_[static_cast<std::size_t>(i)]; }
  /// Each undirected edge once (a < b), for diagnostics and rendering.
  std::vector<std::pair<int, int>> EdgeList() const;
  /// Counts every change of nodes or edges: a copy taken at one revision is current while it
  /// holds (FPAS copies its graph into the diagnostics only when it changed).
  std::uint64_t revision() const { return revision_; }

 private:
  static constexpr double kBucketM = 2.0;
  static std::int64_t BucketKey(std::int32_t bx, std::int32_t by) {
    return (static_cast<std::int64_t>(bx) << 32) ^ static_cast<std::uint32_t>(by);
  }
  std::int32_t BucketOf(double v) const { return static_cast<std::int32_t>(std::floor(v / kBucketM)); }

  std::vector<Vec3> nodes_;
  std::vector<std::vector<Edge>> adjacency_;
  std::unordered_map<std::int64_t, std::vector<int>> buckets_;
  std::uint64_t revision_ = 0;
};

/// Shortest path from start to goal (node indices, both included), or nullopt when disconnected.
std::optional<std::vector<int>> DijkstraPath(const Graph& graph, int start, int goal);

/// A node with an extra cost: the length of a connection from a point off the graph (the
/// vehicle, a goal) to that node.
struct NodeCost {
  int node = -1;
  double cost_m = 0.0;
};
struct MultiPath {
  std::vector<int> nodes;  ///< from the chosen source node to the chosen target node
  double cost_m = 0.0;     ///< source cost + graph path + target cost
};
/// The cheapest path from any source to any target, counting their extra costs: one search
/// serves "from the vehicle, via any node it sees, to any node that sees the goal".
std::optional<MultiPath> DijkstraPath(const Graph& graph, const std::vector<NodeCost>& sources,
                                      const std::vector<NodeCost>& targets);

/// True when a path from a to b no longer than max_cost_m exists. The search stops at that
/// cost, so it touches only the nodes near a (DSVP's "is the existing path short enough" test).
bool PathWithin(const Graph& graph, int a, int b, double max_cost_m);

}  // namespace fpas::planner
