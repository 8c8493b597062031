#pragma once
// The optimistic drive to the goal from every cell of the map (issue "FPAS reaches every reachable
// goal"): the 8-connected shortest distance over the free-space view of the map (ObstacleLayer:
// unknown space passable, confirmed obstacles inflated), computed backward from the goal by D* Lite
// in its exhaustive mode and repaired incrementally as the map grows. FPAS reads it wherever the
// paper reads dist(., g): Alg. 1's test, Eq. 2's GoalDist and Eq. 6's subgoal order. Through a maze
// it is the length of the corridors, not of the line through their walls; it is infinite for a cell
// the known map walls off from the goal.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/planner/d_star_lite.h"
#include "fpas/planner/obstacle_layer.h"

namespace fpas::planner {

/// The window a search over the grid runs in: the usable region when it is finite and at most
/// max_cells cells, else the box around a and b grown by margin_m on every side.
struct SearchWindow {
  CellIndex lo;
  CellIndex hi;
  bool whole_region = false;  ///< the usable region itself, not a box around the end points
  int width() const { return hi.x - lo.x + 1; }
  int height() const { return hi.y - lo.y + 1; }
};
SearchWindow SearchWindowFor(const TraversabilityGrid& grid, const Vec2& a_m, const Vec2& b_m, double margin_m,
                             std::size_t max_cells);

class CostToGoField {
 public:
  /// margin_m, max_cells: SearchWindowFor's. repair_budget: expansions per Update for a repair
  /// (a new search always runs to the end): a change near the goal re-prices everything behind it,
  /// so the work is spread over cycles and the costs still queued read as unknown meanwhile.
  /// caution_cost_factor: DStarLite's (the layer's caution zone costs that much more per metre).
  CostToGoField(double margin_m, std::size_t max_cells, std::size_t repair_budget, double caution_cost_factor = 0.0)
      : margin_m_(margin_m), max_cells_(max_cells), repair_budget_(repair_budget), caution_cost_factor_(caution_cost_factor) {}

  /// Brings the field up to date for this cycle: a new search when the goal's cell changed or the
  /// vehicle left the window, else a repair of the cells within reach_m of the vehicle (where the
  /// layer can have changed since the last call). The goal is served by the nearest passable cell
  /// within goal_tolerance_m; with none, the field is invalid until there is one.
  void Update(const ObstacleLayer& layer, const Vec2& vehicle_m, const Vec2& goal_m, double goal_tolerance_m,
              double reach_m);
  /// Skips this cycle's repair (the planner does not need the field while the goal is in plain
  /// view): the map around vehicle_m is re-read at the next Update.
  void Defer(const Vec2& vehicle_m);
  bool valid() const { return valid_; }
  /// No repair under way: every cost is exact for the map as last synced.
  bool settled() const { return settled_; }
  /// The window is the whole usable region: an infinite cost means walled off by the map, not
  /// cut off by the window's edge. Otherwise infinite costs read as unknown (At is nullopt), and
  /// a vehicle the window cuts off from the goal grows the window (twice the margin, up to
  /// max_cells).
  bool covers_region() const { return covers_region_; }

  /// The optimistic drive from p to the goal (m): the cost of p's cell or, when that is blocked
  /// (a frontier cell inside an inflation), of the cheapest passable cell within two cells of it
  /// plus the step there. Infinite when walled off; nullopt when the field is invalid, p lies
  /// outside its window, or p's cost is infinite while a repair is still under way (it may be a
  /// cell the repair has raised and not yet lowered again) or the window is not the region.
  std::optional<double> At(const Vec2& p_m) const;

  /// The known map walls p off from the goal: the field is settled, a passable cell lies within
  /// two cells of p, and its cost is infinite. (A p deep inside an inflation, a vehicle pressed
  /// against a wall, is not enclosed: At is infinite there too.)
  bool Encloses(const Vec2& p_m) const;

  /// The cells of a shortest optimistic drive from p to the goal (from the cheapest passable cell
  /// within two cells of p when p's own is blocked); empty when walled off or invalid.
  /// With go_on, the path is cut after the first cell past the entry cell for which it is false.
  std::vector<CellIndex> PathFrom(const Vec2& p_m) const;
  std::vector<CellIndex> PathFrom(const Vec2& p_m, const std::function<bool(const CellIndex&)>& go_on) const;

  /// Vertices the last Update expanded, and the searches begun since construction.
  std::size_t last_expansions() const { return search_.last_expansions(); }
  int resets() const { return resets_; }

 private:
  /// p's cell if passable, else the passable cell within two cells with the least cost + step.
  std::optional<CellIndex> EntryCell(const CellIndex& c) const;

  double margin_m_;
  std::size_t max_cells_;
  std::size_t repair_budget_;
  double caution_cost_factor_;
  bool settled_ = false;
  bool covers_region_ = false;
  double grown_margin_m_ = 0.0;  // the margin of the current window (margin_m_, or grown)
  std::optional<Vec2> deferred_lo_m_, deferred_hi_m_;  // vehicle positions whose repair was deferred
  const TraversabilityGrid* grid_ = nullptr;
  DStarLite search_;
  Vec2 goal_m_ = Vec2::Zero();  // the goal the search was begun for
  bool valid_ = false;
  int resets_ = 0;
};

}  // namespace fpas::planner
