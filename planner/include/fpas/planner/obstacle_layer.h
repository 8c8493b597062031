#pragma once
// The free-space planners' view of the shared map (grid and far; docs/baselines.md), like a
// costmap obstacle layer (Nav2's obstacle_max_range): a cell counts as an obstacle only once the
// map has classified it so while it lay within trust_range_m of the sensor, and until the map,
// seeing it again within that range, says otherwise. Beyond the map's free range no free space is
// cleared, so a LiDAR hit on ground rising ahead cannot be told from a wall there; FPAS never
// plans over such cells (it needs known free space), but a planner that treats unknown space as
// free would take them for walls. Confirmed obstacles are inflated by the map's inflation radius;
// everything else inside the usable region (free, unknown, unconfirmed) is passable. Cells within
// caution_radius_m of a confirmed obstacle are passable but flagged, so a search can price them
// (Nav2's inflation cost): shortest paths otherwise hug the inflation's edge, and the follower
// cuts corners.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/planner/tiled_grid.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner {

class ObstacleLayer {
 public:
  /// trust_range_m: the map's free range (MapOptions::free_range_m), FAR's terrain_range (15 m).
  /// caution_radius_m: 0 for none; else more than the grid's inflation radius.
  ObstacleLayer(const TraversabilityGrid& grid, double trust_range_m, double caution_radius_m = 0.0);

  /// Re-reads the map's cells within trust_range_m of a sensor position (call once per scan).
  /// Returns how many cells changed confirmation.
  std::size_t Update(const Vec2& sensor_xy_m);

  /// A confirmed obstacle, or within the inflation radius of one.
  bool IsBlocked(const CellIndex& index) const;
  /// Not blocked and inside the usable region: the free-space assumption.
  bool IsPassable(const CellIndex& index) const { return !IsBlocked(index) && grid_.InRegion(index); }
  bool IsConfirmedObstacle(const CellIndex& index) const;
  /// Within caution_radius_m (+ half a cell) of a confirmed obstacle.
  bool InCaution(const CellIndex& index) const;
  /// Ground height where the map observed it (free cells whose ground was hit), else nothing.
  std::optional<double> KnownGroundZ(const CellIndex& index) const;
  /// IsPassable, InCaution and KnownGroundZ of one cell together, one lookup per map (a grid
  /// search's snapshot re-reads thousands of cells a cycle).
  struct CellView {
    bool passable = false;
    bool caution = false;
    std::optional<double> known_ground_z_m;
  };
  CellView View(const CellIndex& index) const;

  /// Edge check: every cell under the segment passable, the padded footprint clear of confirmed
  /// obstacles at every pose along it (TraversabilityGrid::SegmentTraversable's rule), known ground heights of consecutive known
  /// cells within the map's max_step_m and the rise between the first and last known within
  /// max_slope_deg. With escape_from_start, leading blocked cells that are not confirmed obstacles
  /// pass until the first passable one (a vehicle next to a wall must be able to leave). With
  /// avoid_caution, caution cells past that prefix fail too (path shortcuts that must not bring a
  /// path back against the obstacles its search kept away from).
  bool SegmentPassable(const Vec2& a_m, const Vec2& b_m, bool escape_from_start = false,
                       bool avoid_caution = false) const;

  /// The walk behind SegmentPassable, for other notions of passable: passes(cell) for every cell
  /// under the segment, with the same escape rule (leading cells for which escapable(cell) holds
  /// may fail passes) and the same height checks.
  template <class Passes, class Escapable>
  bool SegmentWalk(const Vec2& a_m, const Vec2& b_m, bool escape_from_start, Passes&& passes,
                   Escapable&& escapable) const;

  const TraversabilityGrid& grid() const { return grid_; }
  double trust_range_m() const { return trust_range_m_; }

 private:
  struct Cell {
    bool confirmed = false;
    std::uint16_t confirmed_near = 0;     ///< confirmed obstacles within the inflation radius (incl. itself)
    std::uint16_t confirmed_caution = 0;  ///< confirmed obstacles within the caution radius
    std::uint16_t confirmed_near_footprint = 0;  ///< within the footprint's circumscribed radius
  };
  void SetConfirmed(const CellIndex& index, bool confirmed);

  const TraversabilityGrid& grid_;
  double trust_range_m_;
  std::vector<CellIndex> caution_offsets_;
  TiledGrid<Cell> cells_;
};

// The per-cell reads, inline: a grid search's snapshot and every edge walk call them per cell.
inline bool ObstacleLayer::IsBlocked(const CellIndex& index) const {
  const Cell* cell = cells_.Find(index);
  return cell != nullptr && cell->confirmed_near > 0;
}

inline bool ObstacleLayer::InCaution(const CellIndex& index) const {
  const Cell* cell = cells_.Find(index);
  return cell != nullptr && cell->confirmed_caution > 0;
}

inline bool ObstacleLayer::IsConfirmedObstacle(const CellIndex& index) const {
  const Cell* cell = cells_.Find(index);
  return cell != nullptr && cell->confirmed;
}

inline std::optional<double> ObstacleLayer::KnownGroundZ(const CellIndex& index) const {
  // Only where the ground itself was hit: a free cell classified by its band alone carries the
  // reference height of the scan that classified it (as TraversabilityGrid's edge checks).
  const GridCell& cell = grid_.Cell(index);
  if (cell.state != CellState::kFree || !cell.ground_observed) return std::nullopt;
  return cell.ground_z_m;
}

inline ObstacleLayer::CellView ObstacleLayer::View(const CellIndex& index) const {
  const Cell* cell = cells_.Find(index);
  CellView view;
  view.passable = !(cell != nullptr && cell->confirmed_near > 0) && grid_.InRegion(index);  // IsPassable
  view.caution = cell != nullptr && cell->confirmed_caution > 0;                            // InCaution
  view.known_ground_z_m = KnownGroundZ(index);
  return view;
}

template <class Passes, class Escapable>
bool ObstacleLayer::SegmentWalk(const Vec2& a_m, const Vec2& b_m, bool escape_from_start, Passes&& passes,
                                Escapable&& escapable) const {
  const Vec2 delta = b_m - a_m;
  const double length_m = delta.norm();
  const double res = grid_.resolution_m();
  const TraversabilityOptions& t = grid_.options();
  // Half-cell steps, as TraversabilityGrid::SegmentTraversable: no crossed cell is skipped.
  const int steps = std::max(1, static_cast<int>(std::ceil(length_m / res * 2.0)));
  bool escaping = escape_from_start;
  std::optional<double> first_z, last_z;
  CellIndex previous{0, 0};
  for (int i = 0; i <= steps; ++i) {
    const CellIndex c = grid_.IndexOf(a_m + delta * (static_cast<double>(i) / steps));
    if (i > 0 && c == previous) continue;
    previous = c;
    if (passes(c)) {
      escaping = false;
    } else if (!escaping || !escapable(c)) {
      return false;
    }
    if (const std::optional<double> z = KnownGroundZ(c)) {
      if (last_z && std::abs(*z - *last_z) > t.max_step_m) return false;
      if (!first_z) first_z = z;
      last_z = z;
    }
  }
  if (escaping) return false;  // never left the inflation: not a way out
  return !(first_z && length_m > res && std::abs(*last_z - *first_z) > std::tan(DegToRad(t.max_slope_deg)) * length_m);
}

}  // namespace fpas::planner
