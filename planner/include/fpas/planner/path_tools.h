#pragma once
// Helpers every planner uses on its way from a search result to the follower: greedy shortcuts
// through straight segments a map check accepts, and the point to aim for when the goal itself
// lies inside an obstacle's inflation.

#include <optional>

#include "fpas/common/path.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner {

/// From each kept waypoint, jump to the farthest later waypoint within max_lookahead_m of path
/// length that segment_ok(a, b, from_first_waypoint) accepts (the next waypoint otherwise).
template <class SegmentOk>
Path2 ShortcutPath(const Path2& path, double max_lookahead_m, SegmentOk&& segment_ok) {
  if (path.empty()) return path;
  Path2 shortcut{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t next = i + 1;
    double along = (path[i + 1] - path[i]).norm();
    for (std::size_t j = i + 2; j < path.size(); ++j) {
      along += (path[j] - path[j - 1]).norm();
      if (along > max_lookahead_m) break;
      if (segment_ok(path[i], path[j], i == 0)) next = j;
    }
    shortcut.push_back(path[next]);
    i = next;
  }
  return shortcut;
}

/// What is left of a path for a vehicle at vehicle_m: the vehicle, then the waypoints after the
/// one nearest it (ties: the earliest).
inline Path2 RemainingPath(const Path2& path, const Vec2& vehicle_m) {
  std::size_t closest = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if ((path[i] - vehicle_m).norm() < (path[closest] - vehicle_m).norm()) closest = i;
  }
  Path2 rest{vehicle_m};
  if (!path.empty()) rest.insert(rest.end(), path.begin() + static_cast<std::ptrdiff_t>(closest) + 1, path.end());
  return rest;
}

/// p when cell_ok accepts its cell; else the centre of the accepted cell nearest p within
/// radius_m (ties: lowest y, then x), or nullopt. A goal next to a wall is served by the nearest
/// cell the vehicle may stand on within the goal tolerance.
template <class CellOk>
std::optional<Vec2> NearestAcceptedPoint(const TraversabilityGrid& grid, const Vec2& p, double radius_m,
                                         CellOk&& cell_ok) {
  if (cell_ok(grid.IndexOf(p))) return p;
  std::optional<Vec2> best;
  const CellIndex lo = grid.IndexOf(p - Vec2::Constant(radius_m));
  const CellIndex hi = grid.IndexOf(p + Vec2::Constant(radius_m));
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      const Vec2 c = grid.CenterOf({x, y});
      const double d = (c - p).norm();
      if (d < radius_m && cell_ok(CellIndex{x, y}) && (!best || d < (*best - p).norm())) best = c;
    }
  }
  return best;
}

}  // namespace fpas::planner
