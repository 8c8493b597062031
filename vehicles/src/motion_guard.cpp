#include "fpas/vehicles/motion_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fpas/common/error.h"

namespace fpas::vehicles {

void ValidateMotionGuardOptions(const MotionGuardOptions& o) {
  // The same ranges VisitFields declares (options built in code do not pass the CLI's check).
  auto in_range = [](double value, const char* field, double lo, double hi) {
    if (!(value >= lo && value <= hi)) {
      throw InputError(std::string("guard option '") + field + "' = " + std::to_string(value) + ": must be " +
                       std::to_string(lo) + " to " + std::to_string(hi));
    }
  };
  in_range(o.horizon_s, "horizon_s", 0.0, 10.0);
  in_range(o.min_horizon_m, "min_horizon_m", 0.01, 10.0);
  in_range(o.stop_margin_m, "stop_margin_m", 0.0, 5.0);
  in_range(o.brake_decel_mps2, "brake_decel_mps2", 0.01, 100.0);
  in_range(o.sample_step_m, "sample_step_m", 0.01, 1.0);
  in_range(o.slow_speed_mps, "slow_speed_mps", 0.01, 100.0);
  in_range(o.crawl_speed_mps, "crawl_speed_mps", 0.01, o.slow_speed_mps);
  in_range(o.curvature_candidates, "curvature_candidates", 1, 101);
  in_range(o.footprint_padding_m, "footprint_padding_m", 0.0, 1.0);
}

MotionGuard::MotionGuard(const MotionGuardOptions& options, const PurePursuitOptions& follower, double steering_rate_radps)
    : options_(options), follower_(follower), steering_rate_radps_(steering_rate_radps) {
  ValidateMotionGuardOptions(options_);
  ValidatePurePursuitOptions(follower_);
  if (!(steering_rate_radps_ > 0.0) || !std::isfinite(steering_rate_radps_)) {
    throw InputError("guard: steering_rate_radps = " + std::to_string(steering_rate_radps_) + ": must be positive");
  }
}

double MotionGuard::ClearDistance(const Pose2& rear_axle, double direction, double steering_now_rad, double steering_target_rad,
                                  double speed_mps, double horizon_m, const FootprintMap& map) const {
  // The bicycle model on the rear axle: d(yaw)/ds = tan(steering) / wheelbase, signed by the
  // direction of travel; the steering slews toward its target at the servo's rate.
  const double speed = std::max(std::abs(speed_mps), follower_.min_speed_mps > 0.0 ? follower_.min_speed_mps : 0.3);
  Vec2 position = rear_axle.position_m;
  double yaw = rear_axle.yaw_rad;
  double steering = steering_now_rad;
  double travelled_m = 0.0;
  while (travelled_m < horizon_m) {
    const double step_m = std::min(options_.sample_step_m, horizon_m - travelled_m);
    const double max_change = steering_rate_radps_ * step_m / speed;
    steering += std::clamp(steering_target_rad - steering, -max_change, max_change);
    const double turn = direction * step_m * std::tan(steering) / follower_.wheelbase_m;
    position += direction * step_m * HeadingVector(yaw + 0.5 * turn);
    yaw += turn;
    if (map.Blocked({position, yaw})) return travelled_m;
    travelled_m += step_m;
  }
  return horizon_m;
}

double MotionGuard::RolloutClearDistance(PurePursuit follower, const Pose2& rear_axle, double speed_mps, double steering_rad,
                                         double time_s, double speed_cap_mps, double horizon_m, const FootprintMap& map) const {
  // The follower drives a bicycle model: its speed command reached at the brake's rate, its
  // steering at the servo's. Steps of sample_step_m at the cruise speed (a fixed time step keeps
  // the follower's stuck clock and lookahead as in the loop).
  const double dt_s = options_.sample_step_m / std::max(follower_.cruise_speed_mps, 0.1);
  // Long enough to sweep the horizon at the cap (or to accelerate to it); what it would sweep
  // later is a later control step's to check.
  const double max_time_s = std::max({options_.horizon_s, 5.0, 2.0 * horizon_m / speed_cap_mps});
  Pose2 pose = rear_axle;
  double speed = speed_mps;
  double steering = steering_rad;
  double travelled_m = 0.0;
  for (double t = 0.0; travelled_m < horizon_m && t < max_time_s; t += dt_s) {
    const FollowerCommand command = follower.Update(pose, speed, time_s + t);
    const double target = std::clamp(command.speed_mps, -speed_cap_mps, speed_cap_mps);
    const double max_speed_change = options_.brake_decel_mps2 * dt_s;
    speed += std::clamp(target - speed, -max_speed_change, max_speed_change);
    if (std::abs(target) < 1e-3 && std::abs(speed) < 1e-3) return horizon_m;  // it stops here: nothing further to sweep
    const double max_steering_change = steering_rate_radps_ * dt_s;
    steering += std::clamp(command.steering_rad - steering, -max_steering_change, max_steering_change);
    const double step_m = speed * dt_s;
    const double turn = step_m * std::tan(steering) / follower_.wheelbase_m;
    pose.position_m += step_m * HeadingVector(pose.yaw_rad + 0.5 * turn);
    pose.yaw_rad = WrapAngle(pose.yaw_rad + turn);
    if (map.Blocked(pose)) return travelled_m;
    travelled_m += std::abs(step_m);
  }
  return horizon_m;
}

FollowerCommand MotionGuard::Filter(const FollowerCommand& command, const PurePursuit& follower, const Pose2& rear_axle,
                                    double speed_mps, double steering_rad, double time_s, FootprintMap& map) {
  status_.adjusted = false;
  status_.blocked = false;
  if (!options_.enabled || std::abs(command.speed_mps) < 1e-3) return command;
  map.BeginCheck(rear_axle);
  const double direction = command.speed_mps > 0.0 ? 1.0 : -1.0;
  // The horizon covers horizon_s and at least the stopping distance at that speed.
  auto horizon_at = [&](double speed) {
    return std::max({options_.min_horizon_m, speed * options_.horizon_s, speed * speed / (2.0 * options_.brake_decel_mps2)}) +
           options_.stop_margin_m;
  };
  auto stopping_speed = [&](double clear_m) {  // stops stop_margin_m short of clear_m
    return std::sqrt(2.0 * options_.brake_decel_mps2 * std::max(0.0, clear_m - options_.stop_margin_m));
  };
  const double commanded = std::abs(command.speed_mps);
  const double fastest = std::max(std::abs(speed_mps), commanded);
  // The follower as it is, then capped slower: the fastest cap whose rollout is clear.
  double clear_m = RolloutClearDistance(follower, rear_axle, speed_mps, steering_rad, time_s, commanded, horizon_at(fastest), map);
  if (clear_m >= horizon_at(fastest)) return command;
  status_.adjusted = true;
  ++status_.adjustments;
  for (double cap : {options_.slow_speed_mps, options_.crawl_speed_mps}) {
    if (cap >= commanded) continue;
    const double horizon_m = horizon_at(std::max(cap, std::abs(speed_mps)));  // it must slow from its speed now
    const double capped_clear_m = RolloutClearDistance(follower, rear_axle, speed_mps, steering_rad, time_s, cap, horizon_m, map);
    if (capped_clear_m >= horizon_m) return {direction * cap, command.steering_rad, command.curvature_per_m};
    clear_m = capped_clear_m;
  }
  // Blocked at every cap: slow to what stops short of the first blocked pose, while that is at
  // least the follower's slowest speed (slower commands barely move the car: the speed
  // controller's integral takes seconds to overcome rolling resistance).
  const double allowed = std::min({commanded, options_.crawl_speed_mps, stopping_speed(clear_m)});
  constexpr double kSlowestMoveMps = 0.05;  // below this, a stop (also with min_speed_mps = 0)
  if (allowed >= std::max(kSlowestMoveMps, std::min(follower_.min_speed_mps, options_.crawl_speed_mps))) {
    return {direction * allowed, command.steering_rad, command.curvature_per_m};
  }

  // At a standstill on the follower's way: the constant steering nearest the command that moves
  // clear for a short way, at a crawl.
  const double short_horizon_m = options_.min_horizon_m + options_.stop_margin_m;
  const double max_steering = follower_.max_steering_rad;
  const int n = options_.curvature_candidates;
  double best_offset = std::numeric_limits<double>::infinity();
  double best_steering = command.steering_rad;
  for (int i = 0; i < n; ++i) {
    const double candidate = n == 1 ? 0.0 : -max_steering + 2.0 * max_steering * i / (n - 1);
    const double offset = std::abs(candidate - command.steering_rad);
    if (offset >= best_offset) continue;
    // At the speed it has (the servo turns the wheels less per metre the faster it goes).
    const double speed = std::max(std::abs(speed_mps), options_.crawl_speed_mps);
    if (ClearDistance(rear_axle, direction, steering_rad, candidate, speed, short_horizon_m, map) >= short_horizon_m) {
      best_offset = offset;
      best_steering = candidate;
    }
  }
  const double curvature = std::tan(best_steering) / follower_.wheelbase_m;
  if (std::isfinite(best_offset)) return {direction * options_.crawl_speed_mps, best_steering, curvature};
  status_.blocked = true;
  ++status_.stops;
  return {0.0, command.steering_rad, command.curvature_per_m};  // steer as the follower wants while standing
}

}  // namespace fpas::vehicles
