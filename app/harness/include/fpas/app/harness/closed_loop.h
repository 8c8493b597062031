#pragma once
// The one multirate loop every closed loop runs on (fpas drive, fpas run): physics at its fixed
// step, the controller at control_rate_hz, the LiDAR at its scan rate, all on simulated time.
// Each physics step, in this order:
//
//   control step:  Sense(state)    odometry, trajectory, exits such as leaving the world
//   scan step:     OnScan()        LiDAR -> map -> planner (fpas run), or just the scan (drive)
//   control step:  Act(state, dt)  follower -> speed controller -> vehicle controls
//   every step:    AfterAct()      frames, stall and budget checks
//   then           SimRig::Step()
//
// Any of them returning false ends the loop before the next physics step.

#include "fpas/app/harness/sim_rig.h"
#include "fpas/vehicles/raycast_vehicle.h"

namespace fpas::app {

class LoopController {
 public:
  virtual ~LoopController() = default;
  virtual bool Sense(const vehicles::VehicleState& state) = 0;
  virtual bool OnScan() = 0;
  virtual bool Act(const vehicles::VehicleState& state, double control_dt_s) = 0;
  virtual bool AfterAct() = 0;
};

struct LoopRates {
  int control_steps = 1;  ///< physics steps per control period
  int scan_steps = 0;     ///< physics steps per scan; 0: no scans
};

/// Integer number of physics steps per period of `rate_hz`; throws InputError naming the field if
/// the rate does not divide the physics rate.
int StepsPerPeriod(double physics_step_s, double rate_hz, const char* field);

/// Runs until a controller call returns false.
void RunClosedLoop(SimRig& rig, const LoopRates& rates, LoopController& controller);

/// The vehicle's controls from a follower command, through the speed controller.
void ApplyFollowerCommand(SimRig& rig, vehicles::SpeedController& speed_controller, const vehicles::FollowerCommand& command,
                          double current_speed_mps, double max_steering_rad, double control_dt_s);

}  // namespace fpas::app
