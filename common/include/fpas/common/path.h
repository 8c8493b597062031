#pragma once
// A planned path: waypoints in the world x-y plane, from the vehicle onward.

#include <vector>

#include "fpas/common/geometry.h"

namespace fpas {

using Path2 = std::vector<Vec2>;

/// Sum of segment lengths.
inline double PathLength(const Path2& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace fpas
