#pragma once
// Reference paths for the follower tests.

#include <cmath>

#include "fpas/common/path.h"

namespace fpas::testing {

/// `points + 1` waypoints on a circle arc from start_angle sweeping `sweep` radians (signed).
inline Path2 CircleArc(const Vec2& center, double radius, double start_angle, double sweep, int points) {
  Path2 path;
  for (int i = 0; i <= points; ++i) {
    const double a = start_angle + sweep * i / points;
    path.emplace_back(center.x() + radius * std::cos(a), center.y() + radius * std::sin(a));
  }
  return path;
}

}  // namespace fpas::testing
