#include "fpas/common/geometry.h"

#include <algorithm>
#include <cmath>

namespace fpas {

double WrapAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);  // in [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

double YawOf(const Eigen::Matrix3d& R_world_body) {
  return std::atan2(R_world_body(1, 0), R_world_body(0, 0));
}

double ProjectOntoSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  if (length_sq <= 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0);
}

}  // namespace fpas
