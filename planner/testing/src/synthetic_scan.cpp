#include "fpas/planner/testing/synthetic_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fpas::planner::testing {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab test; distance along the unit direction d to the entry point, or inf.
double RayBox(const Vec3& o, const Vec3& d, const Box& box) {
  double t0 = 0.0;
  double t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < box.min_m[a] || o[a] > box.max_m[a]) return kInf;
      continue;
    }
    double ta = (box.min_m[a] - o[a]) / d[a];
    double tb = (box.max_m[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kInf;
  }
  return t0;
}

double RayCylinder(const Vec3& o, const Vec3& d, const Cylinder& c, double ground_z) {
  const Vec2 oc = o.head<2>() - c.center_m;
  const Vec2 d2 = d.head<2>();
  const double a = d2.squaredNorm();
  if (a < 1e-12) return kInf;
  const double b = 2.0 * oc.dot(d2);
  const double cc = oc.squaredNorm() - c.radius_m * c.radius_m;
  const double disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return kInf;
  const double t = (-b - std::sqrt(disc)) / (2.0 * a);
  if (t < 0.0) return kInf;
  const double z = o.z() + t * d.z();
  return (z >= ground_z && z <= ground_z + c.height_m) ? t : kInf;
}

}  // namespace

PointScan SimulateScan(const SyntheticWorld& world, const Vec3& origin_world, const LidarLayout& layout) {
  PointScan scan;
  scan.origin_world = origin_world;
  scan.max_range_m = layout.max_range_m;
  scan.points_world.reserve(static_cast<std::size_t>(layout.rings * layout.azimuth_samples));
  scan.is_return.reserve(scan.points_world.capacity());
  for (int r = 0; r < layout.rings; ++r) {
    const double elevation = DegToRad(
        layout.rings == 1 ? 0.0
                          : layout.min_elevation_deg +
                                (layout.max_elevation_deg - layout.min_elevation_deg) * r / (layout.rings - 1));
    for (int k = 0; k < layout.azimuth_samples; ++k) {
      const double azimuth = 2.0 * kPi * k / layout.azimuth_samples;
      const Vec3 d(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                   std::sin(elevation));
      double t = kInf;
      if (d.z() < 0.0) t = std::min(t, (world.ground_z_m - origin_world.z()) / d.z());
      if (world.ceiling_z_m && d.z() > 0.0) t = std::min(t, (*world.ceiling_z_m - origin_world.z()) / d.z());
      for (const Box& box : world.boxes) t = std::min(t, RayBox(origin_world, d, box));
      for (const Cylinder& c : world.cylinders) t = std::min(t, RayCylinder(origin_world, d, c, world.ground_z_m));
      const bool hit = t <= layout.max_range_m;
      const Vec3 end = origin_world + d * (hit ? t : layout.max_range_m);
      scan.points_world.push_back(end.cast<float>());
      scan.is_return.push_back(hit ? 1 : 0);
    }
  }
  return scan;
}

void FillGridFromAscii(TraversabilityGrid& grid, const std::vector<std::string>& rows) {
  const auto n_rows = static_cast<std::int32_t>(rows.size());
  for (std::int32_t row = 0; row < n_rows; ++row) {
    const std::string& line = rows[static_cast<std::size_t>(row)];
    for (std::int32_t col = 0; col < static_cast<std::int32_t>(line.size()); ++col) {
      const char c = line[static_cast<std::size_t>(col)];
      const CellIndex index{col, n_rows - 1 - row};
      if (c == '.') grid.SetCell(index, CellState::kFree, 0.0, true);
      if (c == '#') grid.SetCell(index, CellState::kObstacle, 0.0, true);
    }
  }
}

void FillRect(TraversabilityGrid& grid, const Vec2& min_m, const Vec2& max_m, CellState state) {
  const CellIndex lo = grid.IndexOf(min_m);
  const CellIndex hi = grid.IndexOf(max_m);
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      const Vec2 c = grid.CenterOf({x, y});
      if ((c.array() >= min_m.array()).all() && (c.array() <= max_m.array()).all()) {
        grid.SetCell({x, y}, state, 0.0, true);
      }
    }
  }
}

void FillDisc(TraversabilityGrid& grid, const Vec2& center_m, double radius_m, CellState state) {
  const CellIndex lo = grid.IndexOf(center_m - Vec2::Constant(radius_m));
  const CellIndex hi = grid.IndexOf(center_m + Vec2::Constant(radius_m));
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      if ((grid.CenterOf({x, y}) - center_m).norm() <= radius_m) grid.SetCell({x, y}, state, 0.0, true);
    }
  }
}

}  // namespace fpas::planner::testing
