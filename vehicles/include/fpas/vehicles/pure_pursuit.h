#pragma once
// Pure-pursuit path follower for a front-steered car. Steers the rear-axle centre along an arc
// through a lookahead point on the path, scales the lookahead with speed, slows for sharp arcs
// and near the path end, drives in reverse when the path starts behind the vehicle (backing out
// of a dead end), reports cross-track error and "stuck", and backs out of a stuck pose (recovery).
// Plain geometry: no Bullet.

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/common/path.h"

namespace fpas::vehicles {

struct PurePursuitOptions {
  double cruise_speed_mps = 2.0;   ///< forward speed on easy stretches (the paper's 2 m/s)
  double reverse_speed_mps = 1.0;  ///< speed when backing up
  /// Lookahead = clamp(min + gain * |speed|, min, max).
  double lookahead_min_m = 0.8;
  double lookahead_gain_s = 0.6;
  double lookahead_max_m = 3.0;
  /// Slows so that speed^2 * curvature stays below this.
  double max_lateral_accel_mps2 = 1.5;
  /// Slows so that the vehicle can stop at the path end at this deceleration.
  double approach_decel_mps2 = 1.0;
  /// The slow-downs never command less than this (except the final stop).
  double min_speed_mps = 0.3;
  /// The end counts as reached within this distance of the last waypoint.
  double goal_tolerance_m = 0.3;
  /// Reverse when the lookahead point lies further than this from the heading...
  double reverse_enter_angle_rad = 1.75;  // ~100 deg
  /// ...and go forward again once it is back within this.
  double reverse_exit_angle_rad = 1.40;   // ~80 deg
  bool allow_reverse = true;
  /// "Stuck": moved less than stuck_distance_m within the last stuck_timeout_s, end not reached.
  double stuck_timeout_s = 4.0;
  double stuck_distance_m = 0.3;
  /// Recovery when stuck (a corner jammed against a trunk, wheels spinning on a ledge): drive
  /// the other way with the steering mirrored, so the nose swings toward the path, for this far or
  /// this long, then follow again (Nav2's "back up" behaviour). 0 = no recovery, just report stuck.
  double recovery_distance_m = 0.8;
  double recovery_timeout_s = 3.0;
  /// The nearest path point is searched this far ahead of the last one (keeps a self-crossing
  /// path, like a figure-eight, from jumping to the other branch).
  double search_ahead_m = 4.0;
  // Car geometry.
  double wheelbase_m = 0.6;
  double max_steering_rad = 0.5236;

  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"cruise_speed_mps", "forward speed on easy stretches (the paper's 2 m/s)", 0.0}, cruise_speed_mps);
    v(FieldInfo{"reverse_speed_mps", "speed when backing up", 0.0}, reverse_speed_mps);
    v(FieldInfo{"lookahead_min_m", "shortest lookahead: lookahead = clamp(min + gain * |speed|, min, max) (m)", 0.0}, lookahead_min_m);
    v(FieldInfo{"lookahead_gain_s", "lookahead growth with speed (s)", 0.0}, lookahead_gain_s);
    v(FieldInfo{"lookahead_max_m", "longest lookahead (m)", 0.0}, lookahead_max_m);
    v(FieldInfo{"max_lateral_accel_mps2", "Slows so that speed^2 * curvature stays below this.", 0.0}, max_lateral_accel_mps2);
    v(FieldInfo{"approach_decel_mps2", "Slows so that the vehicle can stop at the path end at this deceleration.", 0.0}, approach_decel_mps2);
    v(FieldInfo{"min_speed_mps", "The slow-downs never command less than this (except the final stop).", 0.0}, min_speed_mps);
    v(FieldInfo{"goal_tolerance_m", "The end counts as reached within this distance of the last waypoint.", 0.0}, goal_tolerance_m);
    v(FieldInfo{"reverse_enter_angle_rad", "reverse when the target lies more than this behind the heading (rad; ~100 deg)", 0.0}, reverse_enter_angle_rad);
    v(FieldInfo{"reverse_exit_angle_rad", "drive forward again below this angle (rad; ~80 deg)", 0.0}, reverse_exit_angle_rad);
    v(FieldInfo{"allow_reverse", "may back up to reach a target behind the vehicle"}, allow_reverse);
    v(FieldInfo{"stuck_timeout_s", "stuck: moved less than stuck_distance_m within this long, end not reached (s)", 0.0}, stuck_timeout_s);
    v(FieldInfo{"stuck_distance_m", "distance of the stuck test (m)", 0.0}, stuck_distance_m);
    v(FieldInfo{"recovery_distance_m", "when stuck, drive the other way this far (m)", 0.0}, recovery_distance_m);
    v(FieldInfo{"recovery_timeout_s", "give a recovery up after this long (s)", 0.0}, recovery_timeout_s);
    v(FieldInfo{"search_ahead_m", "the nearest path point is searched this far ahead of the last one (m)", 0.0}, search_ahead_m);
    // wheelbase_m and max_steering_rad are not listed: they are the vehicle's (FollowerFor).
  }
};

struct FollowerCommand {
  double speed_mps = 0.0;     ///< signed target speed (0 = stop and hold)
  double steering_rad = 0.0;  ///< front wheel angle, positive left
  double curvature_per_m = 0.0;
};

struct FollowerStatus {
  double cross_track_error_m = 0.0;  ///< rear axle to the nearest path point
  double progress_m = 0.0;           ///< arc length of the nearest path point
  double remaining_m = 0.0;          ///< arc length from there to the end
  Vec2 lookahead_point = Vec2::Zero();
  bool reversing = false;
  bool reached_end = false;
  bool stuck = false;
  bool recovering = false;  ///< executing the stuck recovery manoeuvre
  int recoveries = 0;       ///< recovery manoeuvres started since construction
};

class PurePursuit {
 public:
  explicit PurePursuit(const PurePursuitOptions& options = {});

  /// Replaces the path (at least one waypoint). Keeps the driving direction's hysteresis and the
  /// stuck timer, so a planner can re-send its path every cycle.
  void SetPath(const Path2& path);
  const Path2& path() const { return path_; }

  /// The next Update starts the stuck recovery (back out the other way) whether or not the stuck
  /// clock has run out: the motion guard found no way forward. The request is for that Update
  /// only: it lapses while a recovery is under way or at the path's end.
  void RequestRecovery() { recovery_requested_ = true; }

  /// One control step from the rear-axle pose and the signed speed.
  FollowerCommand Update(const Pose2& rear_axle, double speed_mps, double time_s);
  const FollowerStatus& status() const { return status_; }
  const PurePursuitOptions& options() const { return options_; }

 private:
  void Project(const Vec2& position);
  Vec2 PointAt(double arc_m) const;

  PurePursuitOptions options_;
  Path2 path_;
  std::vector<double> arc_m_;  // cumulative arc length at each waypoint
  bool have_projection_ = false;
  FollowerStatus status_;
  bool stuck_clock_started_ = false;
  Vec2 stuck_anchor_ = Vec2::Zero();
  double stuck_anchor_time_s_ = 0.0;
  // The recovery manoeuvre under way.
  Vec2 recovery_start_m_ = Vec2::Zero();
  double recovery_start_time_s_ = 0.0;
  FollowerCommand recovery_command_;
  FollowerCommand last_command_;
  bool recovery_requested_ = false;
};

/// Throws InputError naming the field if the options make no sense.
void ValidatePurePursuitOptions(const PurePursuitOptions& options);

}  // namespace fpas::vehicles
