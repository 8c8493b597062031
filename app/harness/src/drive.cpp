#include "fpas/app/harness/drive.h"

#include <cmath>

#include "fpas/app/harness/closed_loop.h"
#include "fpas/app/harness/sim_rig.h"
#include "fpas/common/error.h"
#include "fpas/common/stats.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app {

namespace {

/// fpas drive on the closed loop: the follower tracks the given path; the LiDAR only senses.
class DriveController final : public LoopController {
 public:
  DriveController(SimRig& rig, const Path2& path, const DriveOptions& options, double max_sim_time_s)
      : rig_(rig),
        options_(options),
        follower_(FollowerFor(options.follower, options.vehicle)),
        speed_controller_(options.speed_controller),
        max_sim_time_s_(max_sim_time_s),
        last_position_(rig.vehicle().State().T_world_chassis.translation()) {
    follower_.SetPath(path);
  }

  bool Sense(const vehicles::VehicleState& state) override {
    const Vec3 position = state.T_world_chassis.translation();
    result_.travel_distance_m += (position - last_position_).norm();
    last_position_ = position;
    result_.trajectory.push_back({rig_.time_s(), position, state.pose.yaw_rad, state.speed_mps});
    return true;
  }

  bool OnScan() override {
    const Stopwatch scan_timer;
    const PointScan scan = rig_.lidar()->Scan(rig_.vehicle().T_world_lidar(), rig_.time_s());
    scan_ms_.push_back(scan_timer.ElapsedMilliseconds());
    result_.rays_per_scan = static_cast<int>(scan.size());
    return true;
  }

  bool Act(const vehicles::VehicleState& state, double control_dt_s) override {
    const vehicles::FollowerCommand command = follower_.Update(state.rear_axle, state.speed_mps, rig_.time_s());
    const vehicles::FollowerStatus& status = follower_.status();
    if (!status.reached_end) cross_track_m_.push_back(status.cross_track_error_m);
    ApplyFollowerCommand(rig_, speed_controller_, command, state.speed_mps, options_.vehicle.max_steering_rad, control_dt_s);
    if (status.reached_end && std::abs(state.speed_mps) < 0.05) {
      result_.reached_end = true;
      return false;
    }
    if (status.stuck && options_.stop_when_stuck) {
      result_.stuck = true;
      return false;
    }
    if (rig_.time_s() >= max_sim_time_s_) {
      result_.timed_out = true;
      return false;
    }
    return true;
  }

  bool AfterAct() override { return true; }

  DriveResult Finish(double wall_time_s) {
    result_.wall_time_s = wall_time_s;
    result_.sim_time_s = rig_.time_s();
    result_.real_time_factor = result_.wall_time_s > 0.0 ? result_.sim_time_s / result_.wall_time_s : 0.0;
    result_.max_cross_track_error_m = MaxAbs(cross_track_m_);
    result_.rms_cross_track_error_m = Rms(cross_track_m_);
    result_.collisions = rig_.contacts().events();
    result_.lidar_scans = static_cast<int>(scan_ms_.size());
    result_.lidar_scan_ms_median = Median(scan_ms_);
    return std::move(result_);
  }

 private:
  SimRig& rig_;
  const DriveOptions& options_;
  vehicles::PurePursuit follower_;
  vehicles::SpeedController speed_controller_;
  double max_sim_time_s_;
  Vec3 last_position_;
  DriveResult result_;
  std::vector<double> cross_track_m_;
  std::vector<double> scan_ms_;
};

}  // namespace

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
  const int lidar_steps = options.lidar_enabled ? StepsPerPeriod(options.physics.step_s, options.lidar.rate_hz, "lidar.rate_hz") : 0;

  SimRigOptions rig_options{options.physics, options.vehicle, std::nullopt};
  if (options.lidar_enabled) rig_options.lidar = options.lidar;
  SimRig rig(world, rig_options);

  const double cruise_speed_mps = FollowerFor(options.follower, options.vehicle).cruise_speed_mps;
  const double max_sim_time_s =
      options.max_sim_time_s > 0.0 ? options.max_sim_time_s : 3.0 * PathLength(path) / cruise_speed_mps + 30.0;
  DriveController controller(rig, path, options, max_sim_time_s);
  const Stopwatch wall;
  RunClosedLoop(rig, {control_steps, lidar_steps}, controller);
  return controller.Finish(wall.ElapsedSeconds());
}

}  // namespace fpas::app
