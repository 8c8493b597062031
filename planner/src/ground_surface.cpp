#include "fpas/planner/ground_surface.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace fpas::planner {

void GroundSurface::AddHit(const CellIndex& cell, const Vec3& p_world, std::vector<CellIndex>& changed) {
  Record& r = records_.Mutable(cell);
  const auto x = static_cast<float>(p_world.x());
  const auto y = static_cast<float>(p_world.y());
  const auto z = static_cast<float>(p_world.z());
  if (!r.seen) {
    r = Record{x, y, z, x, y, z, true, z, z};
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) changed.push_back({cell.x + dx, cell.y + dy});
    }
    return;
  }
  if (z < r.low_z) {
    // The old high hit is above the new band: the old lowest hit, inside it, is the best left.
    if (r.high_z > z + kLowBand_m) {
      if (r.low_z <= z + kLowBand_m) {
        r.high_x = r.low_x, r.high_y = r.low_y, r.high_z = r.low_z;
      } else {
        r.high_x = x, r.high_y = y, r.high_z = z;
      }
    }
    r.low_x = x, r.low_y = y, r.low_z = z;
  } else if (z > r.high_z && z <= r.low_z + kLowBand_m) {
    r.high_x = x, r.high_y = y, r.high_z = z;
  } else {
    return;
  }
  // Against the heights the map last re-derived at, so that creeping in small steps still counts.
  if (std::abs(r.high_z - r.derived_high_z) > kChangeTolerance_m) {
    r.derived_high_z = r.high_z;
    changed.push_back(cell);
  }
  if (r.derived_low_z - r.low_z > kChangeTolerance_m) {
    r.derived_low_z = r.low_z;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) changed.push_back({cell.x + dx, cell.y + dy});
    }
  }
}

std::optional<double> GroundSurface::LowHitZ(const CellIndex& cell) const {
  const Record* r = records_.Find(cell);
  if (r == nullptr || !r->seen) return std::nullopt;
  return double{r->low_z};
}

std::optional<double> GroundSurface::HighHitZ(const CellIndex& cell) const {
  const Record* r = records_.Find(cell);
  if (r == nullptr || !r->seen) return std::nullopt;
  return double{r->high_z};
}

std::optional<double> GroundSurface::ProtrusionM(const CellIndex& cell) const {
  const Record* self = records_.Find(cell);
  if (self == nullptr || !self->seen) return std::nullopt;
  // The lowest hits of the block, relative to this cell's high hit.
  struct Low {
    double dx, dy, z;
  };
  Low lows[9];
  int count = 0;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const Record* r = records_.Find({cell.x + dx, cell.y + dy});
      // Another level (a deck above, the floor below an edge) is not this cell's ground.
      if (r == nullptr || !r->seen || std::abs(r->low_z - self->low_z) > kLowBand_m) continue;
      lows[count++] = {double{r->low_x} - self->high_x, double{r->low_y} - self->high_y, double{r->low_z}};
    }
  }
  // Least squares z = a + b dx + c dy, refitted without the lowest hit that stands highest above
  // it while one stands more than kOutlier_m above: a trunk's or a root's cell, where no ground
  // was seen, is not the ground (a true plane fits every cell and drops none).
  constexpr double kOutlier_m = 0.05;
  const double cell4 = std::pow(resolution_m_, 4);
  while (count >= 3) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector3d row(1.0, lows[i].dx, lows[i].dy);
      normal += row * row.transpose();
      rhs += row * lows[i].z;
    }
    // Well-posed when the lowest hits span an area: the determinant of their centred xy scatter
    // is 36 cell^4 for a full 3 x 3 block and 0 for collinear points.
    const double n = normal(0, 0);
    const double sxx = normal(1, 1) - normal(0, 1) * normal(0, 1) / n;
    const double syy = normal(2, 2) - normal(0, 2) * normal(0, 2) / n;
    const double sxy = normal(1, 2) - normal(0, 1) * normal(0, 2) / n;
    if (sxx * syy - sxy * sxy <= 0.5 * cell4) break;
    const Eigen::Vector3d plane = normal.ldlt().solve(rhs);
    // Steeper than 45 degrees is no ground a vehicle stands on: too few hits to tell.
    if (plane(1) * plane(1) + plane(2) * plane(2) > 1.0) break;
    int worst = -1;
    double worst_residual_m = kOutlier_m;
    for (int i = 0; i < count; ++i) {
      const double residual_m = lows[i].z - (plane(0) + plane(1) * lows[i].dx + plane(2) * lows[i].dy);
      if (residual_m > worst_residual_m) worst = i, worst_residual_m = residual_m;
    }
    if (worst < 0) return double{self->high_z} - plane(0);  // the plane under the high hit
    lows[worst] = lows[--count];
  }
  // Too few or collinear: against the lowest of the lowest hits (a conservative flat ground).
  double lowest_z = double{self->low_z};
  for (int i = 0; i < count; ++i) lowest_z = std::min(lowest_z, lows[i].z);
  return double{self->high_z} - lowest_z;
}

}  // namespace fpas::planner
