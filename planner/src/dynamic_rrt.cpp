#include "fpas/planner/dynamic_rrt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace fpas::planner {

int DynamicRrt::Nearest(const Vec2& p) const {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double d2 = (nodes_[i].position_m - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

double DynamicRrt::NearestDistance(const Vec2& p) const {
  const int i = Nearest(p);
  return i < 0 ? std::numeric_limits<double>::infinity() : (nodes_[static_cast<std::size_t>(i)].position_m - p).norm();
}

void DynamicRrt::Reroot(const TraversabilityGrid& grid, const Vec2& root_m) {
  std::vector<RrtNode> old;
  old.swap(nodes_);
  RrtNode root;
  root.position_m = root_m;
  root.ground_z_m = grid.GroundZ(root_m);
  nodes_.push_back(root);
  // Old nodes near the new root, nearest first (ties by old index: deterministic).
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 1; i < old.size(); ++i) {
    const double d = (old[i].position_m - root_m).norm();
    if (d <= options_.keep_radius_m && d >= options_.min_node_spacing_m) order.emplace_back(d, i);
  }
  std::sort(order.begin(), order.end());
  const double reach_m = options_.extension_m * 1.5;
  // The new tree's nodes in squares a hair wider than the reach: a candidate's possible parents
  // lie in its own square and the 8 around it (at exactly the reach, rounding could put two
  // points within reach two squares apart).
  const double square_m = reach_m * (1.0 + 1e-9);
  const auto square_of = [&](const Vec2& p) {
    return std::pair<std::int64_t, std::int64_t>{static_cast<std::int64_t>(std::floor((p.x() - root_m.x()) / square_m)),
                                                 static_cast<std::int64_t>(std::floor((p.y() - root_m.y()) / square_m))};
  };
  const auto square_key = [](std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(y));
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> squares;
  const auto add_to_square = [&](std::size_t j) {
    const auto [x, y] = square_of(nodes_[j].position_m);
    squares[square_key(x, y)].push_back(j);
  };
  // A root that is not finite keeps no node (no distance to it passes): nothing to bucket.
  if (root_m.allFinite()) add_to_square(0);
  std::vector<std::pair<double, std::size_t>> within_reach;
  for (const auto& [d, i] : order) {
    if (static_cast<int>(nodes_.size()) >= options_.max_nodes) break;
    const RrtNode& candidate = old[i];
    if (!grid.IsTraversableAt(candidate.position_m)) continue;
    // Attach to the nearest new-tree node within reach that has a traversable edge (of equally
    // near ones, the latest): the nodes in reach are tried nearest first, so the edge checks stop
    // at the first that passes.
    within_reach.clear();
    const auto [cx, cy] = square_of(candidate.position_m);
    for (std::int64_t y = cy - 1; y <= cy + 1; ++y) {
      for (std::int64_t x = cx - 1; x <= cx + 1; ++x) {
        const auto it = squares.find(square_key(x, y));
        if (it == squares.end()) continue;
        for (std::size_t j : it->second) {
          const double d2 = (nodes_[j].position_m - candidate.position_m).squaredNorm();
          if (d2 <= reach_m * reach_m) within_reach.emplace_back(d2, j);
        }
      }
    }
    std::sort(within_reach.begin(), within_reach.end(),
              [](const auto& a, const auto& b) { return a.first < b.first || (a.first == b.first && a.second > b.second); });
    int parent = -1;
    for (const auto& [d2, j] : within_reach) {
      // From the root (the vehicle), an edge may start inside the inflation: the vehicle drifts
      // close to obstacles, and a tree that cannot leave its root would stall the planner.
      if (grid.SegmentTraversable(nodes_[j].position_m, candidate.position_m, j == 0)) {
        parent = static_cast<int>(j);
        break;
      }
    }
    if (parent < 0) continue;
    RrtNode kept = candidate;
    kept.parent = parent;
    kept.ground_z_m = grid.GroundZ(kept.position_m);
    nodes_.push_back(kept);
    add_to_square(nodes_.size() - 1);
  }
  UpdatePathValues();
}

int DynamicRrt::Expand(const TraversabilityGrid& grid, const std::optional<Vec2>& bias_target_m, Rng& rng) {
  if (nodes_.empty()) return 0;
  const Vec2 root = nodes_.front().position_m;
  int added = 0;
  for (int it = 0; it < options_.max_iterations_per_cycle; ++it) {
    if (added >= options_.max_new_nodes_per_cycle || static_cast<int>(nodes_.size()) >= options_.max_nodes) break;
    // Uniform in a disc (sqrt for area-uniform radius), around the bias target with priority.
    const bool biased = bias_target_m.has_value() && rng.Bernoulli(options_.bias_probability);
    const Vec2 center = biased ? *bias_target_m : root;
    const double radius = biased ? options_.bias_radius_m : options_.sample_radius_m;
    const double r = radius * std::sqrt(rng.Uniform(0.0, 1.0));
    const double a = rng.Uniform(-kPi, kPi);
    Vec2 sample = center + r * Vec2(std::cos(a), std::sin(a));
    if ((sample - root).norm() > options_.sample_radius_m) continue;
    const int nearest = Nearest(sample);
    const Vec2 from = nodes_[static_cast<std::size_t>(nearest)].position_m;
    const Vec2 delta = sample - from;
    const double length = delta.norm();
    if (length < 1e-9) continue;
    if (length > options_.extension_m) sample = from + delta * (options_.extension_m / length);
    if (NearestDistance(sample) < options_.min_node_spacing_m) continue;
    if (!grid.SegmentTraversable(from, sample, nearest == 0)) continue;  // the root may escape the inflation
    RrtNode node;
    node.position_m = sample;
    node.ground_z_m = grid.GroundZ(sample);
    node.parent = nearest;
    node.cost_m = nodes_[static_cast<std::size_t>(nearest)].cost_m + (sample - from).norm();
    nodes_.push_back(node);
    ++added;
  }
  return added;
}

void DynamicRrt::UpdatePathValues() {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    RrtNode& n = nodes_[i];
    if (n.parent < 0) {
      n.cost_m = 0.0;
      n.path_gain = 0.0;  // the root (the vehicle) is excluded from I(P): it is on every path
      continue;
    }
    const RrtNode& p = nodes_[static_cast<std::size_t>(n.parent)];
    n.cost_m = p.cost_m + (n.position_m - p.position_m).norm();
    n.path_gain = p.path_gain + n.gain;
  }
}

std::vector<int> DynamicRrt::PathTo(int i) const {
  std::vector<int> path;
  for (int v = i; v >= 0; v = nodes_[static_cast<std::size_t>(v)].parent) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace fpas::planner
