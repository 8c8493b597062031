#pragma once
// The follower's last check before a command reaches the wheels. Pure pursuit cuts inside corners
// by its lookahead and swings the nose wide when it turns, so a path whose every edge keeps the
// footprint clear can still put a corner of the body into a wall. The guard rolls the follower
// itself forward over the next second (a copy of it on a bicycle model, the steering slewing at the
// servo's rate, the speed changing at the brake's rate) and checks the footprint at every pose
// against the map's obstacle cells. If that sweep is clear the command passes unchanged. If not,
// it tries the same rollout at lower speed caps (a slower car has a shorter lookahead and cuts
// less) and takes the fastest that is clear; failing that it slows to what stops short of the
// first blocked pose; where that is a standstill, it takes the constant steering nearest the
// command that moves clear, and where nothing moves clear it stops (status().blocked), and the loop
// asks the follower for its back-out recovery, under the same check. Nav2's regulated pure
// pursuit checks its path the same way and stops; the fallback arcs are a dynamic window.
// Plain geometry: the map is asked through FootprintMap.

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/vehicles/pure_pursuit.h"

namespace fpas::vehicles {

/// What the guard asks of a map: does the car's footprint at a rear-axle pose touch an obstacle?
/// BeginCheck is called once per control step with the pose the car is at: obstacle cells the
/// footprint touches there already (a car that stands close to a wall) do not count as blocking
/// for the rest of that step, so the car may move away from them but not into new ones.
class FootprintMap {
 public:
  virtual ~FootprintMap() = default;
  virtual void BeginCheck(const Pose2& rear_axle) = 0;
  virtual bool Blocked(const Pose2& rear_axle) const = 0;
};

struct MotionGuardOptions {
  bool enabled = true;
  /// The rollout covers this long...
  double horizon_s = 1.0;
  /// ...and at least this far (m).
  double min_horizon_m = 0.6;
  /// The car keeps this far (arc length) short of the first blocked pose.
  double stop_margin_m = 0.2;
  /// Deceleration the speed limit assumes the brakes give (m/s^2): below what the rover brakes at.
  double brake_decel_mps2 = 1.5;
  /// Arc-length step of the predicted poses (m): below half a 0.3 m cell.
  double sample_step_m = 0.1;
  /// Speed caps tried when the rollout at the commanded speed is blocked (m/s, fastest first).
  double slow_speed_mps = 1.0;
  double crawl_speed_mps = 0.5;
  /// Curvatures tried, evenly over the steering range, when the commanded arc is blocked.
  int curvature_candidates = 15;
  /// The footprint checked is the chassis box grown by this (m). Smaller than the planners'
  /// footprint padding (0.1 m): the planners keep their paths that far off, the guard only
  /// catches the follower leaving them.
  double footprint_padding_m = 0.05;

  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"enabled", "check the footprint swept over the next second before each command"}, enabled);
    v(FieldInfo{"horizon_s", "the follower's rollout covers this long (s)", 0.0, 10.0}, horizon_s);
    v(FieldInfo{"min_horizon_m", "and at least this far (m)", 0.01, 10.0}, min_horizon_m);
    v(FieldInfo{"stop_margin_m", "stop this far short of the first blocked pose (m)", 0.0, 5.0}, stop_margin_m);
    v(FieldInfo{"brake_decel_mps2", "deceleration the guard's speed limit assumes (m/s^2)", 0.01, 100.0}, brake_decel_mps2);
    v(FieldInfo{"sample_step_m", "arc-length step of the predicted poses (m)", 0.01, 1.0}, sample_step_m);
    v(FieldInfo{"slow_speed_mps", "first speed cap tried when the rollout is blocked (m/s)", 0.01, 100.0}, slow_speed_mps);
    v(FieldInfo{"crawl_speed_mps", "second speed cap tried (m/s)", 0.01, 100.0}, crawl_speed_mps);
    v(FieldInfo{"curvature_candidates", "curvatures tried over the steering range when the commanded arc is blocked", 1.0, 101.0},
      curvature_candidates);
    v(FieldInfo{"footprint_padding_m", "the footprint checked is the chassis box grown by this (m)", 0.0, 1.0}, footprint_padding_m);
  }
};

struct MotionGuardStatus {
  bool adjusted = false;  ///< the last command was changed (slower or another arc)
  bool blocked = false;   ///< the last command was a stop: no arc moves clear
  int adjustments = 0;    ///< control steps with an adjusted command since construction
  int stops = 0;          ///< control steps stopped by the guard since construction
};

class MotionGuard {
 public:
  /// The follower's options give the car's geometry (wheelbase, steering lock) and its speed
  /// limits (lateral acceleration, slowest speed); steering_rate_radps is the vehicle's servo.
  MotionGuard(const MotionGuardOptions& options, const PurePursuitOptions& follower, double steering_rate_radps);

  /// The command to send, given the follower that gave it (after its Update at time_s), the
  /// rear-axle pose, the signed speed and the steering angle now.
  FollowerCommand Filter(const FollowerCommand& command, const PurePursuit& follower, const Pose2& rear_axle, double speed_mps,
                         double steering_rad, double time_s, FootprintMap& map);
  const MotionGuardStatus& status() const { return status_; }
  const MotionGuardOptions& options() const { return options_; }

  /// Arc length the car drives clear while a copy of the follower drives it with its speed capped
  /// at speed_cap_mps, up to horizon_m (returned when the rollout is clear or comes to a stop).
  double RolloutClearDistance(PurePursuit follower, const Pose2& rear_axle, double speed_mps, double steering_rad, double time_s,
                              double speed_cap_mps, double horizon_m, const FootprintMap& map) const;
  /// Arc length the car drives clear along a steering target (direction +1 forward, -1 reverse),
  /// up to horizon_m (returned when the whole sweep is clear).
  double ClearDistance(const Pose2& rear_axle, double direction, double steering_now_rad, double steering_target_rad,
                       double speed_mps, double horizon_m, const FootprintMap& map) const;

 private:
  MotionGuardOptions options_;
  PurePursuitOptions follower_;
  double steering_rate_radps_;
  MotionGuardStatus status_;
};

/// Throws InputError naming the field if the options make no sense.
void ValidateMotionGuardOptions(const MotionGuardOptions& options);

}  // namespace fpas::vehicles
