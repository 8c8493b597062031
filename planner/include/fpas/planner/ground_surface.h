#pragma once
// The ground surface at finer than voxel height: per 2.5D cell, the lowest LiDAR hit and the
// highest hit close above it. The voxel columns quantise height to one voxel (0.3 m), so a root
// or kerb 0.13-0.19 m high reads as ground or as a one-voxel step (within max_step_m), while the
// rover's body clears only 0.12 m (issue 11: every aede-forest contact was an oak root). The map
// asks how far a cell's highest low hit stands above the local ground, a plane fitted through the
// lowest hits of the cell and its eight neighbours: a planar slope stands 0 above its own plane, a
// root on flat ground its full height.

#include <cstdint>
#include <optional>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/planner/tiled_grid.h"

namespace fpas::planner {

class GroundSurface {
 public:
  /// Hits more than this above a cell's lowest hit are not the ground's (trunks, walls, canopy:
  /// the voxel columns classify those); it bounds the protrusion the record can see.
  static constexpr double kLowBand_m = 0.4;
  /// Changes smaller than this do not ask for the cell to be classified again.
  static constexpr double kChangeTolerance_m = 0.01;

  explicit GroundSurface(double resolution_m) : resolution_m_(resolution_m) {}

  /// Records one hit. Appends to changed the cells whose verdict may have changed: the hit's cell
  /// when its highest low hit moved by more than kChangeTolerance_m since the cell was last
  /// appended, and its eight neighbours too when its lowest hit did (they fit their plane through
  /// it); a first hit appends all nine. Duplicates are left for the caller to remove.
  /// The cell is the caller's: the map bins hits exactly as OctoMap does (float coordinates), so
  /// that a hit on a wall face on a cell boundary lands in the wall's column, not beside it.
  void AddHit(const CellIndex& cell, const Vec3& p_world, std::vector<CellIndex>& changed);

  /// How far the cell's highest low hit stands above the ground: the plane through the lowest hits
  /// of the cell and its neighbours, refitted without those standing above it (cells where a trunk
  /// or root hid the ground), or the lowest of those hits where they do not span an area. Nothing
  /// for a cell with no hit.
  std::optional<double> ProtrusionM(const CellIndex& cell) const;
  /// The heights of the cell's lowest hit and of its highest low hit, or nothing for a cell with
  /// no hit.
  std::optional<double> LowHitZ(const CellIndex& cell) const;
  std::optional<double> HighHitZ(const CellIndex& cell) const;

 private:
  struct Record {
    float low_x = 0, low_y = 0, low_z = 0;     // the lowest hit
    float high_x = 0, high_y = 0, high_z = 0;  // the highest hit within kLowBand_m of it
    bool seen = false;
    float derived_low_z = 0, derived_high_z = 0;  // as the map last re-derived the cell
  };
  double resolution_m_;
  TiledGrid<Record> records_;
};

}  // namespace fpas::planner
