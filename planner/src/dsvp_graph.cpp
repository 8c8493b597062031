#include "fpas/planner/dsvp_graph.h"

#include <cmath>

#include "fpas/common/error.h"

namespace fpas::planner {

DsvpGraphBuilder::DsvpGraphBuilder(DsvpGraphOptions options) : options_(options) {
  if (!(options.min_vertex_spacing_m > 0.0) || !(options.keypose_spacing_m > 0.0) ||
      !(options.max_edge_m > options.min_vertex_spacing_m) || !(options.existing_path_ratio >= 1.0)) {
    throw InputError(
        "DsvpGraphOptions: need spacings > 0, max_edge_m > min_vertex_spacing_m and existing_path_ratio >= 1");
  }
}

bool DsvpGraphBuilder::TooSteep(const Vec3& a, const Vec3& b) const {
  const double rise = std::abs(a.z() - b.z());
  const double run = (a - b).head<2>().norm();
  return rise > options_.max_edge_rise_m || std::atan2(rise, run) > DegToRad(options_.max_edge_slope_deg);
}

int DsvpGraphBuilder::AddPathVertex(Graph& graph, const TraversabilityGrid& grid, const Vec3& p_world) const {
  return Add(graph, grid, p_world, options_.min_vertex_spacing_m, -1);
}

int DsvpGraphBuilder::AddKeypose(Graph& graph, const TraversabilityGrid& grid, const Vec3& p_world) {
  const int id = Add(graph, grid, p_world, options_.keypose_spacing_m, previous_keypose_);
  if (id >= 0) previous_keypose_ = id;
  return id;
}

int DsvpGraphBuilder::Add(Graph& graph, const TraversabilityGrid& grid, const Vec3& p, double spacing_m,
                          int keypose_parent) const {
  const Vec2 xy = p.head<2>();
  const int nearest = graph.NearestNode(xy);
  if (nearest < 0) return graph.AddNode(p);
  const Vec3& q = graph.Node(nearest);
  const double d = (q.head<2>() - xy).norm();
  // DSVP's "already exists" and "too long" tests against the nearest vertex.
  if (d < spacing_m || d > options_.max_edge_m || std::abs(q.z() - p.z()) > options_.max_edge_rise_m) return -1;
  // Checked from the candidate, which may be the vehicle standing inside an inflation.
  const bool nearest_edge = grid.SegmentTraversable(xy, q.head<2>(), true);
  const bool keypose_edge =
      keypose_parent >= 0 && (graph.Node(keypose_parent).head<2>() - xy).norm() <= options_.max_edge_m;
  if (!nearest_edge && !keypose_edge) return -1;
  const int id = graph.AddNode(p);
  if (nearest_edge) graph.AddEdge(id, nearest, d);
  if (keypose_edge) graph.AddEdge(id, keypose_parent, (graph.Node(keypose_parent).head<2>() - xy).norm());
  // Edges to the vertices within the connect radius, nearest first, where the graph (with the
  // edges just added) has no path shorter than existing_path_ratio x the straight line.
  for (int n : graph.NodesWithin(xy, options_.connect_radius_m)) {
    if (n == id || graph.HasEdge(id, n)) continue;
    const Vec3& r = graph.Node(n);
    const double edge_m = (r.head<2>() - xy).norm();
    if (TooSteep(p, r)) continue;
    if (PathWithin(graph, id, n, options_.existing_path_ratio * edge_m)) continue;
    if (!grid.SegmentTraversable(xy, r.head<2>(), true)) continue;
    graph.AddEdge(id, n, edge_m);
  }
  return id;
}

}  // namespace fpas::planner
