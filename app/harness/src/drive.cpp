#include "fpas/app/harness/drive.h"

#include <cmath>

#include "fpas/app/harness/sim_rig.h"
#include "fpas/common/error.h"
#include "fpas/common/stats.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app {

int StepsPerPeriod(double physics_step_s, double rate_hz, const char* field) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw InputError(std::string(field) + " = " + std::to_string(rate_hz) + ": must be positive");
  }
  const double steps = 1.0 / (rate_hz * physics_step_s);
  const long rounded = std::lround(steps);
  if (rounded < 1 || std::abs(steps - static_cast<double>(rounded)) > 1e-6) {
    throw InputError(std::string(field) + " = " + std::to_string(rate_hz) + " Hz must divide the physics rate of " +
                     std::to_string(1.0 / physics_step_s) + " Hz");
  }
  return static_cast<int>(rounded);
}

DriveResult RunDrive(const worlds::WorldSpec& world, const Path2& path, const DriveOptions& options) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!world.bounds.Contains(path[i])) {
      throw InputError("path waypoint " + std::to_string(i + 1) + " (" + std::to_string(path[i].x()) + ", " +
                       std::to_string(path[i].y()) + ") lies outside the bounds of world '" + world.name + "'");
    }
  }
  if (!(options.max_sim_time_s >= 0.0) || !std::isfinite(options.max_sim_time_s)) {
    throw InputError("max_sim_time_s = " + std::to_string(options.max_sim_time_s) + ": must be >= 0 (0 picks a budget)");
  }
  const int control_steps = StepsPerPeriod(options.physics.step_s, options.control_rate_hz, "control_rate_hz");
  const int lidar_steps = options.lidar_enabled ? StepsPerPeriod(options.physics.step_s, options.lidar.rate_hz, "lidar rate_hz") : 0;

  SimRigOptions rig_options{options.physics, options.vehicle, std::nullopt};
  if (options.lidar_enabled) rig_options.lidar = options.lidar;
  SimRig rig(world, rig_options);

  const vehicles::PurePursuitOptions follower_options = FollowerFor(options.follower, options.vehicle);
  vehicles::PurePursuit follower(follower_options);
  follower.SetPath(path);
  vehicles::SpeedController speed_controller(options.speed_controller);

  const double max_sim_time_s = options.max_sim_time_s > 0.0
                                    ? options.max_sim_time_s
                                    : 3.0 * PathLength(path) / follower_options.cruise_speed_mps + 30.0;
  const double control_dt_s = control_steps * options.physics.step_s;

  DriveResult result;
  std::vector<double> cross_track_m;
  std::vector<double> scan_ms;
  Vec3 last_position = rig.vehicle().State().T_world_chassis.translation();
  const Stopwatch wall;

  for (std::int64_t step = 0;; ++step) {
    if (lidar_steps > 0 && step % lidar_steps == 0) {
      const Stopwatch scan_timer;
      const PointScan scan = rig.lidar()->Scan(rig.vehicle().T_world_lidar(), rig.time_s());
      scan_ms.push_back(scan_timer.ElapsedMilliseconds());
      result.rays_per_scan = static_cast<int>(scan.size());
    }
    if (step % control_steps == 0) {
      const vehicles::VehicleState state = rig.vehicle().State();
      const Vec3 position = state.T_world_chassis.translation();
      result.travel_distance_m += (position - last_position).norm();
      last_position = position;
      result.trajectory.push_back({rig.time_s(), position, state.pose.yaw_rad, state.speed_mps});

      const vehicles::FollowerCommand command = follower.Update(state.rear_axle, state.speed_mps, rig.time_s());
      const vehicles::FollowerStatus& status = follower.status();
      if (!status.reached_end) cross_track_m.push_back(status.cross_track_error_m);
      const vehicles::DriveCommand drive = speed_controller.Update(command.speed_mps, state.speed_mps, control_dt_s);
      rig.vehicle().SetControls({drive.throttle, drive.brake, command.steering_rad / options.vehicle.max_steering_rad});

      if (status.reached_end && std::abs(state.speed_mps) < 0.05) {
        result.reached_end = true;
        break;
      }
      if (status.stuck && options.stop_when_stuck) {
        result.stuck = true;
        break;
      }
      if (rig.time_s() >= max_sim_time_s) {
        result.timed_out = true;
        break;
      }
    }
    rig.Step();
  }

  result.wall_time_s = wall.ElapsedSeconds();
  result.sim_time_s = rig.time_s();
  result.real_time_factor = result.wall_time_s > 0.0 ? result.sim_time_s / result.wall_time_s : 0.0;
  result.max_cross_track_error_m = MaxAbs(cross_track_m);
  result.rms_cross_track_error_m = Rms(cross_track_m);
  result.collisions = rig.contacts().events();
  result.lidar_scans = static_cast<int>(scan_ms.size());
  result.lidar_scan_ms_median = Median(scan_ms);
  return result;
}

}  // namespace fpas::app
