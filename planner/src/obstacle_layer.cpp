#include "fpas/planner/obstacle_layer.h"

#include <algorithm>
#include <cmath>

#include "fpas/common/error.h"

namespace fpas::planner {

ObstacleLayer::ObstacleLayer(const TraversabilityGrid& grid, double trust_range_m, double caution_radius_m)
    : grid_(grid), trust_range_m_(trust_range_m) {
  if (!(trust_range_m > 0.0)) throw InputError("ObstacleLayer: trust_range_m must be > 0");
  if (!(caution_radius_m >= 0.0)) throw InputError("ObstacleLayer: caution_radius_m must be >= 0");
  // The same disc rule as the grid's inflation: centres within the radius + half a cell.
  if (caution_radius_m > 0.0) caution_offsets_ = DiscOffsets(caution_radius_m, grid.resolution_m());
}

void ObstacleLayer::SetConfirmed(const CellIndex& index, bool confirmed) {
  cells_.Mutable(index).confirmed = confirmed;
  for (const CellIndex& offset : grid_.InflationOffsets()) {
    Cell& near = cells_.Mutable({index.x + offset.x, index.y + offset.y});
    near.confirmed_near = static_cast<std::uint16_t>(near.confirmed_near + (confirmed ? 1 : -1));
  }
  for (const CellIndex& offset : caution_offsets_) {
    Cell& near = cells_.Mutable({index.x + offset.x, index.y + offset.y});
    near.confirmed_caution = static_cast<std::uint16_t>(near.confirmed_caution + (confirmed ? 1 : -1));
  }
  for (const CellIndex& offset : grid_.FootprintOffsets()) {
    Cell& near = cells_.Mutable({index.x + offset.x, index.y + offset.y});
    near.confirmed_near_footprint = static_cast<std::uint16_t>(near.confirmed_near_footprint + (confirmed ? 1 : -1));
  }
}

std::size_t ObstacleLayer::Update(const Vec2& sensor_xy_m) {
  const CellIndex lo = grid_.IndexOf(sensor_xy_m - Vec2::Constant(trust_range_m_));
  const CellIndex hi = grid_.IndexOf(sensor_xy_m + Vec2::Constant(trust_range_m_));
  const double r2 = trust_range_m_ * trust_range_m_;
  std::size_t changed = 0;
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      const CellIndex c{x, y};
      if ((grid_.CenterOf(c) - sensor_xy_m).squaredNorm() > r2) continue;
      const bool obstacle = grid_.State(c) == CellState::kObstacle;
      const Cell* cell = cells_.Find(c);
      if ((cell != nullptr && cell->confirmed) == obstacle) continue;
      SetConfirmed(c, obstacle);
      ++changed;
    }
  }
  return changed;
}

bool ObstacleLayer::SegmentPassable(const Vec2& a_m, const Vec2& b_m, bool escape_from_start,
                                    bool avoid_caution) const {
  bool near_obstacle = false;  // some cell within the footprint's circumscribed radius of one
  const bool cells_pass = SegmentWalk(
      a_m, b_m, escape_from_start,
      [&](const CellIndex& c) {
        const Cell* cell = cells_.Find(c);
        near_obstacle = near_obstacle || (cell != nullptr && cell->confirmed_near_footprint > 0);
        return IsPassable(c) && !(avoid_caution && InCaution(c));
      },
      [&](const CellIndex& c) { return !IsConfirmedObstacle(c) && grid_.InRegion(c); });
  if (!cells_pass || !near_obstacle) return cells_pass;
  return SweptFootprintClear(grid_.options().footprint, a_m, b_m, grid_.resolution_m(), escape_from_start,
                             [&](const CellIndex& c) { return IsConfirmedObstacle(c); });
}

}  // namespace fpas::planner
