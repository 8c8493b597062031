#include "fpas/vehicles/pure_pursuit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "fpas/common/error.h"

namespace fpas::vehicles {

void ValidatePurePursuitOptions(const PurePursuitOptions& o) {
  auto require = [](bool ok, const char* field, double value, const char* why) {
    if (!ok) throw InputError(std::string("follower option '") + field + "' = " + std::to_string(value) + ": " + why);
  };
  auto positive = [&](double v, const char* field) { require(v > 0.0 && std::isfinite(v), field, v, "must be positive"); };
  positive(o.cruise_speed_mps, "cruise_speed_mps");
  positive(o.reverse_speed_mps, "reverse_speed_mps");
  positive(o.lookahead_min_m, "lookahead_min_m");
  require(o.lookahead_gain_s >= 0.0, "lookahead_gain_s", o.lookahead_gain_s, "must be >= 0");
  require(o.lookahead_max_m >= o.lookahead_min_m, "lookahead_max_m", o.lookahead_max_m, "must be >= lookahead_min_m");
  positive(o.max_lateral_accel_mps2, "max_lateral_accel_mps2");
  positive(o.approach_decel_mps2, "approach_decel_mps2");
  require(o.min_speed_mps >= 0.0, "min_speed_mps", o.min_speed_mps, "must be >= 0");
  positive(o.goal_tolerance_m, "goal_tolerance_m");
  require(o.reverse_exit_angle_rad < o.reverse_enter_angle_rad && o.reverse_enter_angle_rad <= kPi, "reverse_enter_angle_rad",
          o.reverse_enter_angle_rad, "must exceed reverse_exit_angle_rad and be at most pi");
  positive(o.stuck_timeout_s, "stuck_timeout_s");
  positive(o.stuck_distance_m, "stuck_distance_m");
  if (!(o.recovery_distance_m >= 0.0) || !(o.recovery_timeout_s >= 0.0)) {
    throw InputError("pure pursuit: recovery_distance_m and recovery_timeout_s must be >= 0 (got " +
                     std::to_string(o.recovery_distance_m) + ", " + std::to_string(o.recovery_timeout_s) + ")");
  }
  positive(o.search_ahead_m, "search_ahead_m");
  positive(o.wheelbase_m, "wheelbase_m");
  require(o.max_steering_rad > 0.0 && o.max_steering_rad < 1.5, "max_steering_rad", o.max_steering_rad, "must be in (0, 1.5)");
}

PurePursuit::PurePursuit(const PurePursuitOptions& options) : options_(options) { ValidatePurePursuitOptions(options_); }

void PurePursuit::SetPath(const Path2& path) {
  if (path.empty()) throw InputError("pure pursuit: a path needs at least one waypoint");
  path_ = path;
  arc_m_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) arc_m_[i] = arc_m_[i - 1] + (path_[i] - path_[i - 1]).norm();
  have_projection_ = false;
  status_.reached_end = false;
}

Vec2 PurePursuit::PointAt(double arc_m) const {
  if (arc_m <= 0.0 || path_.size() == 1) return path_.front();
  const auto upper = std::upper_bound(arc_m_.begin(), arc_m_.end(), arc_m);
  if (upper == arc_m_.end()) return path_.back();
  const std::size_t i = static_cast<std::size_t>(upper - arc_m_.begin());  // arc_m_[i-1] <= arc < arc_m_[i]
  const double segment = arc_m_[i] - arc_m_[i - 1];
  const double t = segment > 0.0 ? (arc_m - arc_m_[i - 1]) / segment : 0.0;
  return path_[i - 1] + t * (path_[i] - path_[i - 1]);
}

void PurePursuit::Project(const Vec2& position) {
  if (path_.size() == 1) {
    status_.progress_m = 0.0;
    status_.cross_track_error_m = (position - path_.front()).norm();
    have_projection_ = true;
    return;
  }
  // Search a window of arc length around the previous projection (the whole path the first time).
  const double lo = have_projection_ ? status_.progress_m - 0.5 : -std::numeric_limits<double>::infinity();
  const double hi = have_projection_ ? status_.progress_m + options_.search_ahead_m : std::numeric_limits<double>::infinity();
  double best_distance = std::numeric_limits<double>::infinity();
  double best_arc = status_.progress_m;
  for (std::size_t i = 1; i < path_.size(); ++i) {
    if (arc_m_[i] < lo || arc_m_[i - 1] > hi) continue;
    const double t = ProjectOntoSegment(position, path_[i - 1], path_[i]);
    const Vec2 point = path_[i - 1] + t * (path_[i] - path_[i - 1]);
    const double distance = (position - point).norm();
    // Near-ties go to the earliest arc: a closed path's start and end coincide, and the
    // vehicle starts at its start.
    if (distance < best_distance - 1e-6) {
      best_distance = distance;
      best_arc = arc_m_[i - 1] + t * (arc_m_[i] - arc_m_[i - 1]);
    }
  }
  status_.progress_m = best_arc;
  status_.cross_track_error_m = best_distance;
  have_projection_ = true;
}

FollowerCommand PurePursuit::Update(const Pose2& rear_axle, double speed_mps, double time_s) {
  if (path_.empty()) throw InputError("pure pursuit: Update called before SetPath");
  const PurePursuitOptions& o = options_;
  const Vec2& p = rear_axle.position_m;

  Project(p);
  const double total_m = arc_m_.back();
  status_.remaining_m = std::max(0.0, total_m - status_.progress_m);
  const double distance_to_end_m = status_.remaining_m + status_.cross_track_error_m;

  // Stuck clock: restarts whenever the vehicle has moved far enough.
  if (!stuck_clock_started_ || (p - stuck_anchor_).norm() > o.stuck_distance_m || status_.reached_end) {
    stuck_clock_started_ = true;
    stuck_anchor_ = p;
    stuck_anchor_time_s_ = time_s;
  }

  if (!status_.reached_end && (p - path_.back()).norm() < o.goal_tolerance_m && status_.remaining_m < o.goal_tolerance_m + 0.5) {
    status_.reached_end = true;
  }
  status_.stuck = !status_.reached_end && time_s - stuck_anchor_time_s_ > o.stuck_timeout_s;
  // A request is for this step only: one made while recovering or at the path's end lapses.
  const bool recovery_requested = std::exchange(recovery_requested_, false) && !status_.reached_end;
  if (status_.recovering) {
    const bool done = (p - recovery_start_m_).norm() >= o.recovery_distance_m ||
                      time_s - recovery_start_time_s_ >= o.recovery_timeout_s || status_.reached_end;
    if (!done) return recovery_command_;
    status_.recovering = false;
    stuck_anchor_ = p;  // a fresh stuck clock for the next attempt
    stuck_anchor_time_s_ = time_s;
    status_.stuck = false;
  } else if ((status_.stuck || recovery_requested) && o.recovery_distance_m > 0.0) {
    // Drive the other way from what failed with the steering mirrored: the heading keeps turning
    // toward the path while the vehicle backs off (the middle leg of a three-point turn).
    status_.recovering = true;
    ++status_.recoveries;
    recovery_start_m_ = p;
    recovery_start_time_s_ = time_s;
    const double direction = last_command_.speed_mps < 0.0 ? 1.0 : -1.0;
    const double speed = direction > 0.0 ? std::min(o.reverse_speed_mps, o.cruise_speed_mps) : o.reverse_speed_mps;
    recovery_command_ = {direction * speed, -last_command_.steering_rad, -last_command_.curvature_per_m};
    return recovery_command_;
  }
  if (status_.reached_end) {
    status_.lookahead_point = path_.back();
    return {0.0, 0.0, 0.0};
  }

  // Lookahead point; past the end it continues along the last segment for a steady final approach.
  const double lookahead_m = std::clamp(o.lookahead_min_m + o.lookahead_gain_s * std::abs(speed_mps), o.lookahead_min_m, o.lookahead_max_m);
  const double target_arc_m = status_.progress_m + lookahead_m;
  Vec2 target = PointAt(target_arc_m);
  if (target_arc_m > total_m && path_.size() >= 2) {
    const Vec2 last_direction = (path_.back() - path_[path_.size() - 2]).normalized();
    if (last_direction.allFinite()) target = path_.back() + (target_arc_m - total_m) * last_direction;
  }
  status_.lookahead_point = target;

  // Target in the rear-axle frame.
  const Vec2 offset = target - p;
  const double cos_yaw = std::cos(rear_axle.yaw_rad), sin_yaw = std::sin(rear_axle.yaw_rad);
  const double dx = cos_yaw * offset.x() + sin_yaw * offset.y();
  const double dy = -sin_yaw * offset.x() + cos_yaw * offset.y();
  const double bearing_rad = std::atan2(dy, dx);

  if (o.allow_reverse) {
    if (!status_.reversing && std::abs(bearing_rad) > o.reverse_enter_angle_rad) status_.reversing = true;
    if (status_.reversing && std::abs(bearing_rad) < o.reverse_exit_angle_rad) status_.reversing = false;
  } else {
    status_.reversing = false;
  }

  // The arc through the target tangent to the heading has curvature 2 dy / d^2, driven either way.
  // A target on the wrong side (behind when going forward, ahead when reversing) gets full lock.
  const double max_curvature = std::tan(o.max_steering_rad) / o.wheelbase_m;
  const double distance_sq = std::max(dx * dx + dy * dy, 1e-6);
  double curvature = 2.0 * dy / distance_sq;
  const bool wrong_side = status_.reversing ? dx > 0.0 : dx < 0.0;
  if (wrong_side) curvature = (dy >= 0.0 ? 1.0 : -1.0) * max_curvature;
  curvature = std::clamp(curvature, -max_curvature, max_curvature);

  const double base_speed = status_.reversing ? o.reverse_speed_mps : o.cruise_speed_mps;
  double speed = base_speed;
  if (std::abs(curvature) > 1e-9) speed = std::min(speed, std::sqrt(o.max_lateral_accel_mps2 / std::abs(curvature)));
  speed = std::min(speed, std::sqrt(2.0 * o.approach_decel_mps2 * distance_to_end_m));
  speed = std::clamp(speed, std::min(o.min_speed_mps, base_speed), base_speed);

  const double steering = std::atan(o.wheelbase_m * curvature);
  last_command_ = {status_.reversing ? -speed : speed, steering, curvature};
  return last_command_;
}

}  // namespace fpas::vehicles
