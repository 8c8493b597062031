#pragma once
// far: a visibility-graph planner in the spirit of FAR (MichaelFYang/far_planner; docs/baselines.md).
// Each cycle: obstacle polygons from the observed map around the vehicle (OpenCV contours,
// far_contours.h; only obstacles the map saw within FAR's terrain range, obstacle_layer.h), their
// convex corners (pushed out of the inflation) and pillars as graph nodes, matched to the nodes of
// earlier cycles; visibility edges between nodes with unknown space attemptable and pillars
// skipped, as FAR skips them; the graph persists and grows as the map grows (nodes out of view
// are remembered, nodes in view that stop being corners are forgotten); Dijkstra from the vehicle,
// through a node it can drive to, to any node that sees the goal, replanned every cycle.
//
// FAR leaves the last metres to a local planner (the AEDE's precomputed paths), which also steps
// around the pillars its graph ignores; our follower has none. So the path's first
// local_horizon_m are re-planned on the grid (D* Lite on the obstacle layer, one shot, with the
// caution cost that keeps it off obstacles), every obstacle counted; beyond, a leg may still pass
// a pillar, and the vehicle finds its way around it when it gets there.

#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

#include "fpas/planner/cycle_planner.h"
#include "fpas/planner/d_star_lite.h"
#include "fpas/planner/far_contours.h"
#include "fpas/planner/graph.h"
#include "fpas/planner/tiled_grid.h"

namespace fpas::planner {

struct FarOptions {
  SharedPlannerOptions shared;
  ContourOptions contours;
  /// Nodes keep this much more than the map's inflation radius from the contour (which runs
  /// through obstacle-cell centres, so half a cell is added too): room for pure pursuit's corner
  /// cutting. FAR's nodes sit ~robot_dim / 2 off the contour.
  double node_margin_m = 0.3;
  /// A corner within this distance of a node is that node again (FAR matches contour vertices to
  /// its nav nodes the same way).
  double match_radius_m = 1.0;
  /// Nodes take part in edges once seen in this many cycles (FAR votes on nodes and edges before
  /// it trusts them; the OctoMap has already filtered the noise, so fewer votes suffice).
  int confirm_votes = 3;
  /// A node inside the contour window that has not been a corner for this many consecutive cycles
  /// is forgotten (a wall seen end-on turned out to continue).
  int forget_after_misses = 10;
  /// Visibility edges are at most this long (FAR's sensor range, 30 m).
  double max_edge_m = 30.0;
  /// When no path is found, every pair within reach of the vehicle is re-checked, at most once
  /// per this many cycles (pairs out of view are otherwise not re-checked).
  int recheck_blocked_every_cycles = 10;
  /// The path's first this-many metres count every obstacle, pillars too (above the follower's
  /// 2 m lookahead at 2 m/s, so it never steers at a leg that crosses a trunk).
  double safe_horizon_m = 3.0;
  /// The local planner's reach: the graph path is re-planned on the grid up to its first node at
  /// least this far along (or the goal), inside the box around both grown by 3 m.
  double local_horizon_m = 6.0;
  /// The local planner's caution zone and cost (as GridPlannerOptions).
  double caution_radius_m = 0.8;
  double caution_cost_factor = 1.0;
  /// When no node sees the goal through the graph, the vehicle heads for the node that minimises
  /// path length + this factor x its straight distance to the goal (seeing more on the way).
  double attempt_cost_factor = 2.0;

  template <class V>
  void VisitFields(V& v) {
    v.Section("shared", shared);
    VisitOwnFields(v);
  }
  template <class V>
  void VisitOwnFields(V& v) {
    v.Section("contours", contours);
    v(FieldInfo{"node_margin_m", "nodes keep this much more than the inflation from the contour (m)", 0.0}, node_margin_m);
    v(FieldInfo{"match_radius_m", "a corner within this of a node is that node again (m)", 1e-3}, match_radius_m);
    v(FieldInfo{"confirm_votes", "nodes take part in edges once seen in this many cycles", 1, 1e9}, confirm_votes);
    v(FieldInfo{"forget_after_misses", "a node in view that is no corner for this many cycles is forgotten", 1, 1e9},
      forget_after_misses);
    v(FieldInfo{"max_edge_m", "longest visibility edge (m)", 1e-3}, max_edge_m);
    v(FieldInfo{"recheck_blocked_every_cycles", "with no path, re-check blocked pairs at most once per this many cycles", 1,
                1e9},
      recheck_blocked_every_cycles);
    v(FieldInfo{"safe_horizon_m", "the path's first metres count every obstacle, pillars too (m)", 0.0}, safe_horizon_m);
    v(FieldInfo{"local_horizon_m", "the graph path is re-planned on the grid up to this far along (m)", 0.0},
      local_horizon_m);
    v(FieldInfo{"caution_radius_m", "the local planner's caution zone around confirmed obstacles (m; 0 = none)", 0.0},
      caution_radius_m);
    v(FieldInfo{"caution_cost_factor", "extra cost of a move between caution cells, per metre", 0.0}, caution_cost_factor);
    v(FieldInfo{"attempt_cost_factor", "with no node seeing the goal: weight of a node's straight distance to it", 0.0},
      attempt_cost_factor);
  }
};

class FarPlanner final : public CyclePlanner {
 public:
  explicit FarPlanner(const FarOptions& options = {});

  const FarOptions& options() const { return options_; }
  /// Nodes of the visibility graph (confirmed, not forgotten).
  std::size_t NodeCount() const { return live_nodes_; }
  /// Corners seen fewer than confirm_votes times so far.
  std::size_t PendingCount() const { return pending_.size(); }
  const Graph& VisibilityGraph() const { return graph_; }
  bool Live(int node) const { return live_[static_cast<std::size_t>(node)]; }
  /// One graph update around the vehicle (the first part of every Plan); public for tests and
  /// benchmarks.
  void UpdateGraph(const Vec2& vehicle_m);
  /// FAR's visibility: every cell under the segment inside the region and clear of the inflation
  /// of every obstacle that is not a pillar; unknown space attemptable.
  bool Visible(const Vec2& a_m, const Vec2& b_m) const;
  /// Drivable near the vehicle (every obstacle counts within safe_horizon_m along the path), and
  /// Visible beyond.
  bool PathSafe(const Path2& path) const;

 protected:
  std::optional<Path2> PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) override;
  bool PathStillUsable(const Path2& path) const override { return PathSafe(path); }

 private:
  struct Pending {
    Vec2 sum_m = Vec2::Zero();  ///< sum of the matched corner positions (the node is their mean)
    int votes = 0;
    int misses = 0;
    Vec2 Mean() const { return sum_m / votes; }
  };
  struct SolidCell {
    bool solid = false;            ///< a confirmed obstacle that is not part of a pillar
    std::uint16_t solid_near = 0;  ///< solid cells within the inflation radius (incl. itself)
  };
  void Kill(int node);
  /// Re-checks the visibility of a node to every live node within max_edge_m (adding and removing
  /// edges); with only_changed, just the pairs whose line crosses a changed tile.
  void RefreshEdges(int node, bool only_changed);
  void UpdateSolid(const ContourExtraction& extraction);
  /// Dijkstra from the nodes the vehicle can drive to, to the nodes that see goal_m_; with
  /// attempt, also to the node being attempted (or, with none, every node not yet attempted beyond
  /// the safe horizon), at attempt_cost_factor times its straight distance to the goal.
  std::optional<Path2> SearchGraph(const Vec2& vehicle_m, bool attempt);
  /// The local planner: the path's start re-planned on the grid (see local_horizon_m).
  Path2 LocalRefine(const Path2& path);
  void FillGraphDiagnostics();

  FarOptions options_;
  double clearance_m_ = 0.0;
  Graph graph_;                     // confirmed nodes; forgotten ones stay in it, isolated
  std::vector<bool> live_;          // per graph node
  std::vector<int> misses_;         // per graph node: consecutive cycles in view without its corner
  std::vector<bool> goal_visible_;  // per graph node: Visible to goal_m_
  std::size_t live_nodes_ = 0;
  std::vector<Pending> pending_;
  TiledGrid<SolidCell> solid_;
  // Where solid cells changed this cycle: 2 m tiles, dilated by one tile.
  static constexpr double kChangeTileM = 2.0;
  std::int64_t ChangeTileKey(const Vec2& p) const;
  bool CrossesChange(const Vec2& a, const Vec2& b) const;
  std::unordered_set<std::int64_t> changed_tiles_;
  int attempt_node_ = -1;              // the node being attempted (no node sees the goal)
  std::unordered_set<int> attempted_;  // nodes reached in an attempt for this goal
  std::size_t cycle_ = 0;
  std::size_t last_full_refresh_ = 0;
  DStarLite local_;
  Vec2 goal_m_ = Vec2::Zero();
};

}  // namespace fpas::planner
