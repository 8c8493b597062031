#include "fpas/planner/gain.h"

#include <cmath>

namespace fpas::planner {

int GainEvaluator::Gain(const TraversabilityGrid& grid, const Vec2& p_world) {
  const double res = grid.resolution_m();
  const int half = static_cast<int>(std::ceil(options_.radius_m / res)) + 1;
  const int side = 2 * half + 1;
  if (stamps_.size() != static_cast<std::size_t>(side * side)) {
    stamps_.assign(static_cast<std::size_t>(side * side), 0);
    stamp_ = 0;
  }
  if (++stamp_ == 0) {
    std::fill(stamps_.begin(), stamps_.end(), 0U);
    stamp_ = 1;
  }
  const CellIndex center = grid.IndexOf(p_world);
  const int steps = static_cast<int>(std::ceil(options_.radius_m / (0.5 * res)));
  int count = 0;
  for (int k = 0; k < options_.rays; ++k) {
    const double angle = 2.0 * kPi * k / options_.rays;
    const Vec2 step = Vec2(std::cos(angle), std::sin(angle)) * (options_.radius_m / steps);
    for (int s = 1; s <= steps; ++s) {
      const CellIndex c = grid.IndexOf(p_world + step * s);
      const CellState state = grid.State(c);
      if (state == CellState::kObstacle) break;  // occupied space blocks the view
      const int lx = c.x - center.x + half;
      const int ly = c.y - center.y + half;
      std::uint32_t& seen = stamps_[static_cast<std::size_t>(ly * side + lx)];
      if (seen == stamp_) continue;
      seen = stamp_;
      count += state == CellState::kUnknown ? 1 : 0;
    }
  }
  return count >= options_.min_gain_cells ? count : 0;
}

}  // namespace fpas::planner
