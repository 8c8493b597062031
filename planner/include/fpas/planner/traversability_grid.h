#pragma once
// The 2.5D traversability view the planners work on: one cell per OctoMap voxel column (same x-y
// resolution and alignment as the OcTree), classified free / obstacle / unknown for the vehicle's
// height band, with the observed ground height. OccupancyMap keeps it in sync with the OcTree;
// tests build tiny grids by hand with SetCell. Obstacles are inflated incrementally (a per-cell
// count of obstacle cells within the clearance radius), so an edge check is a walk over cells.

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/planner/footprint.h"
#include "fpas/planner/tiled_grid.h"

namespace fpas::planner {

enum class CellState : std::uint8_t { kUnknown = 0, kFree = 1, kObstacle = 2 };

struct GridCell {
  float ground_z_m = 0.0F;          ///< terrain height under the cell (observed, or the reference)
  CellState state = CellState::kUnknown;
  bool ground_observed = false;     ///< true when the ground itself was hit by the LiDAR
  std::uint16_t obstacles_near = 0; ///< obstacle cells within the inflation radius (incl. itself)
  /// Obstacle cells within the padded footprint's circumscribed radius: where edges need the
  /// footprint check.
  std::uint16_t obstacles_near_footprint = 0;
};

struct TraversabilityOptions {
  /// Clearance kept from obstacle cells by every edge check: the padded footprint's inscribed
  /// radius (half the rover's 0.6 m width + 0.1 m padding), within which every heading collides.
  /// Cells whose centres lie within this radius (+ half a cell) of an obstacle cell are not
  /// traversable; out to the circumscribed radius, edges are checked with the footprint itself.
  double inflation_radius_m = 0.4;
  /// Largest ground-height difference between two adjacent cells on an edge. One voxel at 0.3 m
  /// (the ground height is quantised to voxels), i.e. about what the wheels climb.
  double max_step_m = 0.35;
  /// Steepest average slope along an edge (start to end ground height over the edge length).
  double max_slope_deg = 25.0;
  /// The region the vehicle may use (a world's bounds, a geofence). Cells whose centres lie closer
  /// than the inflation radius to its edge, or outside it, are neither traversable nor frontiers:
  /// beyond a world's edge there is no ground, which a LiDAR cannot tell from unexplored space.
  /// Unbounded by default.
  Vec2 region_min_m = Vec2::Constant(-std::numeric_limits<double>::infinity());
  Vec2 region_max_m = Vec2::Constant(std::numeric_limits<double>::infinity());
  /// The vehicle's rectangle: edges near obstacles must keep it clear at their heading.
  Footprint footprint;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"inflation_radius_m", "clearance every edge check keeps from obstacle cells (m)", 0.0}, inflation_radius_m);
    v(FieldInfo{"max_step_m", "largest ground-height step between adjacent cells of an edge (m)", 0.0}, max_step_m);
    v(FieldInfo{"max_slope_deg", "steepest average slope along an edge (deg)", 0.0, 90.0}, max_slope_deg);
    // region_min_m / region_max_m are not listed: the closed loop sets them from the world's bounds.
    v.Section("footprint", footprint);
  }
};

/// Cells (relative offsets) whose centres lie within radius_m + half a cell of a cell's centre:
/// the disc an obstacle cell inflates.
std::vector<CellIndex> DiscOffsets(double radius_m, double resolution_m);

inline constexpr GridCell kUnknownCell{};  ///< what Cell gives where nothing was written

class TraversabilityGrid {
 public:
  explicit TraversabilityGrid(double resolution_m, TraversabilityOptions options = {});

  double resolution_m() const { return resolution_m_; }
  const TraversabilityOptions& options() const { return options_; }

  // Inline: every search, walk and ray of the planners runs through these (a call each cost
  // several percent of a planning cycle).
  CellIndex IndexOf(const Vec2& p_world) const {
    return {static_cast<std::int32_t>(std::floor(p_world.x() * inv_resolution_)),
            static_cast<std::int32_t>(std::floor(p_world.y() * inv_resolution_))};
  }
  Vec2 CenterOf(const CellIndex& index) const { return {(index.x + 0.5) * resolution_m_, (index.y + 0.5) * resolution_m_}; }

  /// The cell, or a default (unknown) cell where nothing was ever written.
  const GridCell& Cell(const CellIndex& index) const {
    const GridCell* cell = cells_.Find(index);
    return cell == nullptr ? kUnknownCell : *cell;
  }
  const GridCell& CellAt(const Vec2& p_world) const { return Cell(IndexOf(p_world)); }
  CellState State(const CellIndex& index) const { return Cell(index).state; }

  /// Writes a cell and keeps the inflation counts of its neighbourhood consistent.
  void SetCell(const CellIndex& index, CellState state, double ground_z_m, bool ground_observed);

  /// Free and no obstacle within the inflation radius.
  bool IsTraversable(const CellIndex& index) const;
  bool IsTraversableAt(const Vec2& p_world) const { return IsTraversable(IndexOf(p_world)); }

  /// Edge check for the planners: every cell under the segment traversable, the padded footprint
  /// clear of obstacle cells at every pose along it (heading along the segment; only where an
  /// obstacle is within the circumscribed radius), adjacent ground heights within max_step_m and
  /// the average slope within max_slope_deg. With
  /// escape_from_start, the leading cells may be inflated or unknown (never obstacle)
  /// until the first traversable cell: the vehicle itself may stand close to a wall and must be
  /// able to drive away from it.
  bool SegmentTraversable(const Vec2& a_world, const Vec2& b_world, bool escape_from_start = false) const;

  /// Ground height at p (the reference height for cells never observed).
  double GroundZ(const Vec2& p_world) const { return CellAt(p_world).ground_z_m; }

  /// Free cell with at least one unknown 4-neighbour and no obstacle 4-neighbour.
  bool IsFrontierCell(const CellIndex& index) const;

  std::size_t TileCount() const { return cells_.TileCount(); }
  /// f(CellIndex, const GridCell&) for every stored cell (renderers, plots; order unspecified).
  template <class F>
  void ForEachCell(F&& f) const {
    cells_.ForEachCell(std::forward<F>(f));
  }
  /// Counts of known cells (free, obstacle), for diagnostics.
  std::size_t CountState(CellState state) const;
  /// Inside the usable region (see TraversabilityOptions::region_min_m).
  bool InRegion(const CellIndex& index) const {
    const Vec2 c = CenterOf(index);
    const double margin = options_.inflation_radius_m;
    return c.x() >= options_.region_min_m.x() + margin && c.y() >= options_.region_min_m.y() + margin &&
           c.x() <= options_.region_max_m.x() - margin && c.y() <= options_.region_max_m.y() - margin;
  }
  /// The cells (relative offsets) an obstacle cell inflates: its inflation disc.
  const std::vector<CellIndex>& InflationOffsets() const { return inflation_offsets_; }
  /// The cells (relative offsets) within the padded footprint's circumscribed radius (+ half a
  /// cell) of an obstacle cell.
  const std::vector<CellIndex>& FootprintOffsets() const { return footprint_offsets_; }
  /// The padded footprint at (centre, heading) covers no obstacle cell.
  bool FootprintClear(const Vec2& centre_m, double yaw_rad) const { return FootprintClear(centre_m, yaw_rad, options_.footprint); }
  bool FootprintClear(const Vec2& centre_m, double yaw_rad, const Footprint& footprint) const;

 private:
  double resolution_m_;
  double inv_resolution_;
  TraversabilityOptions options_;
  std::vector<CellIndex> inflation_offsets_;
  std::vector<CellIndex> footprint_offsets_;
  TiledGrid<GridCell> cells_;
};

}  // namespace fpas::planner
