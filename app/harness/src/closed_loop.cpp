#include "fpas/app/harness/closed_loop.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "fpas/common/error.h"
#include "fpas/vehicles/speed_controller.h"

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

void RunClosedLoop(SimRig& rig, const LoopRates& rates, LoopController& controller) {
  const double control_dt_s = rates.control_steps * rig.physics().step_s();
  for (std::int64_t step = 0;; ++step) {
    const bool control = step % rates.control_steps == 0;
    if (control && !controller.Sense(rig.vehicle().State())) return;
    if (rates.scan_steps > 0 && step % rates.scan_steps == 0 && !controller.OnScan()) return;
    if (control && !controller.Act(rig.vehicle().State(), control_dt_s)) return;
    if (!controller.AfterAct()) return;
    rig.Step();
  }
}

void ApplyFollowerCommand(SimRig& rig, vehicles::SpeedController& speed_controller, const vehicles::FollowerCommand& command,
                          double current_speed_mps, double max_steering_rad, double control_dt_s) {
  const vehicles::DriveCommand drive = speed_controller.Update(command.speed_mps, current_speed_mps, control_dt_s);
  rig.vehicle().SetControls({drive.throttle, drive.brake, command.steering_rad / max_steering_rad});
}

}  // namespace fpas::app
