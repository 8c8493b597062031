#pragma once
// The vehicle's footprint as the map sees it: an oriented rectangle (the chassis box, which covers
// the wheels) grown by a safety padding. Nav2's inflation layer splits space the same way: within
// the padded footprint's inscribed radius of an obstacle every orientation collides (lethal: the
// grid's inflation radius), beyond the circumscribed radius none does, and in between the answer
// depends on the heading, so edges through that band are checked with the rectangle itself.
// Plain geometry over cell indices: the grids own which cells are obstacles.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/planner/tiled_grid.h"

namespace fpas::planner {

struct Footprint {
  /// The chassis box (VehicleParams::body_length_m / body_width_m); the loop sets them from the
  /// vehicle. Defaults: the rover's.
  double length_m = 0.8;
  double width_m = 0.6;
  /// Kept free around the box by every footprint check: the follower's cross-track error and
  /// the map's discretisation (an obstacle cell is 0.3 m; a surface lies anywhere inside it).
  double padding_m = 0.1;

  double HalfLength() const { return 0.5 * length_m + padding_m; }
  double HalfWidth() const { return 0.5 * width_m + padding_m; }
  /// Within this of an obstacle every heading collides.
  double InscribedRadius() const { return std::min(HalfLength(), HalfWidth()); }
  /// Beyond this of every obstacle no heading collides.
  double CircumscribedRadius() const { return std::hypot(HalfLength(), HalfWidth()); }

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"padding_m", "kept free around the chassis box by the footprint checks (m)", 0.0, 10.0}, padding_m);
    // length_m and width_m are not listed: the closed loop sets them from the vehicle's body.
  }
};

/// f(cell) for every cell an oriented rectangle (centre, heading, half sizes) covers, sampled on
/// a lattice no coarser than half a cell that includes the rectangle's edges (no cell is stepped
/// over). Stops early and returns false when f does.
template <class F>
bool ForEachRectangleCell(const Vec2& centre_m, double yaw_rad, double half_length_m, double half_width_m, double resolution_m,
                          F&& f) {
  const int nl = std::max(1, static_cast<int>(std::ceil(2.0 * half_length_m / (0.5 * resolution_m))));
  const int nw = std::max(1, static_cast<int>(std::ceil(2.0 * half_width_m / (0.5 * resolution_m))));
  const Vec2 along = HeadingVector(yaw_rad);
  const Vec2 across{-along.y(), along.x()};
  const double inv_res = 1.0 / resolution_m;
  CellIndex previous{INT32_MIN, INT32_MIN};
  for (int i = 0; i <= nl; ++i) {
    const Vec2 row = centre_m + (-half_length_m + 2.0 * half_length_m * i / nl) * along;
    for (int j = 0; j <= nw; ++j) {
      const Vec2 p = row + (-half_width_m + 2.0 * half_width_m * j / nw) * across;
      const CellIndex c{static_cast<std::int32_t>(std::floor(p.x() * inv_res)),
                        static_cast<std::int32_t>(std::floor(p.y() * inv_res))};
      if (c == previous) continue;
      previous = c;
      if (!f(c)) return false;
    }
  }
  return true;
}

/// f(cell) for every cell the padded footprint centred at centre_m with heading yaw_rad covers.
template <class F>
bool ForEachFootprintCell(const Footprint& footprint, const Vec2& centre_m, double yaw_rad, double resolution_m, F&& f) {
  return ForEachRectangleCell(centre_m, yaw_rad, footprint.HalfLength(), footprint.HalfWidth(), resolution_m, std::forward<F>(f));
}

/// True when no cell the padded footprint sweeps along a -> b (heading along the segment) is
/// blocked (is_blocked(cell)). A rectangle sliding along its own heading sweeps one longer
/// rectangle, so that is what is checked: the band of the footprint's half-width from a, and the
/// nose past b. The rear behind a is not: the vehicle arrived there by another heading (a car
/// cannot pivot; its body behind a is where it came from). With escape_from_start, leading poses
/// (half-cell steps) may be blocked until the first clear one: a vehicle that stands with its
/// side against a wall drives away from it.
template <class IsBlocked>
bool SweptFootprintClear(const Footprint& footprint, const Vec2& a_m, const Vec2& b_m, double resolution_m,
                         bool escape_from_start, IsBlocked&& is_blocked) {
  const Vec2 delta = b_m - a_m;
  const double length_m = delta.norm();
  if (length_m < 1e-9) return true;  // no heading: a point is the cell walk's business
  const double yaw = std::atan2(delta.y(), delta.x());
  const Vec2 direction = delta / length_m;
  const double nose_m = footprint.HalfLength();
  auto clear = [&](const Vec2& from, double along_m) {  // from `from` to nose_m past along_m
    const double half_length_m = 0.5 * (along_m + nose_m);
    return ForEachRectangleCell(from + half_length_m * direction, yaw, half_length_m, footprint.HalfWidth(), resolution_m,
                                [&](const CellIndex& c) { return !is_blocked(c); });
  };
  double from_m = 0.0;
  if (escape_from_start) {
    const double step_m = 0.5 * resolution_m;
    while (from_m <= length_m && !clear(a_m + from_m * direction, 0.0)) from_m += step_m;
    if (from_m > length_m) return false;  // never clear: not a way out
  }
  return clear(a_m + from_m * direction, length_m - from_m);
}

}  // namespace fpas::planner
