// The Bullet raycast vehicle with its speed controller on flat ground.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fpas/app/harness/sim_rig.h"
#include "fpas/common/error.h"
#include "fpas/vehicles/speed_controller.h"
#include "fpas/worlds/registry.h"

namespace fpas::vehicles {
namespace {

constexpr int kControlSteps = 4;  // 50 Hz control on 200 Hz physics
constexpr double kControlDt = 0.02;

class VehicleTest : public ::testing::Test {
 protected:
  VehicleTest() : rig_(worlds::MakeFlatWorld(), {{}, {}, std::nullopt}) {}

  /// Runs the speed controller toward target_mps for duration_s with the steering fixed.
  void Drive(double target_mps, double duration_s, double steering = 0.0) {
    const int steps = static_cast<int>(std::lround(duration_s / rig_.physics().step_s()));
    for (int i = 0; i < steps; ++i) {
      if (i % kControlSteps == 0) {
        const VehicleState state = rig_.vehicle().State();
        speeds_.push_back(state.speed_mps);
        const DriveCommand command = controller_.Update(target_mps, state.speed_mps, kControlDt);
        rig_.vehicle().SetControls({command.throttle, command.brake, steering});
      }
      rig_.Step();
    }
  }

  app::SimRig rig_;
  SpeedController controller_;
  std::vector<double> speeds_;
};

TEST_F(VehicleTest, RestsOnItsWheelsAtTheDesignHeights) {
  Drive(0.0, 1.0);
  const VehicleState state = rig_.vehicle().State();
  const VehicleParams& p = rig_.vehicle().params();
  for (int wheel = 0; wheel < 4; ++wheel) EXPECT_TRUE(rig_.vehicle().WheelInContact(wheel)) << wheel;
  EXPECT_NEAR(state.T_world_chassis.translation().z(), p.center_of_mass_height_m, 0.01);
  EXPECT_NEAR(rig_.vehicle().T_world_lidar().translation().z(), p.lidar_height_m, 0.01);
  EXPECT_NEAR(rig_.vehicle().T_world_wheel(0).translation().z(), p.wheel_radius_m, 0.01);
  EXPECT_NEAR(state.speed_mps, 0.0, 1e-3);
  EXPECT_EQ(rig_.contacts().collision_count(), 0);
}

TEST_F(VehicleTest, ReachesAndHoldsCruiseSpeedWithinFivePercent) {
  Drive(2.0, 3.0);
  EXPECT_GT(rig_.vehicle().State().speed_mps, 1.9);
  speeds_.clear();
  Drive(2.0, 7.0);
  for (double v : speeds_) ASSERT_NEAR(v, 2.0, 0.1);
  EXPECT_NEAR(rig_.vehicle().State().pose.position_m.y(), 0.0, 0.05);  // drives straight
  EXPECT_NEAR(rig_.vehicle().State().pose.yaw_rad, 0.0, 0.01);
}

TEST_F(VehicleTest, StopsUnderBrakeAndHolds) {
  Drive(2.0, 5.0);
  ASSERT_NEAR(rig_.vehicle().State().speed_mps, 2.0, 0.1);
  const double x_brake = rig_.vehicle().State().pose.position_m.x();
  Drive(0.0, 2.0);
  const VehicleState stopped = rig_.vehicle().State();
  EXPECT_LT(std::abs(stopped.speed_mps), 0.02);
  // Full brake is 300 N on 30 kg: about 10 m/s^2, so the stop takes well under a metre.
  EXPECT_LT(stopped.pose.position_m.x() - x_brake, 1.0);
  Drive(0.0, 2.0);
  EXPECT_NEAR(rig_.vehicle().State().pose.position_m.x(), stopped.pose.position_m.x(), 0.01);
}

TEST_F(VehicleTest, Reverses) {
  Drive(-1.0, 4.0);
  const VehicleState state = rig_.vehicle().State();
  EXPECT_NEAR(state.speed_mps, -1.0, 0.05);
  EXPECT_LT(state.pose.position_m.x(), -2.0);
  EXPECT_NEAR(state.pose.yaw_rad, 0.0, 0.01);
}

TEST_F(VehicleTest, ChangesDirectionThroughAStop) {
  Drive(1.5, 3.0);
  Drive(-1.0, 4.0);
  EXPECT_NEAR(rig_.vehicle().State().speed_mps, -1.0, 0.05);
}

TEST_F(VehicleTest, MinimumTurningRadiusMatchesTheGeometry) {
  // Full left lock at walking pace: the rear-axle centre drives a circle of radius L / tan(max).
  Drive(0.5, 4.0, 1.0);
  std::vector<Vec2> points;
  for (int i = 0; i < 40; ++i) {
    Drive(0.5, 0.25, 1.0);
    points.push_back(rig_.vehicle().State().rear_axle.position_m);
  }
  // Least-squares circle fit (algebraic): x^2 + y^2 + D x + E y + F = 0.
  Eigen::MatrixXd A(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << points[i].x(), points[i].y(), 1.0;
    b(static_cast<Eigen::Index>(i)) = -points[i].squaredNorm();
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  const double radius = std::sqrt(0.25 * (s(0) * s(0) + s(1) * s(1)) - s(2));
  const double geometric = rig_.vehicle().params().MinTurningRadius();
  std::printf("turning radius: measured %.3f m, geometric %.3f m\n", radius, geometric);
  EXPECT_NEAR(geometric, 1.039, 0.001);
  EXPECT_NEAR(radius, geometric, 0.1 * geometric);
}

TEST(VehicleParams, PresetsAndValidation) {
  EXPECT_EQ(VehiclePreset("rover").name, "rover");
  EXPECT_THROW(VehiclePreset("tank"), InputError);
  VehicleParams p;
  p.mass_kg = -1;
  EXPECT_THROW(ValidateVehicleParams(p), InputError);
  p = {};
  p.wheelbase_m = 2.0;  // wheels outside the body
  EXPECT_THROW(ValidateVehicleParams(p), InputError);
}

}  // namespace
}  // namespace fpas::vehicles

#include "fpas/worlds/ground_truth.h"

namespace fpas::vehicles {
namespace {

TEST(VehicleParams, GroundTruthInflationMatchesTheRoverWidth) {
  // The omniscient optimum inflates obstacles by half the rover's width plus a 5 cm margin; if the
  // preset changes, the reference for suboptimality must change with it.
  EXPECT_DOUBLE_EQ(worlds::kDefaultVehicleRadius_m, 0.5 * VehicleParams{}.body_width_m + 0.05);
}

}  // namespace
}  // namespace fpas::vehicles
