#include "fpas/vehicles/raycast_vehicle.h"

#include <algorithm>
#include <cmath>

#include "fpas/sim/ground.h"

namespace fpas::vehicles {

using sim::ToBt;
using sim::ToEigen;

namespace {

/// Height of the ground the vehicle stands on at the start: a vertical ray through the terrain
/// and the meshes under the centre, the lowest surface with room for the vehicle above it (a
/// tunnel's floor under its roof), then the highest of those surfaces near it under the body's
/// corners and the wheels, so no corner starts inside a floor a little above the centre's. The
/// terrain grid's height only where no surface has the room.
double SpawnGroundHeight(const sim::PhysicsWorld& world, const VehicleParams& p, const Pose2& start) {
  const double headroom_m = p.ground_clearance_m + p.body_height_m + 0.1;
  const std::optional<double> centre = sim::GroundHeightAt(world, start.position_m, headroom_m);
  if (!centre) return world.spec().terrain.HeightAt(start.position_m);
  double ground = *centre;
  const Vec2 forward = HeadingVector(start.yaw_rad), left(-forward.y(), forward.x());
  for (const auto& [along, across] : {std::pair{0.5 * p.body_length_m, 0.5 * p.body_width_m},
                                      std::pair{0.5 * p.wheelbase_m, 0.5 * p.track_width_m}}) {
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const Vec2 xy = start.position_m + sx * along * forward + sy * across * left;
        const std::optional<double> z = sim::GroundHeightAt(world, xy, headroom_m, *centre);
        if (z && std::abs(*z - *centre) < p.ground_clearance_m) ground = std::max(ground, *z);
      }
    }
  }
  return ground;
}

}  // namespace

// Applies the driver inputs inside each physics step, before btRaycastVehicle's own update (actions
// run in the order they were added), so the steering servo slews at the physics rate.
class RaycastVehicle::ControlAction : public btActionInterface {
 public:
  explicit ControlAction(RaycastVehicle& owner) : owner_(owner) {}

  void updateAction(btCollisionWorld*, btScalar step_s) override {
    const VehicleParams& p = owner_.params_;
    const VehicleControls& c = owner_.controls_;
    btRaycastVehicle& vehicle = *owner_.vehicle_;

    const double target_rad = std::clamp(c.steering, -1.0, 1.0) * p.max_steering_rad;
    const double max_change_rad = p.steering_rate_radps * step_s;
    owner_.steering_rad_ += std::clamp(target_rad - owner_.steering_rad_, -max_change_rad, max_change_rad);
    for (int wheel : {0, 1}) vehicle.setSteeringValue(static_cast<btScalar>(owner_.steering_rad_), wheel);

    const double brake = std::clamp(c.brake, 0.0, 1.0);
    const double throttle = brake > 0.0 ? 0.0 : std::clamp(c.throttle, -1.0, 1.0);
    const double drive_force_per_wheel_n = throttle * p.max_drive_force_n / 4.0;
    // Bullet's brake is the largest rolling-friction impulse a wheel may apply in one step, and
    // it only acts when the wheel has no drive force.
    const double brake_force_per_wheel_n = std::max(brake * p.max_brake_force_n, p.rolling_resistance_n) / 4.0;
    for (int wheel = 0; wheel < 4; ++wheel) {
      vehicle.applyEngineForce(static_cast<btScalar>(drive_force_per_wheel_n), wheel);
      vehicle.setBrake(throttle == 0.0 ? static_cast<btScalar>(brake_force_per_wheel_n * step_s) : 0.0f, wheel);
    }
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  RaycastVehicle& owner_;
};

RaycastVehicle::RaycastVehicle(sim::PhysicsWorld& world, const VehicleParams& params, const Pose2& start)
    : world_(world), params_(params) {
  ValidateVehicleParams(params_);
  const VehicleParams& p = params_;
  const double gravity = world_.options().gravity_mps2;

  // Chassis frame: origin at the centre of mass, x forward, z up. The box sits above it.
  const double box_center_height_m = p.ground_clearance_m + 0.5 * p.body_height_m;
  body_shape_ = std::make_unique<btBoxShape>(ToBt(Vec3(0.5 * p.body_length_m, 0.5 * p.body_width_m, 0.5 * p.body_height_m)));
  chassis_shape_ = std::make_unique<btCompoundShape>();
  btTransform T_chassis_box;
  T_chassis_box.setIdentity();
  T_chassis_box.setOrigin(btVector3(0, 0, static_cast<btScalar>(box_center_height_m - p.center_of_mass_height_m)));
  chassis_shape_->addChildShape(T_chassis_box, body_shape_.get());

  btVector3 inertia(0, 0, 0);
  chassis_shape_->calculateLocalInertia(static_cast<btScalar>(p.mass_kg), inertia);
  const double ground_z = SpawnGroundHeight(world_, p, start);
  btTransform T_world_chassis;
  T_world_chassis.setIdentity();
  T_world_chassis.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(start.yaw_rad)));
  // A couple of millimetres of drop lets the suspension settle instead of starting preloaded.
  T_world_chassis.setOrigin(ToBt(Vec3(start.position_m.x(), start.position_m.y(), ground_z + p.center_of_mass_height_m + 0.002)));
  motion_state_ = std::make_unique<btDefaultMotionState>(T_world_chassis);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(p.mass_kg), motion_state_.get(), chassis_shape_.get(), inertia);
  info.m_friction = 0.5f;
  chassis_ = std::make_unique<btRigidBody>(info);
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  chassis_->setUserIndex(static_cast<int>(sim::BodyKind::kVehicle));
  world_.dynamics().addRigidBody(chassis_.get());

  raycaster_ = std::make_unique<btDefaultVehicleRaycaster>(&world_.dynamics());
  btRaycastVehicle::btVehicleTuning tuning;
  tuning.m_suspensionStiffness = static_cast<btScalar>(p.suspension_stiffness);
  tuning.m_suspensionCompression = static_cast<btScalar>(p.suspension_damping_compression);
  tuning.m_suspensionDamping = static_cast<btScalar>(p.suspension_damping_relaxation);
  tuning.m_maxSuspensionTravelCm = static_cast<btScalar>(p.max_suspension_travel_m * 100.0);
  tuning.m_frictionSlip = static_cast<btScalar>(p.tire_friction);
  vehicle_ = std::make_unique<btRaycastVehicle>(tuning, chassis_.get(), raycaster_.get());
  vehicle_->setCoordinateSystem(1, 2, 0);  // right = y, up = z, forward = x

  // Mount the wheels so that, loaded by the static weight, their centres sit one radius above flat
  // ground: the spring (force = stiffness * compression * mass per wheel) then compresses by
  // g / (4 * stiffness).
  const double static_compression_m = gravity / (4.0 * p.suspension_stiffness);
  const double wheel_center_z = p.wheel_radius_m - p.center_of_mass_height_m;
  const double connection_z = wheel_center_z + (p.suspension_rest_length_m - static_compression_m);
  const btVector3 wheel_direction(0, 0, -1);
  const btVector3 wheel_axle(0, -1, 0);  // with this axle, positive engine force drives toward +x
  const double half_wheelbase = 0.5 * p.wheelbase_m, half_track = 0.5 * p.track_width_m;
  const std::array<Vec3, 4> connections = {Vec3(half_wheelbase, half_track, connection_z), Vec3(half_wheelbase, -half_track, connection_z),
                                           Vec3(-half_wheelbase, half_track, connection_z), Vec3(-half_wheelbase, -half_track, connection_z)};
  for (int wheel = 0; wheel < 4; ++wheel) {
    btWheelInfo& info_wheel = vehicle_->addWheel(ToBt(connections[static_cast<std::size_t>(wheel)]), wheel_direction, wheel_axle,
                                                 static_cast<btScalar>(p.suspension_rest_length_m),
                                                 static_cast<btScalar>(p.wheel_radius_m), tuning, /*isFrontWheel=*/wheel < 2);
    info_wheel.m_rollInfluence = static_cast<btScalar>(p.roll_influence);
  }

  control_action_ = std::make_unique<ControlAction>(*this);
  world_.dynamics().addAction(control_action_.get());
  world_.dynamics().addAction(vehicle_.get());
  vehicle_->resetSuspension();
  for (int wheel = 0; wheel < 4; ++wheel) vehicle_->updateWheelTransform(wheel, false);
}

RaycastVehicle::~RaycastVehicle() {
  world_.dynamics().removeAction(vehicle_.get());
  world_.dynamics().removeAction(control_action_.get());
  world_.dynamics().removeRigidBody(chassis_.get());
}

void RaycastVehicle::SetControls(const VehicleControls& controls) { controls_ = controls; }

VehicleState RaycastVehicle::State() const {
  VehicleState state;
  state.T_world_chassis = ToEigen(chassis_->getWorldTransform());
  const Eigen::Vector3d forward = state.T_world_chassis.linear().col(0);
  const double yaw = std::atan2(forward.y(), forward.x());
  state.pose = {state.T_world_chassis.translation().head<2>(), yaw};
  state.rear_axle = {state.pose.position_m - 0.5 * params_.wheelbase_m * HeadingVector(yaw), yaw};
  state.speed_mps = ToEigen(chassis_->getLinearVelocity()).dot(forward);
  state.yaw_rate_radps = chassis_->getAngularVelocity().z();
  state.steering_rad = steering_rad_;
  return state;
}

Eigen::Isometry3d RaycastVehicle::T_world_lidar() const {
  Eigen::Isometry3d T_chassis_lidar = Eigen::Isometry3d::Identity();
  T_chassis_lidar.translation() = Vec3(params_.lidar_forward_m, 0.0, params_.lidar_height_m - params_.center_of_mass_height_m);
  return ToEigen(chassis_->getWorldTransform()) * T_chassis_lidar;
}

Eigen::Isometry3d RaycastVehicle::T_world_wheel(int wheel) const {
  return ToEigen(vehicle_->getWheelInfo(wheel).m_worldTransform);
}

bool RaycastVehicle::WheelInContact(int wheel) const { return vehicle_->getWheelInfo(wheel).m_raycastInfo.m_isInContact; }

}  // namespace fpas::vehicles
