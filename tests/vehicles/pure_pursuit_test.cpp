// Pure pursuit as geometry, with no physics: a kinematic bicycle stands in for the vehicle.

#include <gtest/gtest.h>

#include "../support/test_paths.h"

#include <cmath>

#include "fpas/common/error.h"
#include "fpas/vehicles/pure_pursuit.h"

namespace fpas::vehicles {
namespace {

/// Kinematic bicycle about the rear axle; speed follows the command at once.
struct Bicycle {
  Pose2 pose;
  double speed_mps = 0.0;
  void Step(const FollowerCommand& c, double wheelbase_m, double dt_s) {
    speed_mps = c.speed_mps;
    pose.position_m += speed_mps * dt_s * HeadingVector(pose.yaw_rad);
    pose.yaw_rad = WrapAngle(pose.yaw_rad + speed_mps * std::tan(c.steering_rad) / wheelbase_m * dt_s);
  }
};

TEST(PurePursuit, GoesStraightForATargetStraightAhead) {
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(20, 0)});
  const FollowerCommand c = follower.Update({Vec2(0, 0), 0.0}, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(c.steering_rad, 0.0);
  EXPECT_DOUBLE_EQ(c.speed_mps, 2.0);
  EXPECT_FALSE(follower.status().reversing);
}

TEST(PurePursuit, CurvatureIsTwiceLateralOffsetOverDistanceSquared) {
  PurePursuitOptions o;
  o.lookahead_min_m = 2.0;
  o.lookahead_gain_s = 0.0;
  PurePursuit follower(o);
  // Path along y = 1; from the origin the lookahead point is (sqrt(2^2 - 1) ... ) on the path.
  follower.SetPath({Vec2(0, 1), Vec2(20, 1)});
  const FollowerCommand c = follower.Update({Vec2(0, 0), 0.0}, 0.0, 0.0);
  const Vec2 target = follower.status().lookahead_point;
  EXPECT_NEAR(target.x(), 2.0, 1e-9);  // nearest point (0, 1) plus 2 m of arc
  EXPECT_NEAR(c.curvature_per_m, 2.0 * 1.0 / (4.0 + 1.0), 1e-9);
  EXPECT_NEAR(c.steering_rad, std::atan(o.wheelbase_m * c.curvature_per_m), 1e-12);
  EXPECT_GT(c.steering_rad, 0.0);  // path on the left: steer left
}

TEST(PurePursuit, ReversesWhenThePathStartsBehind) {
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(-10, 0)});
  const FollowerCommand c = follower.Update({Vec2(0, 0), 0.0}, 0.0, 0.0);
  EXPECT_TRUE(follower.status().reversing);
  EXPECT_LT(c.speed_mps, 0.0);
  EXPECT_NEAR(c.steering_rad, 0.0, 1e-9);
  // Backing out of a dead end and into a side branch: the kinematic car follows it in reverse.
  follower.SetPath({Vec2(0, 0), Vec2(-6, 0), Vec2(-6, -6)});
  Bicycle car;
  for (int i = 0; i < 1000 && !follower.status().reached_end; ++i) {
    car.Step(follower.Update(car.pose, car.speed_mps, i * 0.02), follower.options().wheelbase_m, 0.02);
    ASSERT_LT(follower.status().cross_track_error_m, 0.6);
  }
  EXPECT_TRUE(follower.status().reached_end);
}

TEST(PurePursuit, NoReversingWhenDisallowedTurnsAroundInstead) {
  PurePursuitOptions o;
  o.allow_reverse = false;
  PurePursuit follower(o);
  follower.SetPath({Vec2(0, 0), Vec2(-10, 0)});
  const FollowerCommand c = follower.Update({Vec2(0, 0), 0.0}, 0.0, 0.0);
  EXPECT_FALSE(follower.status().reversing);
  EXPECT_GT(c.speed_mps, 0.0);
  EXPECT_NEAR(std::abs(c.steering_rad), std::atan(o.wheelbase_m * std::tan(o.max_steering_rad) / o.wheelbase_m), 1e-9);
}

TEST(PurePursuit, SlowsNearTheEndAndForSharpTurns) {
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(1.0, 0)});
  const double near_end = follower.Update({Vec2(0, 0), 0.0}, 1.0, 0.0).speed_mps;
  EXPECT_NEAR(near_end, std::sqrt(2.0 * 1.0 * 1.0), 1e-9);  // v = sqrt(2 a d)
  follower.SetPath(testing::CircleArc(Vec2(0, 1.5), 1.5, -kPi / 2, kPi, 30));  // radius 1.5 m
  const FollowerCommand sharp = follower.Update({Vec2(0, 0), 0.0}, 1.0, 0.0);
  EXPECT_LT(sharp.speed_mps, 2.0);
  EXPECT_NEAR(sharp.speed_mps, std::sqrt(1.5 / std::abs(sharp.curvature_per_m)), 1e-9);
}

TEST(PurePursuit, ReachesTheEndAndStops) {
  PurePursuit follower;
  follower.SetPath({Vec2(0, 0), Vec2(5, 0)});
  Bicycle car;
  int steps = 0;
  while (!follower.status().reached_end && steps < 1000) {
    car.Step(follower.Update(car.pose, car.speed_mps, steps * 0.02), follower.options().wheelbase_m, 0.02);
    ++steps;
  }
  EXPECT_TRUE(follower.status().reached_end);
  EXPECT_NEAR(car.pose.position_m.x(), 5.0, follower.options().goal_tolerance_m);
  EXPECT_EQ(follower.Update(car.pose, car.speed_mps, steps * 0.02).speed_mps, 0.0);
}

TEST(PurePursuit, ReportsStuckWithoutMotion) {
  PurePursuitOptions o;
  o.stuck_timeout_s = 2.0;
  PurePursuit follower(o);
  follower.SetPath({Vec2(0, 0), Vec2(10, 0)});
  const Pose2 blocked{Vec2(1, 0), 0.0};
  follower.Update(blocked, 0.0, 0.0);
  follower.Update(blocked, 0.0, 1.9);
  EXPECT_FALSE(follower.status().stuck);
  follower.Update(blocked, 0.0, 2.1);
  EXPECT_TRUE(follower.status().stuck);
  follower.Update({Vec2(1.5, 0), 0.0}, 0.5, 2.2);  // moving again
  EXPECT_FALSE(follower.status().stuck);
}

TEST(PurePursuit, BacksOutWithMirroredSteeringWhenStuckThenFollowsAgain) {
  PurePursuitOptions o;
  o.stuck_timeout_s = 2.0;
  o.recovery_distance_m = 0.8;
  o.recovery_timeout_s = 3.0;
  PurePursuit follower(o);
  follower.SetPath({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4)});  // a left turn ahead
  const Pose2 jammed{Vec2(3.5, 0), 0.0};
  const FollowerCommand trying = follower.Update(jammed, 0.0, 0.0);
  ASSERT_GT(trying.speed_mps, 0.0);
  ASSERT_GT(trying.steering_rad, 0.0);  // turning left, forward
  follower.Update(jammed, 0.0, 1.0);
  const FollowerCommand backing = follower.Update(jammed, 0.0, 2.1);
  EXPECT_TRUE(follower.status().recovering);
  EXPECT_EQ(follower.status().recoveries, 1);
  EXPECT_LT(backing.speed_mps, 0.0);                         // the other way...
  EXPECT_NEAR(backing.steering_rad, -trying.steering_rad, 0.05);  // ...the heading still turning left
  // Still recovering 0.5 m later; done after 0.8 m, and following forward again.
  EXPECT_LT(follower.Update({Vec2(3.0, -0.1), 0.1}, -0.5, 2.6).speed_mps, 0.0);
  const FollowerCommand again = follower.Update({Vec2(2.7, -0.2), 0.2}, -0.5, 3.0);
  EXPECT_FALSE(follower.status().recovering);
  EXPECT_GT(again.speed_mps, 0.0);
  EXPECT_EQ(follower.status().recoveries, 1);
}

TEST(PurePursuit, FigureEightKeepsItsBranchAtTheCrossing) {
  Path2 path = testing::CircleArc(Vec2(0, 5), 5, -kPi / 2, 2 * kPi, 72);
  const Path2 lower = testing::CircleArc(Vec2(0, -5), 5, kPi / 2, -2 * kPi, 72);
  path.insert(path.end(), lower.begin() + 1, lower.end());
  PurePursuit follower;
  follower.SetPath(path);
  Bicycle car;
  double max_error = 0.0;
  int steps = 0;
  for (; steps < 5000 && !follower.status().reached_end; ++steps) {
    car.Step(follower.Update(car.pose, car.speed_mps, steps * 0.02), follower.options().wheelbase_m, 0.02);
    max_error = std::max(max_error, follower.status().cross_track_error_m);
  }
  EXPECT_TRUE(follower.status().reached_end);
  // Both loops were driven: the whole 2 x 2 pi x 5 m, not a shortcut at the crossing.
  EXPECT_GT(steps * 0.02 * 2.0, 0.9 * 4 * kPi * 5);
  EXPECT_LT(max_error, 0.25);
}

TEST(PurePursuit, RejectsBadInput) {
  PurePursuit follower;
  EXPECT_THROW(follower.SetPath({}), InputError);
  EXPECT_THROW(follower.Update({}, 0.0, 0.0), InputError);
  PurePursuitOptions o;
  o.lookahead_max_m = 0.1;
  EXPECT_THROW(PurePursuit{o}, InputError);
}

}  // namespace
}  // namespace fpas::vehicles
