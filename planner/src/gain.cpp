#include "fpas/planner/gain.h"

#include <algorithm>
#include <cmath>

namespace fpas::planner {

// Rays from the centre of the node's cell, walked in half-cell steps, reduced to the sequence of
// distinct cells each crosses: the per-node loop is then table lookups only.
void GainEvaluator::Precompute(double resolution_m) {
  precomputed_for_resolution_m_ = resolution_m;
  half_ = static_cast<int>(std::ceil(options_.radius_m / resolution_m)) + 1;
  const int side = 2 * half_ + 1;
  const int steps = static_cast<int>(std::ceil(options_.radius_m / (0.5 * resolution_m)));
  ray_cells_.assign(static_cast<std::size_t>(options_.rays), {});
  for (int k = 0; k < options_.rays; ++k) {
    const double angle = 2.0 * kPi * k / options_.rays;
    const Vec2 step = Vec2(std::cos(angle), std::sin(angle)) * (options_.radius_m / steps);
    int previous = -1;
    for (int s = 1; s <= steps; ++s) {
      const Vec2 p = Vec2::Constant(0.5 * resolution_m) + step * s;  // from the cell centre
      const int dx = static_cast<int>(std::floor(p.x() / resolution_m));
      const int dy = static_cast<int>(std::floor(p.y() / resolution_m));
      const int index = (dy + half_) * side + (dx + half_);
      if (index != previous) ray_cells_[static_cast<std::size_t>(k)].push_back({index, dx, dy});
      previous = index;
    }
  }
  stamps_.assign(static_cast<std::size_t>(side * side), 0);
  states_.assign(static_cast<std::size_t>(side * side), CellState::kUnknown);
  stamp_ = 0;
}

int GainEvaluator::Gain(const TraversabilityGrid& grid, const Vec2& p_world) {
  if (precomputed_for_resolution_m_ != grid.resolution_m()) Precompute(grid.resolution_m());
  if (++stamp_ == 0) {
    std::fill(stamps_.begin(), stamps_.end(), 0U);
    stamp_ = 1;
  }
  const CellIndex center = grid.IndexOf(p_world);
  int count = 0;
  for (const std::vector<RayCell>& ray : ray_cells_) {
    for (const RayCell& cell : ray) {
      const auto i = static_cast<std::size_t>(cell.index);
      if (stamps_[i] != stamp_) {
        stamps_[i] = stamp_;
        states_[i] = grid.State({center.x + cell.dx, center.y + cell.dy});
        count += states_[i] == CellState::kUnknown ? 1 : 0;
      }
      if (states_[i] == CellState::kObstacle) break;  // occupied space blocks the view
    }
  }
  return count >= options_.min_gain_cells ? count : 0;
}

}  // namespace fpas::planner
