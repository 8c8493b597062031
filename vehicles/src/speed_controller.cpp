#include "fpas/vehicles/speed_controller.h"

#include <algorithm>
#include <cmath>

namespace fpas::vehicles {

DriveCommand SpeedController::Update(double target_mps, double measured_mps, double dt_s) {
  const SpeedControllerOptions& o = options_;
  const bool stop = std::abs(target_mps) < o.stop_command_mps;
  const bool wrong_direction = !stop && measured_mps * target_mps < 0.0 && std::abs(measured_mps) > o.standstill_mps;
  if (stop || wrong_direction) {
    // Brake to a standstill; hold at least half brake once standing so slopes cannot roll us.
    integral_ = 0.0;
    return {0.0, std::clamp(0.5 + o.brake_per_mps * std::abs(measured_mps), 0.0, 1.0)};
  }
  const double error = target_mps - measured_mps;
  // Conditional integration: the plant (throttle -> acceleration) is an integrator already, so an
  // integral that fills up during acceleration only makes the speed overshoot. Integrate near the
  // set point only, where the integral's job is to cancel rolling resistance and slopes.
  if (std::abs(error) < o.integrate_below_error_mps) {
    integral_ = std::clamp(integral_ + o.ki_per_m * error * dt_s, -o.integral_limit, o.integral_limit);
  }
  return {std::clamp(o.kp_per_mps * error + integral_, -1.0, 1.0), 0.0};
}

}  // namespace fpas::vehicles
