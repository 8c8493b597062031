#pragma once
// The motion guard's view of the planner's map (vehicles::FootprintMap): the chassis box, grown by
// the guard's padding, against the obstacle cells of the planner's 2.5D grid, each as precise as
// its hits: where the map knows where inside an obstacle cell the LiDAR hit it (sub-cells of
// 3.75 cm, planner/sub_cell_hits.h) only those sub-cells block; a cell with none blocks whole.
// Unknown cells do not block: the planners drive into unknown space, and the LiDAR sees a wall
// long before the body reaches it.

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
  struct Touched {
    planner::CellIndex cell;
    std::uint64_t bits;  // the sub-cells the footprint covers at BeginCheck (all: a whole-cell obstacle)
  };
  /// The obstacle sub-cells of cell the footprint at rear_axle covers (all bits for a cell
  /// without sub-cell hits).
  std::uint64_t CoveredBits(const planner::CellIndex& cell, const Pose2& rear_axle) const;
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
