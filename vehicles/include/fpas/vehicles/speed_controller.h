#pragma once
// Tracks a commanded signed speed with throttle and brake: PI on the speed error, the brake to
// stop or to change direction.

#include "fpas/common/fields.h"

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
  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"kp_per_mps", "throttle per m/s of speed error", 0.0}, kp_per_mps);
    v(FieldInfo{"ki_per_m", "throttle per metre of integrated speed error", 0.0}, ki_per_m);
    v(FieldInfo{"integrate_below_error_mps", "The integral only runs while the error is smaller than this (no wind-up while accelerating).", 0.0}, integrate_below_error_mps);
    v(FieldInfo{"integral_limit", "bound on the integral term (throttle units)", 0.0}, integral_limit);
    v(FieldInfo{"stop_command_mps", "Commands slower than this mean \"stop\": the brakes are applied and held.", 0.0}, stop_command_mps);
    v(FieldInfo{"standstill_mps", "Below this measured speed the vehicle counts as standing (direction changes allowed).", 0.0}, standstill_mps);
    v(FieldInfo{"brake_per_mps", "brake fraction per m/s of speed to shed", 0.0}, brake_per_mps);
  }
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
