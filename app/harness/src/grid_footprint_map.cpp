#include "fpas/app/harness/grid_footprint_map.h"

#include <algorithm>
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

double GridFootprintMap::Depth(const Vec2& point, const Pose2& rear_axle, double grow_m) const {
  const Vec2 along = HeadingVector(rear_axle.yaw_rad);
  const Vec2 d = point - (rear_axle.position_m + half_wheelbase_m_ * along);
  const double x = d.dot(along);
  const double y = along.x() * d.y() - along.y() * d.x();
  return std::min(half_length_m_ + grow_m - std::abs(x), half_width_m_ + grow_m - std::abs(y));
}

template <class F>
bool GridFootprintMap::ForEachCoveredPoint(const planner::CellIndex& cell, const Pose2& rear_axle, F&& f) const {
  const planner::SubCellHits& hits = map_.BodyHits();
  const std::uint64_t mask = hits.Mask(cell);
  const double resolution_m = map_.Grid().resolution_m();
  if (mask == 0) {
    // The whole cell: its centre, the box grown by half the cell's diagonal (the rectangle walk
    // found the cell overlapping; the depth only ranks poses against each other).
    const Vec2 centre = map_.Grid().CenterOf(cell);
    return f(-1, std::max(1e-6, Depth(centre, rear_axle, 0.5 * std::sqrt(2.0) * resolution_m)));
  }
  // A sub-cell's hit lies anywhere inside it: grow the box by half its diagonal.
  const double grow_m = 0.5 * std::sqrt(2.0) * hits.SubCellSideM();
  for (int bit = 0; bit < planner::SubCellHits::kSide * planner::SubCellHits::kSide; ++bit) {
    if ((mask >> bit & 1U) == 0) continue;
    const double depth_m = Depth(hits.SubCellCentre(cell, bit), rear_axle, grow_m);
    if (depth_m > 0.0 && !f(bit, depth_m)) return false;
  }
  return true;
}

void GridFootprintMap::BeginCheck(const Pose2& rear_axle) {
  touched_now_.clear();
  ForEachObstacleCell(rear_axle, [&](const planner::CellIndex& c) {
    return ForEachCoveredPoint(c, rear_axle, [&](int bit, double depth_m) {
      touched_now_.push_back({c, bit, depth_m});
      return true;
    });
  });
}

bool GridFootprintMap::Blocked(const Pose2& rear_axle) const {
  constexpr double kDeeper_m = 1e-3;  // deeper than at BeginCheck by more than this blocks
  return !ForEachObstacleCell(rear_axle, [&](const planner::CellIndex& c) {
    return ForEachCoveredPoint(c, rear_axle, [&](int bit, double depth_m) {
      for (const Touched& t : touched_now_) {
        if (t.cell == c && t.bit == bit) return depth_m <= t.depth_m + kDeeper_m;
      }
      return false;  // a point the footprint did not cover at the start
    });
  });
}

}  // namespace fpas::app
