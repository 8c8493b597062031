#include "fpas/app/harness/grid_footprint_map.h"

#include <cmath>

#include "fpas/planner/footprint.h"

namespace fpas::app {

GridFootprintMap::GridFootprintMap(const planner::OccupancyMap& map, const vehicles::VehicleParams& vehicle, double padding_m)
    : map_(map),
      half_length_m_(0.5 * vehicle.body_length_m + padding_m),
      half_width_m_(0.5 * vehicle.body_width_m + padding_m),
      half_wheelbase_m_(0.5 * vehicle.wheelbase_m) {}

template <class F>
bool GridFootprintMap::ForEachObstacleCell(const Pose2& rear_axle, F&& f) const {
  const planner::TraversabilityGrid& grid = map_.Grid();
  const Vec2 centre = rear_axle.position_m + half_wheelbase_m_ * HeadingVector(rear_axle.yaw_rad);
  return planner::ForEachRectangleCell(centre, rear_axle.yaw_rad, half_length_m_, half_width_m_, grid.resolution_m(),
                                       [&](const planner::CellIndex& c) { return grid.State(c) != planner::CellState::kObstacle || f(c); });
}

std::uint64_t GridFootprintMap::CoveredBits(const planner::CellIndex& cell, const Pose2& rear_axle) const {
  const planner::SubCellHits& hits = map_.BodyHits();
  const std::uint64_t mask = hits.Mask(cell);
  if (mask == 0) return ~std::uint64_t{0};
  // A sub-cell's hit lies anywhere inside it: grow the box by half its diagonal.
  const double grow_m = 0.5 * std::sqrt(2.0) * hits.SubCellSideM();
  const Vec2 centre = rear_axle.position_m + half_wheelbase_m_ * HeadingVector(rear_axle.yaw_rad);
  const Vec2 along = HeadingVector(rear_axle.yaw_rad);
  std::uint64_t covered = 0;
  for (int bit = 0; bit < planner::SubCellHits::kSide * planner::SubCellHits::kSide; ++bit) {
    if ((mask >> bit & 1U) == 0) continue;
    const Vec2 d = hits.SubCellCentre(cell, bit) - centre;
    const double x = d.dot(along);
    const double y = along.x() * d.y() - along.y() * d.x();
    if (std::abs(x) <= half_length_m_ + grow_m && std::abs(y) <= half_width_m_ + grow_m) covered |= std::uint64_t{1} << bit;
  }
  return covered;
}

void GridFootprintMap::BeginCheck(const Pose2& rear_axle) {
  touched_now_.clear();
  ForEachObstacleCell(rear_axle, [&](const planner::CellIndex& c) {
    const std::uint64_t bits = CoveredBits(c, rear_axle);
    if (bits == 0) return true;
    for (Touched& t : touched_now_) {
      if (t.cell == c) {
        t.bits |= bits;
        return true;
      }
    }
    touched_now_.push_back({c, bits});
    return true;
  });
}

bool GridFootprintMap::Blocked(const Pose2& rear_axle) const {
  return !ForEachObstacleCell(rear_axle, [&](const planner::CellIndex& c) {
    std::uint64_t bits = CoveredBits(c, rear_axle);
    for (const Touched& t : touched_now_) {
      if (t.cell == c) bits &= ~t.bits;
    }
    return bits == 0;
  });
}

}  // namespace fpas::app
