#pragma once
// The one place sim/ includes Bullet, with the precision check and the Eigen <-> Bullet helpers.

#include <btBulletDynamicsCommon.h>

#include "fpas/common/geometry.h"

// Debian's libbullet-dev is single precision. Mixing a double-precision build with it links and
// runs silently wrong, so refuse to compile instead.
static_assert(sizeof(btScalar) == sizeof(float), "fpas expects single-precision Bullet (pkg-config bullet)");

namespace fpas::sim {

inline btVector3 ToBt(const Vec3& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}
inline Vec3 ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btTransform ToBt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  btMatrix3x3 basis(static_cast<btScalar>(R(0, 0)), static_cast<btScalar>(R(0, 1)), static_cast<btScalar>(R(0, 2)),
                    static_cast<btScalar>(R(1, 0)), static_cast<btScalar>(R(1, 1)), static_cast<btScalar>(R(1, 2)),
                    static_cast<btScalar>(R(2, 0)), static_cast<btScalar>(R(2, 1)), static_cast<btScalar>(R(2, 2)));
  return btTransform(basis, ToBt(Vec3(T.translation())));
}

inline Eigen::Isometry3d ToEigen(const btTransform& T) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  const btMatrix3x3& basis = T.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) result.linear()(r, c) = basis[r][c];
  }
  result.translation() = ToEigen(T.getOrigin());
  return result;
}

/// What a collision object is, stored in its user index (the obstacle number in user index 2).
enum class BodyKind : int { kUnknown = 0, kTerrain = 1, kObstacle = 2, kVehicle = 3 };

}  // namespace fpas::sim
