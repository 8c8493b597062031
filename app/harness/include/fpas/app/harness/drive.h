#pragma once
// `fpas drive`: the vehicle follows a given path in a world with the LiDAR running; no planner.
// The same simulation rig (physics, vehicle, LiDAR, follower, contact monitor) the planner
// episodes use, so what it measures (tracking error, real-time factor) carries over.

#include <vector>

#include "fpas/common/path.h"
#include "fpas/sim/contact_monitor.h"
#include "fpas/sim/lidar.h"
#include "fpas/sim/physics_world.h"
#include "fpas/app/harness/sim_rig.h"
#include "fpas/vehicles/pure_pursuit.h"
#include "fpas/vehicles/raycast_vehicle.h"
#include "fpas/vehicles/speed_controller.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::app {

struct DriveOptions : RigOptions {
  bool lidar_enabled = true;
  /// Sim-time budget; 0 picks 3 x (path length / cruise speed) + 30 s.
  double max_sim_time_s = 0.0;
  /// End the run when the follower reports "stuck".
  bool stop_when_stuck = true;
};

struct TrajectorySample {
  double time_s = 0.0;
  Vec3 position_m = Vec3::Zero();  ///< chassis centre of mass
  double yaw_rad = 0.0;
  double speed_mps = 0.0;  ///< signed
};

struct DriveResult {
  bool reached_end = false;
  bool stuck = false;
  bool timed_out = false;
  double travel_distance_m = 0.0;
  double max_cross_track_error_m = 0.0;
  double rms_cross_track_error_m = 0.0;
  std::vector<sim::ContactEvent> collisions;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;  ///< sim time / wall time
  int lidar_scans = 0;
  int rays_per_scan = 0;
  double lidar_scan_ms_median = 0.0;
  std::vector<TrajectorySample> trajectory;  ///< at the control rate
};

DriveResult RunDrive(const worlds::WorldSpec& world, const Path2& path, const DriveOptions& options);

}  // namespace fpas::app
