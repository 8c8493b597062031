#pragma once
// The physical description of a car-like ground robot driven as a Bullet btRaycastVehicle.

#include <string>

namespace fpas::vehicles {

/// Defaults are the "rover" preset: a small four-wheel, front-steered, four-wheel-drive robot
/// sized like the AEDE / paper ground vehicle (0.6 x 0.6 m wheel footprint, sensor at 0.75 m).
/// Why each value: docs/simulation.md.
struct VehicleParams {
  std::string name = "rover";

  // Body. The chassis box covers the whole footprint including the wheels, because the wheels
  // are rays: only the chassis can touch an obstacle.
  double mass_kg = 30.0;
  double body_length_m = 0.8;
  double body_width_m = 0.6;
  double body_height_m = 0.3;
  /// Height of the body's underside above flat ground at rest.
  double ground_clearance_m = 0.12;
  /// Height of the centre of mass above flat ground at rest (below the box centre, for stability).
  double center_of_mass_height_m = 0.2;

  // Wheels and suspension (btRaycastVehicle tuning; stiffness and damping are per unit of chassis
  // mass, as Bullet defines them).
  double wheelbase_m = 0.6;
  double track_width_m = 0.5;
  double wheel_radius_m = 0.12;
  double wheel_width_m = 0.08;
  double suspension_rest_length_m = 0.15;
  double suspension_stiffness = 60.0;
  double suspension_damping_compression = 2.5;
  double suspension_damping_relaxation = 4.0;
  double max_suspension_travel_m = 0.08;
  /// Tyre friction coefficient (Bullet's frictionSlip).
  double tire_friction = 1.5;
  /// Scales the roll torque of side forces; < 1 keeps a small, high-grip robot from tipping.
  double roll_influence = 0.2;

  // Actuation.
  double max_steering_rad = 0.5236;  // 30 deg
  double steering_rate_radps = 3.0;   ///< steering servo slew rate
  double max_drive_force_n = 150.0;   ///< total over the four driven wheels
  double max_brake_force_n = 300.0;   ///< total over the four wheels
  /// Always-on rolling resistance (total), so an unpowered vehicle coasts to a stop.
  double rolling_resistance_n = 6.0;
  double max_speed_mps = 3.0;
  double max_reverse_speed_mps = 1.5;

  // Sensor mount.
  double lidar_height_m = 0.75;  ///< above flat ground at rest
  double lidar_forward_m = 0.0;  ///< ahead of the centre of mass

  /// Turning radius of the rear-axle centre at full steering lock.
  double MinTurningRadius() const;
  /// Radius of the circle around the body centre that covers the footprint.
  double FootprintRadius() const;
};

/// Named presets. Throws InputError listing the valid names for an unknown one.
VehicleParams VehiclePreset(const std::string& name);

/// Throws InputError naming the field if the parameters are physically meaningless.
void ValidateVehicleParams(const VehicleParams& params);

}  // namespace fpas::vehicles
