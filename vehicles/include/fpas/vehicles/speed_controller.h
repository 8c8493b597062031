#pragma once
// Tracks a commanded signed speed with throttle and brake: PI on the speed error, the brake to
// stop or to change direction.

namespace fpas::vehicles {

struct SpeedControllerOptions {
  double kp_per_mps = 0.5;        ///< throttle per m/s of speed error
  double ki_per_m = 0.5;          ///< throttle per metre of integrated speed error
  /// The integral only runs while the error is smaller than this (no wind-up while accelerating).
  double integrate_below_error_mps = 0.15;
  double integral_limit = 0.5;    ///< bound on the integral term (throttle units)
  /// Commands slower than this mean "stop": the brakes are applied and held.
  double stop_command_mps = 0.02;
  /// Below this measured speed the vehicle counts as standing (direction changes allowed).
  double standstill_mps = 0.05;
  double brake_per_mps = 1.0;     ///< brake fraction per m/s of speed to shed
};

struct DriveCommand {
  double throttle = 0.0;  ///< [-1, 1]
  double brake = 0.0;     ///< [0, 1]
};

class SpeedController {
 public:
  explicit SpeedController(const SpeedControllerOptions& options = {}) : options_(options) {}
  void Reset() { integral_ = 0.0; }
  DriveCommand Update(double target_mps, double measured_mps, double dt_s);

 private:
  SpeedControllerOptions options_;
  double integral_ = 0.0;
};

}  // namespace fpas::vehicles
