#pragma once
// The motion guard's view of the planner's map (vehicles::FootprintMap): the chassis box, grown by
// the guard's padding, against the obstacle cells of the planner's 2.5D grid, each as precise as
// its hits: where the map knows where inside an obstacle cell the LiDAR hit it (sub-cells of
// 3.75 cm, planner/sub_cell_hits.h) only those sub-cells block; a cell with none blocks whole.
// Unknown cells do not block: the planners drive into unknown space, and the LiDAR sees a wall
// long before the body reaches it. What the footprint covers when the check begins (a car that
// stands close to a wall) blocks only where a pose would take it deeper into the footprint: the
// car can always back away from what it touches, never push further into it or touch more.

#include <cstdint>
#include <vector>

#include "fpas/planner/occupancy_map.h"
#include "fpas/vehicles/motion_guard.h"
#include "fpas/vehicles/vehicle_params.h"

namespace fpas::app {

class GridFootprintMap final : public vehicles::FootprintMap {
 public:
  GridFootprintMap(const planner::OccupancyMap& map, const vehicles::VehicleParams& vehicle, double padding_m);

  void BeginCheck(const Pose2& rear_axle) override;
  bool Blocked(const Pose2& rear_axle) const override;

 private:
  /// A blocking point inside the footprint at BeginCheck, and how deep inside it was.
  struct Touched {
    planner::CellIndex cell;
    int bit;  // the sub-cell, or -1 for a whole cell (its centre stands for it)
    double depth_m;
  };
  /// f(bit, depth_m) for every blocking point of an obstacle cell inside the footprint at
  /// rear_axle: its hit sub-cells (bit), or the whole cell (-1) where it has none. depth_m: how far inside the box (grown by half a sub-cell's diagonal) the point
  /// lies, > 0. Stops when f returns false.
  template <class F>
  bool ForEachCoveredPoint(const planner::CellIndex& cell, const Pose2& rear_axle, F&& f) const;
  /// The depth of `point` inside the box at rear_axle (<= 0: outside), the box grown by grow_m.
  double Depth(const Vec2& point, const Pose2& rear_axle, double grow_m) const;
  /// f(cell) for every obstacle cell the footprint at rear_axle overlaps; stops when f is false.
  template <class F>
  bool ForEachObstacleCell(const Pose2& rear_axle, F&& f) const;

  const planner::OccupancyMap& map_;
  double half_length_m_;
  double half_width_m_;
  double half_wheelbase_m_;
  std::vector<Touched> touched_now_;
};

}  // namespace fpas::app
