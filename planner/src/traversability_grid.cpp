#include "fpas/planner/traversability_grid.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "fpas/common/error.h"

namespace fpas::planner {

std::vector<CellIndex> DiscOffsets(double radius_m, double resolution_m) {
  const double reach_cells = radius_m / resolution_m + 0.5;
  const int r = static_cast<int>(std::floor(reach_cells));
  std::vector<CellIndex> offsets;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy <= reach_cells * reach_cells) offsets.push_back({dx, dy});
    }
  }
  return offsets;
}

TraversabilityGrid::TraversabilityGrid(double resolution_m, TraversabilityOptions options)
    : resolution_m_(resolution_m), inv_resolution_(1.0 / resolution_m), options_(options) {
  if (!(resolution_m > 0.0)) throw InputError("TraversabilityGrid: resolution_m must be > 0");
  inflation_offsets_ = DiscOffsets(options_.inflation_radius_m, resolution_m);
  footprint_offsets_ = DiscOffsets(options_.footprint.CircumscribedRadius(), resolution_m);
}

void TraversabilityGrid::SetCell(const CellIndex& index, CellState state, double ground_z_m,
                                 bool ground_observed) {
  GridCell& cell = cells_.Mutable(index);
  const CellState previous = cell.state;
  cell.state = state;
  cell.ground_z_m = static_cast<float>(ground_z_m);
  cell.ground_observed = ground_observed;
  const bool was_obstacle = previous == CellState::kObstacle;
  const bool is_obstacle = state == CellState::kObstacle;
  if (was_obstacle == is_obstacle) return;
  const int delta = is_obstacle ? 1 : -1;
  for (const CellIndex& offset : inflation_offsets_) {
    GridCell& near = cells_.Mutable({index.x + offset.x, index.y + offset.y});
    near.obstacles_near = static_cast<std::uint16_t>(near.obstacles_near + delta);
  }
  for (const CellIndex& offset : footprint_offsets_) {
    GridCell& near = cells_.Mutable({index.x + offset.x, index.y + offset.y});
    near.obstacles_near_footprint = static_cast<std::uint16_t>(near.obstacles_near_footprint + delta);
  }
}

bool TraversabilityGrid::FootprintClear(const Vec2& centre_m, double yaw_rad, const Footprint& footprint) const {
  return ForEachFootprintCell(footprint, centre_m, yaw_rad, resolution_m_,
                              [&](const CellIndex& c) { return State(c) != CellState::kObstacle; });
}

bool TraversabilityGrid::IsTraversable(const CellIndex& index) const {
  const GridCell& cell = Cell(index);
  return cell.state == CellState::kFree && cell.obstacles_near == 0 && InRegion(index);
}

bool TraversabilityGrid::SegmentTraversable(const Vec2& a_world, const Vec2& b_world, bool escape_from_start) const {
  const Vec2 delta = b_world - a_world;
  const double length_m = delta.norm();
  // Half-cell steps so no cell the segment crosses is skipped (corners aside, which the
  // inflation already covers).
  const int steps = std::max(1, static_cast<int>(std::ceil(length_m * inv_resolution_ * 2.0)));
  bool escaping = escape_from_start;
  bool near_obstacle = false;  // some cell within the footprint's circumscribed radius of one
  auto passable = [&](const CellIndex& index) {
    if (IsTraversable(index)) {
      escaping = false;
      near_obstacle = near_obstacle || Cell(index).obstacles_near_footprint > 0;
      return true;
    }
    return escaping && Cell(index).state != CellState::kObstacle;
  };
  CellIndex previous_index = IndexOf(a_world);
  if (!passable(previous_index)) return false;
  // Heights are compared between cells whose ground was observed only: an unobserved free cell
  // (rays passed over it) carries the reference height of the scan that classified it, i.e. the
  // vehicle's own ground height at that moment, possibly metres away: it says nothing about the
  // terrain there. Across unobserved cells the step limit still applies between the observed
  // cells on either side (conservative on long slopes seen sparsely, never blind to a ledge).
  const double slope = std::tan(DegToRad(options_.max_slope_deg));
  std::optional<double> first_z, last_z;
  auto check_height = [&](const CellIndex& index) {
    const GridCell& cell = Cell(index);
    if (!cell.ground_observed) return true;
    const double z = cell.ground_z_m;
    if (last_z && std::abs(z - *last_z) > options_.max_step_m) return false;
    if (!first_z) first_z = z;
    last_z = z;
    return true;
  };
  if (!check_height(previous_index)) return false;
  for (int i = 1; i <= steps; ++i) {
    const CellIndex index = IndexOf(a_world + delta * (static_cast<double>(i) / steps));
    if (index == previous_index) continue;
    if (!passable(index)) return false;
    if (!check_height(index)) return false;
    previous_index = index;
  }
  if (escaping) return false;  // never left the inflation: not a way out
  if (length_m > resolution_m_ && first_z) {
    if (std::abs(*last_z - *first_z) > slope * length_m) return false;
  }
  if (!near_obstacle) return true;
  return SweptFootprintClear(
      options_.footprint, a_world, b_world, resolution_m_, escape_from_start,
      [&](const CellIndex& c) { return State(c) == CellState::kObstacle; });
}

bool TraversabilityGrid::IsFrontierCell(const CellIndex& index) const {
  if (Cell(index).state != CellState::kFree || !InRegion(index)) return false;
  bool any_unknown = false;
  static constexpr int kDx[4] = {1, -1, 0, 0};
  static constexpr int kDy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const CellState s = Cell({index.x + kDx[k], index.y + kDy[k]}).state;
    if (s == CellState::kObstacle) return false;
    any_unknown = any_unknown || s == CellState::kUnknown;
  }
  return any_unknown;
}

std::size_t TraversabilityGrid::CountState(CellState state) const {
  std::size_t n = 0;
  cells_.ForEachCell([&](const CellIndex&, const GridCell& cell) { n += cell.state == state ? 1 : 0; });
  return n;
}

}  // namespace fpas::planner
