#include "fpas/app/harness/pose_estimator.h"

namespace fpas::app {

void PoseEstimator::Update(const Pose2& truth) {
  const Vec2 delta_world = truth.position_m - last_true_.position_m;
  const double distance = delta_world.norm();
  const Eigen::Rotation2Dd true_to_estimate(estimate_.yaw_rad - last_true_.yaw_rad);
  estimate_.position_m += (1.0 + drift_.scale_error) * (true_to_estimate * delta_world);
  estimate_.yaw_rad = WrapAngle(estimate_.yaw_rad + WrapAngle(truth.yaw_rad - last_true_.yaw_rad) + drift_.yaw_drift_rad_per_m * distance);
  last_true_ = truth;
}

Eigen::Vector3d PoseEstimator::ToEstimate(const Eigen::Vector3d& p_true) const {
  const Eigen::Rotation2Dd R(estimate_.yaw_rad - last_true_.yaw_rad);
  const Vec2 xy = estimate_.position_m + R * (p_true.head<2>() - last_true_.position_m);
  return {xy.x(), xy.y(), p_true.z()};
}

PointScan PoseEstimator::ToEstimate(PointScan scan) const {
  if (!drift_.enabled()) return scan;
  scan.origin_world = ToEstimate(scan.origin_world);
  for (Eigen::Vector3f& p : scan.points_world) p = ToEstimate(p.cast<double>()).cast<float>();
  return scan;
}

}  // namespace fpas::app
