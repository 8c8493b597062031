#include "fpas/app/harness/sim_rig.h"

namespace fpas::app {

vehicles::PurePursuitOptions FollowerFor(const vehicles::PurePursuitOptions& follower, const vehicles::VehicleParams& vehicle) {
  vehicles::PurePursuitOptions options = follower;
  options.wheelbase_m = vehicle.wheelbase_m;
  options.max_steering_rad = vehicle.max_steering_rad;
  return options;
}

SimRig::SimRig(const worlds::WorldSpec& world, const SimRigOptions& options) {
  physics_ = std::make_unique<sim::PhysicsWorld>(world, options.physics);
  vehicle_ = std::make_unique<vehicles::RaycastVehicle>(*physics_, options.vehicle, world.start);
  if (options.lidar) lidar_ = std::make_unique<sim::RayCastLidar>(physics_->geometry(), *options.lidar);
  contacts_ = std::make_unique<sim::ContactMonitor>(*physics_, vehicle_->chassis());
}

void SimRig::Step() {
  physics_->Step();
  contacts_->Update();
}

}  // namespace fpas::app
