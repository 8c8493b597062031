#include "fpas/common/occupancy_grid2.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace fpas {

std::optional<std::pair<int, int>> OccupancyGrid2::CellOf(const Vec2& p_world) const {
  const Vec2 g = (p_world - origin_m) / cell_size_m;
  const int col = static_cast<int>(std::floor(g.x()));
  const int row = static_cast<int>(std::floor(g.y()));
  if (!InGrid(col, row)) return std::nullopt;
  return std::make_pair(col, row);
}

bool OccupancyGrid2::BlockedAt(const Vec2& p_world) const {
  const auto cell = CellOf(p_world);
  return !cell || Occupied(cell->first, cell->second);
}

std::size_t OccupancyGrid2::OccupiedCount() const {
  return static_cast<std::size_t>(std::count(occupied.begin(), occupied.end(), std::uint8_t{1}));
}

bool LineOfSight(const OccupancyGrid2& grid, const Vec2& a, const Vec2& b) {
  const Vec2 ga = (a - grid.origin_m) / grid.cell_size_m, gb = (b - grid.origin_m) / grid.cell_size_m;
  int col = static_cast<int>(std::floor(ga.x())), row = static_cast<int>(std::floor(ga.y()));
  const int end_col = static_cast<int>(std::floor(gb.x())), end_row = static_cast<int>(std::floor(gb.y()));
  const Vec2 d = gb - ga;
  const int step_c = d.x() > 0 ? 1 : -1, step_r = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dt_c = d.x() != 0 ? std::abs(1.0 / d.x()) : inf, dt_r = d.y() != 0 ? std::abs(1.0 / d.y()) : inf;
  double t_c = d.x() != 0 ? (d.x() > 0 ? (col + 1 - ga.x()) : (ga.x() - col)) * dt_c : inf;
  double t_r = d.y() != 0 ? (d.y() > 0 ? (row + 1 - ga.y()) : (ga.y() - row)) * dt_r : inf;
  auto blocked = [&](int c, int r) { return !grid.InGrid(c, r) || grid.Occupied(c, r); };
  if (blocked(col, row)) return false;
  const int max_steps = std::abs(end_col - col) + std::abs(end_row - row) + 2;
  for (int step = 0; step < max_steps && (col != end_col || row != end_row); ++step) {
    if (std::abs(t_c - t_r) < 1e-12) {
      if (blocked(col + step_c, row) || blocked(col, row + step_r)) return false;
      col += step_c, row += step_r, t_c += dt_c, t_r += dt_r;
    } else if (t_c < t_r) {
      col += step_c, t_c += dt_c;
    } else {
      row += step_r, t_r += dt_r;
    }
    if (blocked(col, row)) return false;
  }
  return true;
}

OccupancyGrid2 Inflate(const OccupancyGrid2& grid, double radius_m) {
  OccupancyGrid2 out = grid;
  const int reach = static_cast<int>(std::floor(radius_m / grid.cell_size_m));
  std::vector<std::pair<int, int>> disc;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (std::hypot(dc, dr) * grid.cell_size_m <= radius_m + 1e-9) disc.emplace_back(dc, dr);
    }
  }
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      if (!grid.Occupied(col, row)) continue;
      // Only cells on the obstacle boundary can grow it.
      const bool boundary =
          (col > 0 && !grid.Occupied(col - 1, row)) || (col + 1 < grid.cols && !grid.Occupied(col + 1, row)) ||
          (row > 0 && !grid.Occupied(col, row - 1)) || (row + 1 < grid.rows && !grid.Occupied(col, row + 1));
      if (!boundary) continue;
      for (const auto& [dc, dr] : disc) {
        if (out.InGrid(col + dc, row + dr)) out.occupied[out.Index(col + dc, row + dr)] = 1;
      }
    }
  }
  return out;
}

ShortestPathResult ShortestPath(const OccupancyGrid2& grid, const Vec2& from, const Vec2& to) {
  ShortestPathResult result;
  const auto s_cell = grid.CellOf(from), t_cell = grid.CellOf(to);
  if (!s_cell || !t_cell || grid.Occupied(s_cell->first, s_cell->second) ||
      grid.Occupied(t_cell->first, t_cell->second)) {
    return result;
  }
  const auto s = static_cast<std::int64_t>(grid.Index(s_cell->first, s_cell->second));
  const auto t = static_cast<std::int64_t>(grid.Index(t_cell->first, t_cell->second));
  auto pos = [&](std::int64_t i) -> Vec2 {
    if (i == s) return from;
    if (i == t) return to;
    return grid.CellCenter(static_cast<int>(i % grid.cols), static_cast<int>(i / grid.cols));
  };
  if (s == t || LineOfSight(grid, from, to)) {
    result.reachable = true;
    result.path = {from, to};
    result.length_m = (to - from).norm();
    return result;
  }
  // Lazy Theta*: a neighbour inherits the expanded node's parent without a line-of-sight test;
  // the test runs once, when the neighbour is expanded, and falls back to its best closed neighbour.
  const std::size_t n = grid.occupied.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n, inf);
  std::vector<std::int64_t> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  using Entry = std::pair<double, std::int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[s] = 0.0;
  parent[s] = s;
  open.emplace((to - from).norm(), s);
  static constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  auto free_cell = [&](int c, int r) { return grid.InGrid(c, r) && !grid.Occupied(c, r); };
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (closed[i]) continue;
    const int col = static_cast<int>(i % grid.cols), row = static_cast<int>(i / grid.cols);
    const Vec2 p_i = pos(i);
    if (parent[i] != i && !LineOfSight(grid, pos(parent[i]), p_i)) {
      g[i] = inf;
      for (int k = 0; k < 8; ++k) {
        const int nc = col + kDc[k], nr = row + kDr[k];
        if (!grid.InGrid(nc, nr)) continue;
        const auto j = static_cast<std::int64_t>(grid.Index(nc, nr));
        if (!closed[j]) continue;
        const double cand = g[j] + (pos(j) - p_i).norm();
        if (cand < g[i]) g[i] = cand, parent[i] = j;
      }
    }
    closed[i] = 1;
    if (i == t) break;
    const std::int64_t p = parent[i];
    const Vec2 p_parent = pos(p);
    for (int k = 0; k < 8; ++k) {
      const int nc = col + kDc[k], nr = row + kDr[k];
      if (!free_cell(nc, nr)) continue;
      // A diagonal step needs both orthogonal cells free (no corner cutting).
      if (k >= 4 && (!free_cell(col + kDc[k], row) || !free_cell(col, row + kDr[k]))) continue;
      const auto j = static_cast<std::int64_t>(grid.Index(nc, nr));
      if (closed[j]) continue;
      const Vec2 p_j = pos(j);
      const double cand = g[p] + (p_j - p_parent).norm();
      if (cand < g[j]) {
        g[j] = cand;
        parent[j] = p;
        open.emplace(cand + (to - p_j).norm(), j);
      }
    }
  }
  if (!closed[t]) return result;
  result.reachable = true;
  result.length_m = g[t];
  for (std::int64_t i = t;; i = parent[i]) {
    result.path.push_back(pos(i));
    if (i == s) break;
  }
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

std::vector<std::uint8_t> ReachableCells(const OccupancyGrid2& grid, const Vec2& from) {
  std::vector<std::uint8_t> reachable(grid.occupied.size(), 0);
  const auto start = grid.CellOf(from);
  if (!start || grid.Occupied(start->first, start->second)) return reachable;
  std::vector<std::pair<int, int>> stack = {*start};
  reachable[grid.Index(start->first, start->second)] = 1;
  while (!stack.empty()) {
    const auto [col, row] = stack.back();
    stack.pop_back();
    for (const auto& [dc, dr] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int nc = col + dc, nr = row + dr;
      if (!grid.InGrid(nc, nr) || grid.Occupied(nc, nr) || reachable[grid.Index(nc, nr)]) continue;
      reachable[grid.Index(nc, nr)] = 1;
      stack.emplace_back(nc, nr);
    }
  }
  return reachable;
}

std::optional<Vec2> NearestFreeCell(const OccupancyGrid2& grid, const Vec2& p_world, double radius_m) {
  const auto cell = grid.CellOf(p_world);
  if (cell && !grid.Occupied(cell->first, cell->second)) return p_world;
  const Vec2 g = (p_world - grid.origin_m) / grid.cell_size_m;
  const int reach = static_cast<int>(std::ceil(radius_m / grid.cell_size_m)) + 1;
  std::optional<Vec2> best;
  double best_d = radius_m + 1e-12;
  for (int row = static_cast<int>(std::floor(g.y())) - reach; row <= static_cast<int>(std::floor(g.y())) + reach;
       ++row) {
    for (int col = static_cast<int>(std::floor(g.x())) - reach; col <= static_cast<int>(std::floor(g.x())) + reach;
         ++col) {
      if (!grid.InGrid(col, row) || grid.Occupied(col, row)) continue;
      const double d = (grid.CellCenter(col, row) - p_world).norm();
      if (d < best_d) best_d = d, best = grid.CellCenter(col, row);
    }
  }
  return best;
}

}  // namespace fpas
