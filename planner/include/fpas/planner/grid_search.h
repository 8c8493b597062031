#pragma once
// Shortest path over known traversable cells of the 2.5D grid (A*, 8-connected), inside a window
// around the two end points. FPAS uses it to drive to a goal whose surroundings are already known
// (docs/algorithm.md §6); a grid baseline can reuse it.

#include <cstddef>
#include <optional>

#include "fpas/common/fields.h"
#include "fpas/common/path.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner {

struct GridSearchOptions {
  /// The search stays inside the bounding box of the end points grown by this margin.
  double window_margin_m = 15.0;
  /// Gives up after this many expanded cells (bounds the cost when no path exists).
  std::size_t max_expansions = 60000;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"window_margin_m", "the search box around the end points grows by this (m)", 0.0}, window_margin_m);
    v(FieldInfo{"max_expansions", "expanded cells before giving up", 1, 1e12}, max_expansions);
  }
};

/// Cell-centre path from `from` to `to` (exact end points), or nothing when `to` is not
/// traversable or no path of known traversable cells joins them within the window. The start cell
/// may be inflated (the vehicle may stand close to a wall); every other cell must be traversable
/// and adjacent ground heights within the grid's max_step_m.
std::optional<Path2> ShortestKnownPath(const TraversabilityGrid& grid, const Vec2& from, const Vec2& to,
                                       const GridSearchOptions& options = {});

}  // namespace fpas::planner
