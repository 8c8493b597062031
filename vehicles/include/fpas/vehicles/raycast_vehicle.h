#pragma once
// A car-like robot as a Bullet btRaycastVehicle: a box chassis on four ray-cast wheels with
// suspension and tyre friction, front-wheel steering, four-wheel drive, brakes.

#include <array>
#include <memory>

#include "fpas/common/geometry.h"
#include "fpas/sim/physics_world.h"
#include "fpas/vehicles/vehicle_params.h"

namespace fpas::vehicles {

/// Driver inputs, applied at every physics step until changed.
struct VehicleControls {
  double throttle = 0.0;  ///< [-1, 1]; negative drives backward (or brakes with the motor)
  double brake = 0.0;     ///< [0, 1]; overrides the throttle while > 0
  double steering = 0.0;  ///< [-1, 1] of full lock; positive turns left
};

struct VehicleState {
  Eigen::Isometry3d T_world_chassis = Eigen::Isometry3d::Identity();  ///< at the centre of mass
  Pose2 pose;                  ///< centre of mass projected on x-y, and heading
  Pose2 rear_axle;             ///< rear-axle centre (the point a pure-pursuit follower steers)
  double speed_mps = 0.0;      ///< signed speed along the heading (negative = reversing)
  double yaw_rate_radps = 0.0;
  double steering_rad = 0.0;   ///< current front wheel angle (after the servo slew limit)
};

class RaycastVehicle {
 public:
  /// Places the vehicle at the pose on the terrain of the world, wheels resting on the ground.
  RaycastVehicle(sim::PhysicsWorld& world, const VehicleParams& params, const Pose2& start);
  ~RaycastVehicle();
  RaycastVehicle(const RaycastVehicle&) = delete;
  RaycastVehicle& operator=(const RaycastVehicle&) = delete;

  void SetControls(const VehicleControls& controls);
  const VehicleControls& controls() const { return controls_; }

  VehicleState State() const;
  /// Pose of the LiDAR (x forward, z up) in the world.
  Eigen::Isometry3d T_world_lidar() const;
  /// Wheel i (0 front-left, 1 front-right, 2 rear-left, 3 rear-right) as Bullet last placed it.
  Eigen::Isometry3d T_world_wheel(int wheel) const;
  bool WheelInContact(int wheel) const;

  const btRigidBody& chassis() const { return *chassis_; }
  const VehicleParams& params() const { return params_; }

 private:
  class ControlAction;

  sim::PhysicsWorld& world_;
  VehicleParams params_;
  VehicleControls controls_;
  std::unique_ptr<btCompoundShape> chassis_shape_;
  std::unique_ptr<btBoxShape> body_shape_;
  std::unique_ptr<btDefaultMotionState> motion_state_;
  std::unique_ptr<btRigidBody> chassis_;
  std::unique_ptr<btVehicleRaycaster> raycaster_;
  std::unique_ptr<btRaycastVehicle> vehicle_;
  std::unique_ptr<ControlAction> control_action_;
  double steering_rad_ = 0.0;
};

}  // namespace fpas::vehicles
