#include "fpas/app/harness/sim_rig.h"

#include <sstream>

#include "fpas/common/error.h"

namespace fpas::app {

vehicles::PurePursuitOptions FollowerFor(const vehicles::PurePursuitOptions& follower, const vehicles::VehicleParams& vehicle) {
  // A faster command than the vehicle can go would be clamped without a word; refuse it.
  if (follower.cruise_speed_mps > vehicle.max_speed_mps || follower.reverse_speed_mps > vehicle.max_reverse_speed_mps) {
    std::ostringstream message;
    message << "follower.cruise_speed_mps (--speed) " << follower.cruise_speed_mps << " m/s and follower.reverse_speed_mps "
            << follower.reverse_speed_mps << " m/s must not exceed vehicle '" << vehicle.name << "': max_speed_mps "
            << vehicle.max_speed_mps << " m/s and max_reverse_speed_mps " << vehicle.max_reverse_speed_mps << " m/s";
    throw InputError(message.str());
  }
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
