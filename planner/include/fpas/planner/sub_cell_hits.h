#pragma once
// Where inside each 2.5D cell the LiDAR hit something at body height, on an 8 x 8 lattice (3.75 cm
// at 0.3 m cells). A cell is an obstacle as a whole, but the surface that made it one lies
// somewhere inside it: a wall face can stand anywhere within the cell, so a check against whole
// cells narrows a 1.2 m doorway by up to two cells. The motion guard (app/harness) checks the
// body against these sub-cells of obstacle cells instead, as precise as the hits themselves.
// Static world: bits are only ever set (as the low-obstacle record keeps what it saw).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fpas/common/geometry.h"
#include "fpas/planner/tiled_grid.h"

namespace fpas::planner {

class SubCellHits {
 public:
  static constexpr int kSide = 8;  ///< sub-cells per cell side (64 bits per cell)

  explicit SubCellHits(double resolution_m) : resolution_m_(resolution_m) {}

  /// Records a hit at p_world in cell (the caller bins it, as OctoMap does; a point a rounding
  /// error outside the cell is clamped to its edge sub-cell).
  void Add(const CellIndex& cell, const Vec2& p_world) { masks_.Mutable(cell) |= std::uint64_t{1} << Bit(cell, p_world); }

  /// Bit (iy * kSide + ix) is set where a hit was recorded; 0 for a cell with none.
  std::uint64_t Mask(const CellIndex& cell) const {
    const std::uint64_t* mask = masks_.Find(cell);
    return mask == nullptr ? 0 : *mask;
  }

  /// The centre of sub-cell `bit` of cell.
  Vec2 SubCellCentre(const CellIndex& cell, int bit) const {
    const double side_m = SubCellSideM();
    return {cell.x * resolution_m_ + ((bit % kSide) + 0.5) * side_m, cell.y * resolution_m_ + ((bit / kSide) + 0.5) * side_m};
  }
  double SubCellSideM() const { return resolution_m_ / kSide; }

 private:
  int Bit(const CellIndex& cell, const Vec2& p) const {
    const auto sub = [&](double v, std::int32_t index) {
      return std::clamp(static_cast<int>(std::floor((v / resolution_m_ - index) * kSide)), 0, kSide - 1);
    };
    return sub(p.y(), cell.y) * kSide + sub(p.x(), cell.x);
  }

  double resolution_m_;
  TiledGrid<std::uint64_t> masks_;
};

}  // namespace fpas::planner
