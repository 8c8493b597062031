#pragma once
// Synthetic LiDAR scans and hand-made maps for planner tests and benchmarks (no Bullet): analytic
// ray casts against a ground plane, axis-aligned boxes, vertical cylinders and an optional
// ceiling, with a VLP-16-like ring layout; and an ASCII-art loader for the 2.5D grid.

#include <optional>
#include <string>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/common/scan.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner::testing {

struct Box {
  Vec3 min_m;
  Vec3 max_m;
};
struct Cylinder {
  Vec2 center_m;
  double radius_m = 0.3;
  double height_m = 5.0;
};

struct SyntheticWorld {
  double ground_z_m = 0.0;
  std::optional<double> ceiling_z_m;  ///< a horizontal plane above (tunnel roof, canopy)
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
};

struct LidarLayout {
  int rings = 16;
  int azimuth_samples = 360;
  double min_elevation_deg = -15.0;
  double max_elevation_deg = 15.0;
  double max_range_m = 30.0;
};

/// One scan from the sensor origin: each ray ends at its closest hit, or at max range (no return).
PointScan SimulateScan(const SyntheticWorld& world, const Vec3& origin_world, const LidarLayout& layout = {});

/// Fills a grid from ASCII rows (row 0 is the top, i.e. the largest y): '.' free, '#' obstacle,
/// ' ' or '?' unknown. Cell (col, row) gets index (col, rows - 1 - row); ground z = 0.
void FillGridFromAscii(TraversabilityGrid& grid, const std::vector<std::string>& rows);

/// Sets every cell whose centre lies in the axis-aligned rectangle [min_m, max_m] (ground z = 0).
void FillRect(TraversabilityGrid& grid, const Vec2& min_m, const Vec2& max_m, CellState state);
/// Sets every cell whose centre lies within radius_m of center_m (ground z = 0).
void FillDisc(TraversabilityGrid& grid, const Vec2& center_m, double radius_m, CellState state);

}  // namespace fpas::planner::testing
