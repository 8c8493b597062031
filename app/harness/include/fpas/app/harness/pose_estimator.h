#pragma once
// The pose the robot believes in under injected odometry drift ("planner against physics drift"):
// true motion increments integrated with a scale error and a heading error growing with distance.
// Scans are registered with the estimate, as a real robot would register them.

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/common/scan.h"

namespace fpas::app {

/// Dead-reckoning drift injected into the pose the planner and follower see.
struct OdometryDriftOptions {
  double scale_error = 0.0;            ///< fraction of distance travelled (0.01 = 1 % too long)
  double yaw_drift_rad_per_m = 0.0;    ///< heading error accumulated per metre travelled
  bool enabled() const { return scale_error != 0.0 || yaw_drift_rad_per_m != 0.0; }

  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"scale_error", "odometry scale error, a fraction of the distance travelled", -0.5, 0.5}, scale_error);
    v(FieldInfo{"yaw_drift_rad_per_m", "heading error accumulated per metre travelled (rad/m)", -0.1, 0.1}, yaw_drift_rad_per_m);
  }
};

class PoseEstimator {
 public:
  PoseEstimator(const OdometryDriftOptions& drift, const Pose2& start) : drift_(drift), estimate_(start), last_true_(start) {}

  /// Integrates the motion from the last true pose to this one.
  void Update(const Pose2& truth);
  const Pose2& estimate() const { return estimate_; }
  /// Maps a true world point into the estimated frame (what the robot would register it as).
  Eigen::Vector3d ToEstimate(const Eigen::Vector3d& p_true) const;
  /// The scan as the robot registers it (unchanged without drift).
  PointScan ToEstimate(PointScan scan) const;

 private:
  OdometryDriftOptions drift_;
  Pose2 estimate_;
  Pose2 last_true_;
};

}  // namespace fpas::app
