#include "fpas/planner/grid_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace fpas::planner {

std::optional<Path2> ShortestKnownPath(const TraversabilityGrid& grid, const Vec2& from, const Vec2& to,
                                       const GridSearchOptions& options) {
  const CellIndex start = grid.IndexOf(from);
  const CellIndex goal = grid.IndexOf(to);
  if (!grid.IsTraversable(goal)) return std::nullopt;
  if (start == goal) return Path2{from, to};

  // Dense arrays over the window.
  const Vec2 lo_m = from.cwiseMin(to) - Vec2::Constant(options.window_margin_m);
  const Vec2 hi_m = from.cwiseMax(to) + Vec2::Constant(options.window_margin_m);
  const CellIndex lo = grid.IndexOf(lo_m), hi = grid.IndexOf(hi_m);
  const int width = hi.x - lo.x + 1, height = hi.y - lo.y + 1;
  auto local = [&](const CellIndex& c) { return static_cast<std::size_t>(c.y - lo.y) * width + (c.x - lo.x); };
  auto inside = [&](const CellIndex& c) { return c.x >= lo.x && c.x <= hi.x && c.y >= lo.y && c.y <= hi.y; };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(static_cast<std::size_t>(width) * height, kInf);
  std::vector<std::int32_t> parent(cost.size(), -1);
  std::vector<std::uint8_t> closed(cost.size(), 0);
  // A start inside the inflation (the vehicle drifted close to an obstacle) may leave it through
  // non-obstacle cells; once on a traversable cell the search stays on traversable cells.
  std::vector<std::uint8_t> escaping(cost.size(), 0);

  const double r = grid.resolution_m();
  auto heuristic = [&](const CellIndex& c) {  // octile distance: admissible on 8-connected moves
    const double dx = std::abs(c.x - goal.x), dy = std::abs(c.y - goal.y);
    return r * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  struct Entry {
    double f;
    std::uint64_t order;  // FIFO among equal f: deterministic
    std::int32_t cell;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && order > o.order); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::uint64_t order = 0;
  cost[local(start)] = 0.0;
  escaping[local(start)] = grid.IsTraversable(start) ? 0 : 1;
  open.push({heuristic(start), order++, static_cast<std::int32_t>(local(start))});

  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  std::size_t expansions = 0;
  bool found = false;
  while (!open.empty() && expansions < options.max_expansions) {
    const Entry top = open.top();
    open.pop();
    const std::size_t i = static_cast<std::size_t>(top.cell);
    if (closed[i]) continue;
    closed[i] = 1;
    ++expansions;
    const CellIndex c{lo.x + static_cast<std::int32_t>(i % width), lo.y + static_cast<std::int32_t>(i / width)};
    if (c == goal) {
      found = true;
      break;
    }
    const double z = grid.Cell(c).ground_z_m;
    const bool escape = escaping[i] != 0;
    auto passable = [&](const CellIndex& n) {
      return grid.IsTraversable(n) || (escape && grid.Cell(n).state != CellState::kObstacle);
    };
    for (int k = 0; k < 8; ++k) {
      const CellIndex n{c.x + kDx[k], c.y + kDy[k]};
      if (!inside(n) || closed[local(n)] || !passable(n)) continue;
      // Heights compare only where both grounds were observed (see SegmentTraversable).
      if (grid.Cell(c).ground_observed && grid.Cell(n).ground_observed &&
          std::abs(grid.Cell(n).ground_z_m - z) > grid.options().max_step_m) {
        continue;
      }
      // A diagonal move must not cut the corner of a non-traversable cell.
      if (k >= 4 && (!passable({c.x + kDx[k], c.y}) || !passable({c.x, c.y + kDy[k]}))) continue;
      const double g = cost[i] + (k < 4 ? r : r * std::sqrt(2.0));
      const std::size_t j = local(n);
      if (g < cost[j]) {
        cost[j] = g;
        parent[j] = static_cast<std::int32_t>(i);
        escaping[j] = escape && !grid.IsTraversable(n) ? 1 : 0;
        open.push({g + heuristic(n), order++, static_cast<std::int32_t>(j)});
      }
    }
  }
  if (!found) return std::nullopt;

  Path2 reversed{to};
  for (std::int32_t i = parent[local(goal)]; i >= 0 && static_cast<std::size_t>(i) != local(start); i = parent[static_cast<std::size_t>(i)]) {
    reversed.push_back(grid.CenterOf({lo.x + i % width, lo.y + i / width}));
  }
  reversed.push_back(from);
  return Path2(reversed.rbegin(), reversed.rend());
}

}  // namespace fpas::planner
