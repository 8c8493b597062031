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
}

void Graph::RemoveEdge(int a, int b) {
  auto erase = [](std::vector<Edge>& edges, int to) {
    edges.erase(std::remove_if(edges.begin(), edges.end(), [to](const Edge& e) { return e.to == to; }), edges.end());
  };
  erase(adjacency_[static_cast<std::size_t>(a)], b);
  erase(adjacency_[static_cast<std::size_t>(b)], a);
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
  const auto n = graph.NodeCount();
  if (start < 0 || goal < 0 || static_cast<std::size_t>(start) >= n || static_cast<std::size_t>(goal) >= n) {
    return std::nullopt;
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(start)] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    if (u == goal) break;
    for (const Graph::Edge& e : graph.Neighbours(u)) {
      const double nd = d + e.cost_m;
      if (nd < dist[static_cast<std::size_t>(e.to)]) {
        dist[static_cast<std::size_t>(e.to)] = nd;
        parent[static_cast<std::size_t>(e.to)] = u;
        open.push({nd, e.to});
      }
    }
  }
  if (!std::isfinite(dist[static_cast<std::size_t>(goal)])) return std::nullopt;
  std::vector<int> path;
  for (int v = goal; v != -1; v = parent[static_cast<std::size_t>(v)]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace fpas::planner
