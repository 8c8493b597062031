#pragma once
// A dense 2D grid of blocked / free cells and the searches on it: inflation by a radius, any-angle
// shortest paths (Lazy Theta*) and reachability. The ground truth (worlds/) rasterizes a world into
// it; the oracle planner (planner/) plans on it. It lives here so both share one implementation
// while planner/ stays independent of worlds/.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/common/path.h"

namespace fpas {

/// A 2D grid; cell (col, row) covers origin + [col, col+1) x [row, row+1) cells.
struct OccupancyGrid2 {
  Vec2 origin_m = Vec2::Zero();
  double cell_size_m = 0.2;
  int cols = 0;
  int rows = 0;
  std::vector<std::uint8_t> occupied;  ///< 1 = blocked; row-major, row 0 at min y

  bool Occupied(int col, int row) const { return occupied[Index(col, row)] != 0; }
  bool InGrid(int col, int row) const { return col >= 0 && row >= 0 && col < cols && row < rows; }
  std::size_t Index(int col, int row) const { return static_cast<std::size_t>(row) * cols + col; }
  Vec2 CellCenter(int col, int row) const { return origin_m + cell_size_m * Vec2(col + 0.5, row + 0.5); }
  /// The cell containing a point, or nullopt outside the grid.
  std::optional<std::pair<int, int>> CellOf(const Vec2& p_world) const;
  /// True outside the grid or on a blocked cell.
  bool BlockedAt(const Vec2& p_world) const;
  std::size_t OccupiedCount() const;
};

/// Every cell within `radius_m` (centre to centre) of a blocked cell becomes blocked.
OccupancyGrid2 Inflate(const OccupancyGrid2& grid, double radius_m);

/// True if every cell the segment a-b passes through is free (Amanatides-Woo traversal; at an
/// exact corner crossing both side cells must be free, so paths never squeeze between corners).
bool LineOfSight(const OccupancyGrid2& grid, const Vec2& a, const Vec2& b);

struct ShortestPathResult {
  bool reachable = false;
  Path2 path;  ///< from `from` to `to`, exact end points, straight segments between cell centres
  double length_m = 0.0;
};

/// Any-angle shortest path (Lazy Theta*, straight line-of-sight segments) on a grid whose blocked
/// cells are already inflated. The exact end points are used; their cells must be free.
ShortestPathResult ShortestPath(const OccupancyGrid2& inflated, const Vec2& from, const Vec2& to);

/// 1 for every free cell 4-connected to the cell of `from` (nothing when that cell is blocked).
std::vector<std::uint8_t> ReachableCells(const OccupancyGrid2& grid, const Vec2& from);

/// p itself when its cell is free, else the centre of the free cell nearest p within radius_m, or
/// nullopt when there is none: where a vehicle standing inside an inflation can start from.
std::optional<Vec2> NearestFreeCell(const OccupancyGrid2& grid, const Vec2& p_world, double radius_m);

}  // namespace fpas
