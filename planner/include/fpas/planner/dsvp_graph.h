#pragma once
// DSVP's global-graph rules (HongbiaoZ/dsv_planner, dual_state_graph.cpp; see docs/baselines.md),
// for the dsvp-rrt baseline: FPAS's planner with this graph update instead of Eq. 8. Fixed
// spacing, no openness: a candidate joins when it is at least min_vertex_spacing_m and at most
// max_edge_m from the graph, with an edge to its nearest vertex and edges to the vertices within
// connect_radius_m whose existing graph path is >= existing_path_ratio x the straight edge.

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/planner/graph.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner {

struct DsvpGraphOptions {
  /// Candidates closer than this to a graph vertex are duplicates (DSVP kMinVertexDist, forest 1 m).
  double min_vertex_spacing_m = 1.0;
  /// The vehicle's own positions (keyposes) join at this spacing (DSVP: kMinVertexDist / 2).
  double keypose_spacing_m = 0.5;
  /// A new vertex gets edges to the vertices within this radius (DSVP kConnectVertexDistMax)...
  double connect_radius_m = 3.0;
  /// ...where the graph's existing path between the two is at least this many times the straight
  /// edge (DSVP kExistingPathRatioThresholdGlobal): no edge that only duplicates a short detour.
  double existing_path_ratio = 1.4;
  /// Candidates farther than this from the graph, and longer edges, are rejected (kMaxLongEdgeDist).
  double max_edge_m = 6.0;
  /// Edges steeper than this, or rising more than max_edge_rise_m, are rejected
  /// (kMaxVertexAngleAlongZ, kMaxVertexDiffAlongZ).
  double max_edge_slope_deg = 38.0;
  double max_edge_rise_m = 0.5;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"min_vertex_spacing_m", "candidates closer than this to a vertex are duplicates (m)", 1e-3},
      min_vertex_spacing_m);
    v(FieldInfo{"keypose_spacing_m", "the vehicle's positions join at this spacing (m)", 1e-3}, keypose_spacing_m);
    v(FieldInfo{"connect_radius_m", "a new vertex gets edges to the vertices within this (m)", 0.0}, connect_radius_m);
    v(FieldInfo{"existing_path_ratio", "no edge where the graph path is shorter than this x the edge", 1.0},
      existing_path_ratio);
    v(FieldInfo{"max_edge_m", "longest edge; farther candidates are rejected (m; > min_vertex_spacing_m)", 1e-3},
      max_edge_m);
    v(FieldInfo{"max_edge_slope_deg", "steeper edges are rejected (deg)", 0.0, 90.0}, max_edge_slope_deg);
    v(FieldInfo{"max_edge_rise_m", "edges rising more are rejected (m)", 0.0}, max_edge_rise_m);
  }
};

class DsvpGraphBuilder {
 public:
  explicit DsvpGraphBuilder(DsvpGraphOptions options = {});

  /// A vertex of a local path (DSVP: the best path and every path with gain). Returns the new
  /// vertex, or -1 when the candidate is rejected. Every edge is also checked on the 2.5D map
  /// (DSVP checks its OctoMap box along them); a candidate whose edge to its nearest vertex fails
  /// is rejected, so no vertex is ever isolated.
  int AddPathVertex(Graph& graph, const TraversabilityGrid& grid, const Vec3& p_world) const;
  /// The vehicle's position: joins at keypose_spacing_m, with an unchecked edge to the previous
  /// keypose vertex (the route just driven, as DSVP), plus the path-vertex edges.
  int AddKeypose(Graph& graph, const TraversabilityGrid& grid, const Vec3& p_world);

  const DsvpGraphOptions& options() const { return options_; }

 private:
  int Add(Graph& graph, const TraversabilityGrid& grid, const Vec3& p_world, double spacing_m,
          int keypose_parent) const;
  /// DSVP's zCollisionCheck: too steep or too high a rise between two vertices.
  bool TooSteep(const Vec3& a, const Vec3& b) const;

  DsvpGraphOptions options_;
  int previous_keypose_ = -1;
};

}  // namespace fpas::planner
