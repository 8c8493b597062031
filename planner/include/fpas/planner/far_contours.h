#pragma once
// The far baseline's view of obstacles (after FAR's contour_detector / contour_graph, see
// docs/baselines.md): the confirmed obstacle cells around the vehicle (obstacle_layer.h: seen
// within FAR's terrain range) become a binary image,
// OpenCV extracts their contours (cv::findContours) and simplifies them into polygons
// (cv::approxPolyDP). Polygons with a small perimeter are pillars (tree trunks, posts). Visibility
// graph nodes are the convex obstacle corners, pushed out into free space; a pillar gets a few
// nodes on a circle around it instead of FAR's one (FAR's local planner steps around a pillar on
// the way to its centre; our follower has no local planner, so the path must go around it).

#include <cstdint>
#include <vector>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/planner/obstacle_layer.h"

namespace fpas::planner {

struct ContourOptions {
  /// Contours are extracted in a square of this half-width around the vehicle (FAR's terrain_range,
  /// 15 m; here the free range + 1 m, the frontier window).
  double window_half_width_m = 16.0;
  /// approxPolyDP tolerance (FAR: ~1.5 px of its 0.15 m image; here one 0.3 m cell).
  double simplify_tolerance_m = 0.3;
  /// Polygons with a smaller perimeter are pillars (FAR: 4 x robot_dim = 3.2 m).
  double pillar_perimeter_m = 3.2;
  /// Nodes per pillar, evenly on a circle around its centre.
  int pillar_nodes = 4;
  /// Corners turning less than this are not nodes (FAR drops vertices along a wall).
  double min_corner_turn_deg = 20.0;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"window_half_width_m", "contours are extracted in a square of this half-width (m; > 1)", 1.001},
      window_half_width_m);
    v(FieldInfo{"simplify_tolerance_m", "approxPolyDP tolerance (m)", 0.0}, simplify_tolerance_m);
    v(FieldInfo{"pillar_perimeter_m", "polygons with a smaller perimeter are pillars (m)", 0.0}, pillar_perimeter_m);
    v(FieldInfo{"pillar_nodes", "nodes per pillar (at least 3 are placed)", 0, 1e6}, pillar_nodes);
    v(FieldInfo{"min_corner_turn_deg", "corners turning less than this are not nodes (deg)", 0.0, 180.0},
      min_corner_turn_deg);
  }
};

struct ObstaclePolygon {
  std::vector<Vec2> vertices_m;  ///< simplified contour through obstacle-cell centres, world frame
  bool is_hole = false;          ///< boundary of a free region enclosed by obstacles (free inside)
  bool is_pillar = false;
  std::vector<bool> on_window_edge;  ///< per vertex: on the crop's border (not a real corner)
  Vec2 centroid_m = Vec2::Zero();
  double perimeter_m = 0.0;
};

struct ContourExtraction {
  std::vector<ObstaclePolygon> polygons;
  /// The window (cells lo .. lo + size - 1) and, per cell of it (row-major from lo), whether it
  /// belongs to a pillar: the obstacle blob (8-connected) of a pillar polygon.
  CellIndex lo;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pillar;
};

/// Polygons of the confirmed obstacle cells in the window around center_m. Holes are kept only
/// when they contain center_m (FAR's rule: the free region the robot is in); others are
/// unreachable.
ContourExtraction ExtractObstaclePolygons(const ObstacleLayer& layer, const Vec2& center_m,
                                          const ContourOptions& options);

/// Candidate node positions: every convex obstacle corner (a corner protruding into free space)
/// moved clearance_m away from both adjacent edges, and pillar_nodes around each pillar at
/// clearance_m beyond its radius (far enough that the chords between them keep that clearance).
/// Corners on the window's edge are artefacts of the crop and give no node.
std::vector<Vec2> NodeCandidates(const std::vector<ObstaclePolygon>& polygons, double clearance_m,
                                 const ContourOptions& options);

}  // namespace fpas::planner
