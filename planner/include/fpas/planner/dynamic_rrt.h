#pragma once
// The dynamically-expanded RRT of the reactive stage (paper Alg. 2, after DSVP): rooted at the
// vehicle, kept across cycles (re-rooted and pruned to what stays near the vehicle), expanded by
// sampling inside the sensor range with priority near a target (the local frontier closest to the
// goal), rejecting samples too close to the tree, with every edge checked on the 2.5D grid.

#include <optional>
#include <vector>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/common/rng.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner {

struct RrtOptions {
  /// Samples are drawn in a disc of this radius around the vehicle: the free-space range.
  double sample_radius_m = 15.0;
  /// Longest edge (DSVP: 1.0 tunnel, 1.3 forest, 1.5 garage); also the path's waypoint spacing.
  double extension_m = 1.3;
  /// New nodes closer than this to any tree node are rejected ("too close to the tree").
  double min_node_spacing_m = 0.6;
  /// Probability that a sample is drawn near the bias target instead of the whole disc (DSVP 0.25).
  double bias_probability = 0.3;
  /// Radius of the disc around the bias target.
  double bias_radius_m = 3.0;
  /// New nodes added per cycle at most (DSVP ~120 in a fresh tree; the tree is kept, so fewer).
  int max_new_nodes_per_cycle = 60;
  /// Tree size cap (DSVP 200).
  int max_nodes = 300;
  /// Sampling attempts per cycle at most.
  int max_iterations_per_cycle = 400;
  /// Re-rooting keeps old nodes within this radius of the new root (DSVP 15 m).
  double keep_radius_m = 15.0;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"sample_radius_m", "samples are drawn in a disc of this radius around the vehicle (m)", 1e-3},
      sample_radius_m);
    v(FieldInfo{"extension_m", "longest tree edge (m)", 1e-3}, extension_m);
    v(FieldInfo{"min_node_spacing_m", "new nodes closer than this to the tree are rejected (m)", 0.0}, min_node_spacing_m);
    v(FieldInfo{"bias_probability", "probability of sampling near the bias target", 0.0, 1.0}, bias_probability);
    v(FieldInfo{"bias_radius_m", "radius of the disc around the bias target (m)", 0.0}, bias_radius_m);
    v(FieldInfo{"max_new_nodes_per_cycle", "new nodes per cycle at most", 0, 1e9}, max_new_nodes_per_cycle);
    v(FieldInfo{"max_nodes", "tree size cap (the root included)", 1, 1e9}, max_nodes);
    v(FieldInfo{"max_iterations_per_cycle", "sampling attempts per cycle at most", 0, 1e9}, max_iterations_per_cycle);
    v(FieldInfo{"keep_radius_m", "re-rooting keeps old nodes within this of the new root (m)", 0.0}, keep_radius_m);
  }
};

struct RrtNode {
  Vec2 position_m = Vec2::Zero();
  double ground_z_m = 0.0;
  int parent = -1;          ///< -1 for the root (index 0)
  double cost_m = 0.0;      ///< path length from the root
  double gain = 0.0;        ///< Gain(n), Eq. 1's summand
  double path_gain = 0.0;   ///< I(P_n): gains summed from the root's child to n
};

class DynamicRrt {
 public:
  explicit DynamicRrt(RrtOptions options = {}) : options_(options) {}

  /// Makes root_m the new root and re-attaches the kept old nodes (nearest first, each to the
  /// nearest new-tree node it has a traversable edge to); the rest are pruned. Gains are kept.
  void Reroot(const TraversabilityGrid& grid, const Vec2& root_m);
  /// Adds up to max_new_nodes_per_cycle nodes; returns how many were added (indices at the end).
  int Expand(const TraversabilityGrid& grid, const std::optional<Vec2>& bias_target_m, Rng& rng);
  /// Recomputes cost_m and path_gain from the parents (parents always precede children).
  void UpdatePathValues();

  const std::vector<RrtNode>& Nodes() const { return nodes_; }
  std::vector<RrtNode>& MutableNodes() { return nodes_; }
  /// Node indices from the root to i.
  std::vector<int> PathTo(int i) const;
  void Clear() { nodes_.clear(); }
  const RrtOptions& options() const { return options_; }

 private:
  int Nearest(const Vec2& p) const;
  double NearestDistance(const Vec2& p) const;

  RrtOptions options_;
  std::vector<RrtNode> nodes_;
};

}  // namespace fpas::planner
