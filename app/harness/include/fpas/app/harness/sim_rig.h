#pragma once
// The simulated robot in its world: Bullet physics, the raycast vehicle, the LiDAR and the contact
// monitor, stepped together on simulated time. Every closed loop (drive, planner episodes) runs on
// one of these.

#include <memory>
#include <optional>

#include "fpas/sim/contact_monitor.h"
#include "fpas/sim/lidar.h"
#include "fpas/sim/physics_world.h"
#include "fpas/vehicles/pure_pursuit.h"
#include "fpas/vehicles/raycast_vehicle.h"
#include "fpas/vehicles/speed_controller.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::app {

struct SimRigOptions {
  sim::PhysicsOptions physics;
  vehicles::VehicleParams vehicle;
  std::optional<sim::LidarOptions> lidar = sim::LidarOptions{};  ///< nullopt: no LiDAR
};

/// What every closed loop (fpas drive, fpas run) drives with: the physics, the vehicle, its
/// follower and speed controller, the LiDAR, and the control rate. DriveOptions and
/// EpisodeOptions extend it, so the two loops can never configure these differently.
struct RigOptions {
  sim::PhysicsOptions physics;
  vehicles::VehicleParams vehicle;
  vehicles::PurePursuitOptions follower;
  vehicles::SpeedControllerOptions speed_controller;
  sim::LidarOptions lidar;
  /// Follower and speed-controller rate; must divide the physics rate.
  double control_rate_hz = 50.0;

  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"control_rate_hz", "follower and speed-controller rate (Hz); divides the physics rate", 1.0, 1000.0},
      control_rate_hz);
    v.Section("physics", physics);
    v.Section("vehicle", vehicle);
    v.Section("follower", follower);
    v.Section("speed_controller", speed_controller);
    v.Section("lidar", lidar);
  }
};

/// The follower's options with the car geometry (wheelbase, steering lock) taken from the vehicle
/// it drives, so the two can never disagree.
vehicles::PurePursuitOptions FollowerFor(const vehicles::PurePursuitOptions& follower, const vehicles::VehicleParams& vehicle);

class SimRig {
 public:
  SimRig(const worlds::WorldSpec& world, const SimRigOptions& options);

  /// One physics step, then the contact monitor reads its contacts.
  void Step();
  double time_s() const { return physics_->time_s(); }

  sim::PhysicsWorld& physics() { return *physics_; }
  vehicles::RaycastVehicle& vehicle() { return *vehicle_; }
  const vehicles::RaycastVehicle& vehicle() const { return *vehicle_; }
  sim::RayCastLidar* lidar() { return lidar_.get(); }
  const sim::ContactMonitor& contacts() const { return *contacts_; }

 private:
  std::unique_ptr<sim::PhysicsWorld> physics_;
  std::unique_ptr<vehicles::RaycastVehicle> vehicle_;
  std::unique_ptr<sim::RayCastLidar> lidar_;
  std::unique_ptr<sim::ContactMonitor> contacts_;
};

}  // namespace fpas::app
