#pragma once
// 2D cell masks -> few large boxes. Shared by the occupancy-map importers and the procedural
// generators: a greedy rectangle cover keeps box counts (and ray-test cost) low.

#include <cstdint>
#include <string>
#include <vector>

#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

/// Inclusive cell rectangle [col0, col1] x [row0, row1].
struct CellRect {
  int col0 = 0, row0 = 0, col1 = 0, row1 = 0;
};

/// Covers the set cells of a row-major mask exactly, with disjoint rectangles (greedy: widest run
/// first, then grown along rows while the whole run is set).
std::vector<CellRect> CoverWithRectangles(const std::vector<std::uint8_t>& mask, int cols, int rows);

/// Places for each set cell region an axis-aligned box from z_bottom_m to z_bottom_m + height_m.
/// Cell (col, row) covers origin + cell_size * [col, col+1) x [row, row+1), row 0 at min y; the
/// whole mask is rotated by yaw_rad about `origin_m` (ROS map origins can be rotated).
void AddExtrudedBoxes(const std::vector<std::uint8_t>& mask, int cols, int rows, const Vec2& origin_m,
                      double cell_size_m, double yaw_rad, double z_bottom_m, double height_m,
                      const std::string& name_prefix, WorldSpec& world);

}  // namespace fpas::worlds
