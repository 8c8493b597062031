#include "fpas/planner/graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace fpas::planner {

int Graph::AddNode(const Vec3& p_world) {
  nodes_.push_back(p_world);
  adjacency_.emplace_back();
  ++revision_;
  const int id = static_cast<int>(nodes_.size()) - 1;
  buckets_[BucketKey(BucketOf(p_world.x()), BucketOf(p_world.y()))].push_back(id);
  return id;
}

bool Graph::HasEdge(int a, int b) const {
  for (const Edge& e : Neighbours(a)) {
    if (e.to == b) return true;
  }
  return false;
}

void Graph::AddEdge(int a, int b, double cost_m) {
  if (a == b || HasEdge(a, b)) return;
  adjacency_[static_cast<std::size_t>(a)].push_back({b, cost_m});
  adjacency_[static_cast<std::size_t>(b)].push_back({a, cost_m});
  ++revision_;
}

void Graph::RemoveEdge(int a, int b) {
  auto erase = [](std::vector<Edge>& edges, int to) {
    edges.erase(std::remove_if(edges.begin(), edges.end(), [to](const Edge& e) { return e.to == to; }), edges.end());
  };
  erase(adjacency_[static_cast<std::size_t>(a)], b);
  erase(adjacency_[static_cast<std::size_t>(b)], a);
  ++revision_;
}

int Graph::NearestNode(const Vec2& p_world) const {
  if (nodes_.empty()) return -1;
  const std::int32_t bx = BucketOf(p_world.x());
  const std::int32_t by = BucketOf(p_world.y());
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  // Rings of buckets outward; stop once the ring's nearest possible point is farther than the best.
  for (std::int32_t ring = 0;; ++ring) {
    const double ring_min_m = (ring - 1) * kBucketM;
    if (best >= 0 && ring_min_m > 0.0 && ring_min_m * ring_min_m > best_d2) break;
    if (best < 0 && ring > 8) {  // nothing within ~16 m: the graph is far away, scan it all
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const double d2 = (nodes_[i].head<2>() - p_world).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = static_cast<int>(i);
        }
      }
      break;
    }
    for (std::int32_t y = by - ring; y <= by + ring; ++y) {
      for (std::int32_t x = bx - ring; x <= bx + ring; ++x) {
        if (std::max(std::abs(x - bx), std::abs(y - by)) != ring) continue;  // the ring only
        auto it = buckets_.find(BucketKey(x, y));
        if (it == buckets_.end()) continue;
        for (int i : it->second) {
          const double d2 = (nodes_[static_cast<std::size_t>(i)].head<2>() - p_world).squaredNorm();
          if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
            best_d2 = d2;
            best = i;
          }
        }
      }
    }
  }
  return best;
}

std::vector<int> Graph::NodesWithin(const Vec2& p_world, double radius_m) const {
  std::vector<std::pair<double, int>> found;
  for (std::int32_t y = BucketOf(p_world.y() - radius_m); y <= BucketOf(p_world.y() + radius_m); ++y) {
    for (std::int32_t x = BucketOf(p_world.x() - radius_m); x <= BucketOf(p_world.x() + radius_m); ++x) {
      auto it = buckets_.find(BucketKey(x, y));
      if (it == buckets_.end()) continue;
      for (int i : it->second) {
        const double d2 = (nodes_[static_cast<std::size_t>(i)].head<2>() - p_world).squaredNorm();
        if (d2 <= radius_m * radius_m) found.emplace_back(d2, i);
      }
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<int> out;
  out.reserve(found.size());
  for (const auto& [d2, i] : found) out.push_back(i);
  return out;
}

std::size_t Graph::EdgeCount() const {
  std::size_t n = 0;
  for (const auto& edges : adjacency_) n += edges.size();
  return n / 2;
}

std::vector<std::pair<int, int>> Graph::EdgeList() const {
  std::vector<std::pair<int, int>> out;
  for (std::size_t a = 0; a < adjacency_.size(); ++a) {
    for (const Edge& e : adjacency_[a]) {
      if (static_cast<int>(a) < e.to) out.emplace_back(static_cast<int>(a), e.to);
    }
  }
  return out;
}

std::optional<std::vector<int>> DijkstraPath(const Graph& graph, int start, int goal) {
  auto path = DijkstraPath(graph, std::vector<NodeCost>{{start, 0.0}}, std::vector<NodeCost>{{goal, 0.0}});
  if (!path) return std::nullopt;
  return std::move(path->nodes);
}

namespace {

// Dijkstra from the sources (with their start costs) until every node cheaper than stop_cost_m is
// settled or `done` says the answer is known. Returns dist and parent per node.
struct Search {
  std::vector<double> dist;
  std::vector<int> parent;
};
template <class Done>
Search RunDijkstra(const Graph& graph, const std::vector<NodeCost>& sources, double stop_cost_m, Done&& done) {
  const auto n = graph.NodeCount();
  Search s{std::vector<double>(n, std::numeric_limits<double>::infinity()), std::vector<int>(n, -1)};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const NodeCost& src : sources) {
    if (src.node < 0 || static_cast<std::size_t>(src.node) >= n) continue;
    if (src.cost_m < s.dist[static_cast<std::size_t>(src.node)]) {
      s.dist[static_cast<std::size_t>(src.node)] = src.cost_m;
      open.push({src.cost_m, src.node});
    }
  }
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > s.dist[static_cast<std::size_t>(u)]) continue;
    if (d > stop_cost_m || done(u, d)) break;
    for (const Graph::Edge& e : graph.Neighbours(u)) {
      const double nd = d + e.cost_m;
      if (nd < s.dist[static_cast<std::size_t>(e.to)]) {
        s.dist[static_cast<std::size_t>(e.to)] = nd;
        s.parent[static_cast<std::size_t>(e.to)] = u;
        open.push({nd, e.to});
      }
    }
  }
  return s;
}

}  // namespace

std::optional<MultiPath> DijkstraPath(const Graph& graph, const std::vector<NodeCost>& sources,
                                      const std::vector<NodeCost>& targets) {
  const auto n = graph.NodeCount();
  // Per node, the cheapest way off the graph to a target (a node may be listed twice).
  std::unordered_map<int, double> exit_cost;
  for (const NodeCost& t : targets) {
    if (t.node < 0 || static_cast<std::size_t>(t.node) >= n) continue;
    auto [it, inserted] = exit_cost.emplace(t.node, t.cost_m);
    if (!inserted) it->second = std::min(it->second, t.cost_m);
  }
  if (exit_cost.empty()) return std::nullopt;
  // Settled nodes come in cost order: once the cheapest total found so far is no more than the
  // cost of the node being settled, no later node can beat it (target costs are >= 0).
  double best_total = std::numeric_limits<double>::infinity();
  int best_node = -1;
  const Search s = RunDijkstra(graph, sources, std::numeric_limits<double>::infinity(), [&](int u, double d) {
    if (d >= best_total) return true;
    if (auto it = exit_cost.find(u); it != exit_cost.end() && d + it->second < best_total) {
      best_total = d + it->second;
      best_node = u;
    }
    return false;
  });
  if (best_node < 0) return std::nullopt;
  MultiPath path;
  path.cost_m = best_total;
  for (int v = best_node; v != -1; v = s.parent[static_cast<std::size_t>(v)]) path.nodes.push_back(v);
  std::reverse(path.nodes.begin(), path.nodes.end());
  return path;
}

bool PathWithin(const Graph& graph, int a, int b, double max_cost_m) {
  bool found = false;
  RunDijkstra(graph, {{a, 0.0}}, max_cost_m, [&](int u, double) {
    found = u == b;
    return found;
  });
  return found;
}

}  // namespace fpas::planner
