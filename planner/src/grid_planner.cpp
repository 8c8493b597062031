#include "fpas/planner/grid_planner.h"

#include <algorithm>
#include <cmath>

#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"
#include "fpas/planner/cost_to_go.h"
#include "fpas/planner/path_tools.h"

namespace fpas::planner {

GridPlanner::GridPlanner(const GridPlannerOptions& options)
    : CyclePlanner(options.shared, "grid", /*free_space_view=*/true, options.caution_radius_m), options_(options) {
  if (!(options.window_margin_m > 0.0) || !(options.start_escape_radius_m >= 0.0) || options.max_window_cells == 0) {
    throw InputError("GridPlannerOptions: need window_margin_m > 0, start_escape_radius_m >= 0, max_window_cells > 0");
  }
}

std::optional<Path2> GridPlanner::PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) {
  const TraversabilityGrid& grid = map_.Grid();
  const ObstacleLayer& layer = Layer();
  Stopwatch watch;
  const auto passable = [&](const CellIndex& c) { return layer.IsPassable(c); };
  const std::optional<Vec2> target = NearestAcceptedPoint(grid, goal_m, shared_options().goal_tolerance_m, passable);
  const std::optional<Vec2> start = NearestAcceptedPoint(grid, vehicle_m, options_.start_escape_radius_m, passable);
  if (!target || !start) return std::nullopt;
  const CellIndex start_cell = grid.IndexOf(*start);
  const CellIndex target_cell = grid.IndexOf(*target);

  // A new search for a new goal cell, or when the vehicle has left the window.
  if (new_goal || !search_.initialized() || !(search_.goal() == target_cell) || !search_.Contains(start_cell)) {
    const SearchWindow window =
        SearchWindowFor(grid, *start, *target, options_.window_margin_m, options_.max_window_cells);
    search_.Reset(layer, window.lo, window.width(), window.height(), target_cell, options_.caution_cost_factor);
    ++resets_;
  } else {
    // The layer changes only within its trust range (plus the inflation) of the scans, and the
    // vehicle moves at most a few cells between cycles.
    const double reach_m = layer.trust_range_m() + grid.options().inflation_radius_m + 2.0;
    search_.MoveStart(start_cell);
    search_.Sync(layer, grid.IndexOf(vehicle_m - Vec2::Constant(reach_m)),
                 grid.IndexOf(vehicle_m + Vec2::Constant(reach_m)));
  }
  const double cost_m = search_.Plan(start_cell);
  diagnostics_.phase_ms.graph = watch.ElapsedMilliseconds();
  if (!(cost_m < DStarLite::kInfinity)) return std::nullopt;
  const std::vector<CellIndex> path = search_.Path(start_cell);
  if (path.empty()) return std::nullopt;

  Path2 cells{vehicle_m};
  if ((*start - vehicle_m).norm() > 1e-9) cells.push_back(*start);
  for (std::size_t i = 1; i + 1 < path.size(); ++i) cells.push_back(grid.CenterOf(path[i]));
  cells.push_back(*target);
  return ShortcutPath(cells, options_.shortcut_lookahead_m, [&](const Vec2& a, const Vec2& b, bool first) {
    return layer.SegmentPassable(a, b, first, /*avoid_caution=*/true);
  });
}

bool GridPlanner::PathStillUsable(const Path2& path) const { return PathPassable(path); }

}  // namespace fpas::planner
