#include "fpas/planner/cost_to_go.h"

#include <cmath>

#include "fpas/planner/path_tools.h"

namespace fpas::planner {

SearchWindow SearchWindowFor(const TraversabilityGrid& grid, const Vec2& a_m, const Vec2& b_m, double margin_m,
                             std::size_t max_cells) {
  const TraversabilityOptions& t = grid.options();
  const Vec2 region_size = t.region_max_m - t.region_min_m;
  const double cells = (region_size.x() / grid.resolution_m()) * (region_size.y() / grid.resolution_m());
  if (region_size.allFinite() && cells <= static_cast<double>(max_cells)) {
    return {grid.IndexOf(t.region_min_m), grid.IndexOf(t.region_max_m), true};
  }
  return {grid.IndexOf(a_m.cwiseMin(b_m) - Vec2::Constant(margin_m)),
          grid.IndexOf(a_m.cwiseMax(b_m) + Vec2::Constant(margin_m)), false};
}

void CostToGoField::Update(const ObstacleLayer& layer, const Vec2& vehicle_m, const Vec2& goal_m,
                           double goal_tolerance_m, double reach_m) {
  const TraversabilityGrid& grid = layer.grid();
  grid_ = &grid;
  const CellIndex vehicle_cell = grid.IndexOf(vehicle_m);
  // The cell serving the goal is kept while it stays passable and within the tolerance: the
  // nearest passable cell moves as the goal's surroundings are mapped, and each move would cost a
  // whole new search.
  const bool same_goal = (goal_m - goal_m_).norm() < 1e-9;
  // Cut off from the goal by the window's edge: a larger window, once (per size) it is settled.
  bool grow = valid_ && same_goal && settled_ && !covers_region_ && search_.Contains(vehicle_cell);
  if (grow) {
    const std::optional<CellIndex> entry = EntryCell(vehicle_cell);
    grow = entry && !std::isfinite(search_.CostToGoal(*entry));
  }
  if (grow) {
    const double cells = ((vehicle_m - grid.CenterOf(search_.goal())).cwiseAbs() + Vec2::Constant(4.0 * grown_margin_m_))
                             .prod() /
                         (grid.resolution_m() * grid.resolution_m());
    grow = cells <= static_cast<double>(max_cells_);  // else the window is as large as it gets
  }
  const bool keep = !grow && valid_ && search_.initialized() && same_goal &&
                    search_.Contains(vehicle_cell) && layer.IsPassable(search_.goal()) &&
                    (grid.CenterOf(search_.goal()) - goal_m).norm() <= goal_tolerance_m + grid.resolution_m();
  if (!keep) {
    const auto passable = [&](const CellIndex& c) { return layer.IsPassable(c); };
    const std::optional<Vec2> target = NearestAcceptedPoint(grid, goal_m, goal_tolerance_m, passable);
    if (!target) {
      valid_ = false;
      return;
    }
    goal_m_ = goal_m;
    grown_margin_m_ = grow ? 2.0 * grown_margin_m_ : margin_m_;
    const SearchWindow window = SearchWindowFor(grid, vehicle_m, *target, grown_margin_m_, max_cells_);
    covers_region_ = window.whole_region;
    search_.Reset(layer, window.lo, window.width(), window.height(), grid.IndexOf(*target), caution_cost_factor_);
    ++resets_;
    search_.PlanAll();
  } else {
    Vec2 lo = vehicle_m, hi = vehicle_m;
    if (deferred_lo_m_) {
      lo = lo.cwiseMin(*deferred_lo_m_);
      hi = hi.cwiseMax(*deferred_hi_m_);
    }
    search_.Sync(layer, grid.IndexOf(lo - Vec2::Constant(reach_m)), grid.IndexOf(hi + Vec2::Constant(reach_m)));
    search_.PlanAll(repair_budget_);
  }
  deferred_lo_m_.reset();
  deferred_hi_m_.reset();
  settled_ = search_.Settled();
  valid_ = true;
}

void CostToGoField::Defer(const Vec2& vehicle_m) {
  deferred_lo_m_ = deferred_lo_m_ ? deferred_lo_m_->cwiseMin(vehicle_m) : vehicle_m;
  deferred_hi_m_ = deferred_hi_m_ ? deferred_hi_m_->cwiseMax(vehicle_m) : vehicle_m;
}

std::optional<CellIndex> CostToGoField::EntryCell(const CellIndex& c) const {
  if (search_.Passable(c)) return c;
  std::optional<CellIndex> best;
  double best_cost = DStarLite::kInfinity;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const CellIndex n{c.x + dx, c.y + dy};
      if (!search_.Passable(n)) continue;
      const double cost = search_.CostToGoal(n) + grid_->resolution_m() * std::hypot(dx, dy);
      // The cheapest; where every one is walled off, still one of them (the point is not inside
      // the inflation with nowhere to go: it is walled off with them).
      if (!best || cost < best_cost) {
        best = n;
        best_cost = cost;
      }
    }
  }
  return best;
}

std::optional<double> CostToGoField::At(const Vec2& p_m) const {
  if (!valid_ || grid_ == nullptr) return std::nullopt;
  const CellIndex c = grid_->IndexOf(p_m);
  if (!search_.Contains(c)) return std::nullopt;
  const std::optional<CellIndex> entry = EntryCell(c);
  const double cost = entry ? search_.CostToGoal(*entry) + grid_->resolution_m() * std::hypot(entry->x - c.x, entry->y - c.y)
                            : DStarLite::kInfinity;
  if (!std::isfinite(cost) && !(settled_ && covers_region_)) return std::nullopt;
  return cost;
}

bool CostToGoField::Encloses(const Vec2& p_m) const {
  if (!valid_ || !settled_ || !covers_region_ || grid_ == nullptr) return false;
  const CellIndex c = grid_->IndexOf(p_m);
  if (!search_.Contains(c)) return false;
  const std::optional<CellIndex> entry = EntryCell(c);
  return entry && !std::isfinite(search_.CostToGoal(*entry));
}

std::vector<CellIndex> CostToGoField::PathFrom(const Vec2& p_m) const {
  return PathFrom(p_m, [](const CellIndex&) { return true; });
}

std::vector<CellIndex> CostToGoField::PathFrom(const Vec2& p_m, const std::function<bool(const CellIndex&)>& go_on) const {
  if (!valid_ || grid_ == nullptr) return {};
  const std::optional<CellIndex> entry = EntryCell(grid_->IndexOf(p_m));
  if (!entry) return {};
  return search_.Path(*entry, go_on);
}

}  // namespace fpas::planner
