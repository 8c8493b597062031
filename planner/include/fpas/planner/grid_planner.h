#pragma once
// grid: what users pick instead (docs/baselines.md): the shortest 8-connected path on the 2.5D grid
// under the free-space assumption (unknown = traversable; observed obstacles inflated by the
// vehicle radius, the map's inflation_radius_m), kept up to date by D* Lite as the map grows
// (d_star_lite.h), then shortcut through attemptable straight lines. Like Nav2's SmacPlanner2D
// with allow_unknown, or a D* Lite rover planner.

#include <optional>

#include "fpas/planner/cycle_planner.h"
#include "fpas/planner/d_star_lite.h"

namespace fpas::planner {

struct GridPlannerOptions {
  SharedPlannerOptions shared;
  /// The search window is the usable region (the world's bounds) when that is finite and at most
  /// max_window_cells; otherwise the box around vehicle and goal grown by this margin.
  double window_margin_m = 40.0;
  std::size_t max_window_cells = 4'000'000;
  /// A vehicle standing inside an inflation starts the search from the nearest attemptable cell
  /// within this radius.
  double start_escape_radius_m = 1.0;
  /// Cells within this distance of a confirmed obstacle cost more (Nav2's inflation cost): the
  /// path keeps away from obstacles where there is room, and squeezes by where there is not.
  /// 0.8 m: twice the map's 0.4 m inflation radius.
  double caution_radius_m = 0.8;
  /// Extra cost of a move between two caution cells, as a fraction of its length.
  double caution_cost_factor = 1.0;
  /// Grid paths are shortcut through passable straight lines (outside the caution zone) up to this
  /// far ahead, so the follower does not zig-zag along cell diagonals (Nav2 smooths its paths too).
  double shortcut_lookahead_m = 10.0;

  template <class V>
  void VisitFields(V& v) {
    v.Section("shared", shared);
    VisitOwnFields(v);
  }
  template <class V>
  void VisitOwnFields(V& v) {
    v(FieldInfo{"window_margin_m", "the search box around vehicle and goal grows by this (m)", 1e-3}, window_margin_m);
    v(FieldInfo{"max_window_cells", "the world's bounds are the window when at most this many cells", 1, 1e12},
      max_window_cells);
    v(FieldInfo{"start_escape_radius_m", "a vehicle inside an inflation starts from a cell within this (m)", 0.0},
      start_escape_radius_m);
    v(FieldInfo{"caution_radius_m", "cells within this of a confirmed obstacle cost more (m; 0 = none)", 0.0},
      caution_radius_m);
    v(FieldInfo{"caution_cost_factor", "extra cost of a move between caution cells, per metre", 0.0}, caution_cost_factor);
    v(FieldInfo{"shortcut_lookahead_m", "grid paths are shortcut up to this far ahead (m)", 0.0}, shortcut_lookahead_m);
  }
};

class GridPlanner final : public CyclePlanner {
 public:
  explicit GridPlanner(const GridPlannerOptions& options = {});

  const GridPlannerOptions& options() const { return options_; }
  const DStarLite& Search() const { return search_; }
  /// Searches (resets) since construction: 1 per goal unless the vehicle leaves the window.
  int SearchResets() const { return resets_; }

 protected:
  std::optional<Path2> PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) override;
  bool PathStillUsable(const Path2& path) const override;

 private:
  GridPlannerOptions options_;
  DStarLite search_;
  int resets_ = 0;
};

}  // namespace fpas::planner
