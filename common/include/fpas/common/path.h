#pragma once
// A planned path: waypoints in the world x-y plane, from the vehicle onward.

#include <algorithm>
#include <cmath>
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

/// The same polyline with each segment cut into equal pieces at most max_spacing_m long (the
/// follower wants waypoints every metre or so); corners and end points are kept exactly.
inline Path2 ResamplePath(const Path2& path, double max_spacing_m) {
  if (path.empty()) return path;
  Path2 out{path.front()};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1];
    const Vec2 b = path[k];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_spacing_m)));
    for (int s = 1; s <= pieces; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / pieces));
  }
  return out;
}

}  // namespace fpas
