#pragma once
// Geometry types shared by every module. SI units throughout: metres, radians, seconds.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fpas {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

inline constexpr double kPi = 3.14159265358979323846;

/// Planar pose: position in the world frame (x east, y north, z up) and heading about +z.
struct Pose2 {
  Vec2 position_m = Vec2::Zero();
  double yaw_rad = 0.0;
};

/// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

inline double DegToRad(double deg) { return deg * kPi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / kPi; }

/// Unit vector of a heading.
inline Vec2 HeadingVector(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

/// Yaw (rotation about +z) of a 3D rotation; the usual z-y-x convention.
double YawOf(const Eigen::Matrix3d& R_world_body);

/// Closest point on segment [a, b] to p, as the parameter t in [0, 1].
double ProjectOntoSegment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace fpas
