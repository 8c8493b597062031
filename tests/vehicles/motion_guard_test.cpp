// The motion guard as geometry: walls as boxes, a kinematic bicycle with a slewing servo and a
// speed that follows the command at the brake's rate in place of the vehicle. Each closed-loop
// case also runs with the guard off, to show the situation really ends in the wall without it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fpas/common/error.h"
#include "fpas/vehicles/motion_guard.h"
#include "fpas/vehicles/pure_pursuit.h"

namespace fpas::vehicles {
namespace {

constexpr double kWheelbase_m = 0.6;
constexpr double kSteeringRate_radps = 3.0;

struct Wall {
  Vec2 min_m, max_m;
};

/// The rover's 0.8 x 0.6 m box centred half a wheelbase ahead of the rear axle.
struct Body {
  double half_length_m = 0.4, half_width_m = 0.3;
  /// How deep the box at rear_axle overlaps the wall: the smallest overlap over the separating
  /// axes (the wall's two and the box's two); <= 0 when they do not overlap.
  double Penetration(const Pose2& rear_axle, const Wall& w) const {
    const Vec2 along = HeadingVector(rear_axle.yaw_rad);
    const Vec2 across(-along.y(), along.x());
    const Vec2 centre = rear_axle.position_m + 0.5 * kWheelbase_m * along;
    const Vec2 wall_centre = 0.5 * (w.min_m + w.max_m);
    const Vec2 wall_half = 0.5 * (w.max_m - w.min_m);
    const Vec2 d = wall_centre - centre;
    double depth = 1e9;
    for (const Vec2& axis : {Vec2(1, 0), Vec2(0, 1), along, across}) {
      const double box = half_length_m * std::abs(along.dot(axis)) + half_width_m * std::abs(across.dot(axis));
      const double wall = wall_half.x() * std::abs(axis.x()) + wall_half.y() * std::abs(axis.y());
      depth = std::min(depth, box + wall - std::abs(d.dot(axis)));
    }
    return depth;
  }
  bool Overlaps(const Pose2& rear_axle, const Wall& w) const { return Penetration(rear_axle, w) > 0.0; }
};

/// A test double of the map: the padded body against boxes, with the real map's rule for what
/// the body already overlaps at BeginCheck: it blocks only a pose that goes deeper into it.
class WallMap final : public FootprintMap {
 public:
  explicit WallMap(std::vector<Wall> walls, double padding_m = 0.05) : walls_(std::move(walls)) {
    body_.half_length_m += padding_m;
    body_.half_width_m += padding_m;
  }
  void BeginCheck(const Pose2& rear_axle) override {
    start_depth_.assign(walls_.size(), 0.0);
    for (std::size_t i = 0; i < walls_.size(); ++i) start_depth_[i] = std::max(0.0, body_.Penetration(rear_axle, walls_[i]));
  }
  bool Blocked(const Pose2& rear_axle) const override {
    for (std::size_t i = 0; i < walls_.size(); ++i) {
      const double depth = body_.Penetration(rear_axle, walls_[i]);
      if (depth > 0.0 && depth > start_depth_[i] + 1e-3) return true;
    }
    return false;
  }
  const std::vector<Wall>& walls() const { return walls_; }

 private:
  std::vector<Wall> walls_;
  std::vector<double> start_depth_;
  Body body_;
};

struct LoopResult {
  bool touched_a_wall = false;  ///< the bare body overlapped a wall at some step
  bool reached_end = false;
  Pose2 final_pose;
};

/// Drives the follower (and the guard, when given) on a bicycle for up to max_time_s.
LoopResult Drive(const Path2& path, const Pose2& start, WallMap& map, MotionGuard* guard, double max_time_s = 20.0) {
  PurePursuit follower;
  follower.SetPath(path);
  Pose2 pose = start;
  double speed = 0.0, steering = 0.0;
  const double dt = 0.02;
  const Body bare;
  LoopResult result;
  for (double t = 0.0; t < max_time_s; t += dt) {
    FollowerCommand command = follower.Update(pose, speed, t);
    if (guard != nullptr) command = guard->Filter(command, follower, pose, speed, steering, t, map);
    if (follower.status().reached_end && std::abs(speed) < 0.05) {
      result.reached_end = true;
      break;
    }
    speed += std::clamp(command.speed_mps - speed, -2.0 * dt, 2.0 * dt);  // brakes a little harder than the guard assumes
    steering += std::clamp(command.steering_rad - steering, -kSteeringRate_radps * dt, kSteeringRate_radps * dt);
    const double turn = speed * dt * std::tan(steering) / kWheelbase_m;
    pose.position_m += speed * dt * HeadingVector(pose.yaw_rad + 0.5 * turn);
    pose.yaw_rad = WrapAngle(pose.yaw_rad + turn);
    for (const Wall& w : map.walls()) result.touched_a_wall = result.touched_a_wall || bare.Overlaps(pose, w);
  }
  result.final_pose = pose;
  return result;
}

MotionGuard MakeGuard(const MotionGuardOptions& options = {}) { return MotionGuard(options, PurePursuitOptions{}, kSteeringRate_radps); }

TEST(MotionGuard, PassesACommandWhoseSweepIsClear) {
  WallMap map({{Vec2(10, -5), Vec2(11, 5)}});
  MotionGuard guard = MakeGuard();
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(20, 0)});
  const FollowerCommand command = follower.Update({Vec2(0, 0), 0.0}, 2.0, 0.0);
  const FollowerCommand out = guard.Filter(command, follower, {Vec2(0, 0), 0.0}, 2.0, 0.0, 0.0, map);
  EXPECT_DOUBLE_EQ(out.speed_mps, command.speed_mps);
  EXPECT_DOUBLE_EQ(out.steering_rad, command.steering_rad);
  EXPECT_FALSE(guard.status().adjusted);
}

TEST(MotionGuard, StopsShortOfAWallAcrossThePath) {
  // A path straight through a wall (a stale path, a wall the planner has not seen yet).
  const Path2 path{Vec2(0, 0), Vec2(12, 0)};
  WallMap map({{Vec2(6, -3), Vec2(6.3, 3)}});
  const LoopResult unguarded = Drive(path, {Vec2(0, 0), 0.0}, map, nullptr);
  ASSERT_TRUE(unguarded.touched_a_wall);  // the situation is real
  MotionGuard guard = MakeGuard();
  const LoopResult guarded = Drive(path, {Vec2(0, 0), 0.0}, map, &guard);
  EXPECT_FALSE(guarded.touched_a_wall);
  EXPECT_FALSE(guarded.reached_end);
  EXPECT_GT(guard.status().stops, 0);
  // It stopped close to the wall, not far off: the nose (0.7 m ahead of the rear axle) within
  // the padding plus the stop margin and a braking step or two of it.
  const double nose_x = guarded.final_pose.position_m.x() + 0.7;
  EXPECT_LT(nose_x, 6.0);
  EXPECT_GT(nose_x, 5.4);
}

TEST(MotionGuard, KeepsThePursuitOffAnInnerCornerItWouldCut) {
  // A 90 degree left turn around the inner corner of a block: the path keeps 0.5 m from both of
  // the block's faces (0.2 m beside the body), but pure pursuit cuts inside by its lookahead.
  const Path2 path{Vec2(0, 0), Vec2(6, 0), Vec2(6, 8)};
  WallMap map({{Vec2(0, 0.5), Vec2(5.5, 8)}});
  const LoopResult unguarded = Drive(path, {Vec2(0, 0), 0.0}, map, nullptr);
  ASSERT_TRUE(unguarded.touched_a_wall);
  MotionGuard guard = MakeGuard();
  const LoopResult guarded = Drive(path, {Vec2(0, 0), 0.0}, map, &guard, 40.0);
  EXPECT_FALSE(guarded.touched_a_wall);
  EXPECT_TRUE(guarded.reached_end);
  EXPECT_GT(guard.status().adjustments, 0);
}

TEST(MotionGuard, ChecksReversingToo) {
  // Backing out along a path behind the car, with a wall across it.
  const Path2 path{Vec2(0, 0), Vec2(-8, 0)};
  WallMap map({{Vec2(-4.3, -3), Vec2(-4, 3)}});
  ASSERT_TRUE(Drive(path, {Vec2(0, 0), 0.0}, map, nullptr).touched_a_wall);
  MotionGuard guard = MakeGuard();
  const LoopResult guarded = Drive(path, {Vec2(0, 0), 0.0}, map, &guard);
  EXPECT_FALSE(guarded.touched_a_wall);
  EXPECT_FALSE(guarded.reached_end);
  EXPECT_GT(guarded.final_pose.position_m.x(), -4.0 + 0.1);  // the tail (0.1 m behind the axle) short of the wall
}

TEST(MotionGuard, LetsACarThatStandsAgainstAWallDriveAway) {
  // The body's side is within the padding of a wall along the path: moving on touches nothing new.
  WallMap map({{Vec2(-5, 0.32), Vec2(5, 1.0)}});
  MotionGuard guard = MakeGuard();
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(4, 0), Vec2(8, -2)});
  const FollowerCommand command = follower.Update({Vec2(0, 0), 0.0}, 0.0, 0.0);
  const FollowerCommand out = guard.Filter(command, follower, {Vec2(0, 0), 0.0}, 0.0, 0.0, 0.0, map);
  EXPECT_GT(out.speed_mps, 0.0);
  EXPECT_FALSE(guard.status().blocked);
}

TEST(MotionGuard, APoseDeeperIntoWhatTheBodyTouchesIsBlocked) {
  // The padded nose 2 cm into a wall across the path: going on is refused, backing off is not.
  WallMap map({{Vec2(0.72, -3), Vec2(1.02, 3)}});  // the padded nose reaches 0.7 + 0.05 = 0.75 m
  MotionGuard guard = MakeGuard();
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(20, 0)});
  const FollowerCommand command = follower.Update({Vec2(0, 0), 0.0}, 0.0, 0.0);
  const FollowerCommand out = guard.Filter(command, follower, {Vec2(0, 0), 0.0}, 0.0, 0.0, 0.0, map);
  EXPECT_LE(out.speed_mps, 0.0);
  EXPECT_TRUE(guard.status().adjusted);
}

TEST(MotionGuard, StopsEvenWhenTheFollowerMayCrawl) {
  // With the follower's slowest speed at 0 the guard still reports blocked (and the loop backs out).
  WallMap map({{Vec2(0.8, -3), Vec2(1.1, 3)}, {Vec2(-3, 0.4), Vec2(3, 1.0)}, {Vec2(-3, -1.0), Vec2(3, -0.4)}});
  PurePursuitOptions follower_options;
  follower_options.min_speed_mps = 0.0;
  MotionGuard guard(MotionGuardOptions{}, follower_options, kSteeringRate_radps);
  PurePursuit follower(follower_options);
  follower.SetPath({Vec2(0, 0), Vec2(20, 0)});
  const FollowerCommand command = follower.Update({Vec2(0, 0), 0.0}, 0.0, 0.0);
  const FollowerCommand out = guard.Filter(command, follower, {Vec2(0, 0), 0.0}, 0.0, 0.0, 0.0, map);
  EXPECT_DOUBLE_EQ(out.speed_mps, 0.0);
  EXPECT_TRUE(guard.status().blocked);
}

TEST(MotionGuard, OffPassesEverything) {
  WallMap map({{Vec2(0.5, -3), Vec2(0.8, 3)}});
  MotionGuardOptions options;
  options.enabled = false;
  MotionGuard guard = MakeGuard(options);
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(20, 0)});
  const FollowerCommand command = follower.Update({Vec2(0, 0), 0.0}, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(guard.Filter(command, follower, {Vec2(0, 0), 0.0}, 2.0, 0.0, 0.0, map).speed_mps, command.speed_mps);
}

TEST(MotionGuard, RefusesNonsenseOptionsNamingTheField) {
  auto message = [](MotionGuardOptions o) {
    try {
      ValidateMotionGuardOptions(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  MotionGuardOptions o;
  o.brake_decel_mps2 = 0.0;
  EXPECT_NE(message(o).find("brake_decel_mps2"), std::string::npos);
  o = {};
  o.crawl_speed_mps = 2.0;  // above slow_speed_mps
  EXPECT_NE(message(o).find("crawl_speed_mps"), std::string::npos);
  o = {};
  o.sample_step_m = std::nan("");
  EXPECT_NE(message(o).find("sample_step_m"), std::string::npos);
  o = {};
  o.horizon_s = 11.0;  // above the range VisitFields declares
  EXPECT_NE(message(o).find("horizon_s"), std::string::npos);
  o = {};
  o.curvature_candidates = 0;
  EXPECT_NE(message(o).find("curvature_candidates"), std::string::npos);
  EXPECT_EQ(message(MotionGuardOptions{}), "");
}

}  // namespace
}  // namespace fpas::vehicles
