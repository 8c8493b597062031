#pragma once
// The physical description of a car-like ground robot driven as a Bullet btRaycastVehicle.

#include "fpas/common/fields.h"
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

  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"name", "preset name"}, name);
    v(FieldInfo{"mass_kg", "total mass (kg)", 0.0}, mass_kg);
    v(FieldInfo{"body_length_m", "chassis box length (m)", 0.0}, body_length_m);
    v(FieldInfo{"body_width_m", "chassis box width (m)", 0.0}, body_width_m);
    v(FieldInfo{"body_height_m", "chassis box height (m)", 0.0}, body_height_m);
    v(FieldInfo{"ground_clearance_m", "Height of the body's underside above flat ground at rest.", 0.0}, ground_clearance_m);
    v(FieldInfo{"center_of_mass_height_m", "Height of the centre of mass above flat ground at rest (below the box centre, for stability).", 0.0}, center_of_mass_height_m);
    v(FieldInfo{"wheelbase_m", "front to rear axle distance (m)", 0.0}, wheelbase_m);
    v(FieldInfo{"track_width_m", "left to right wheel distance (m)", 0.0}, track_width_m);
    v(FieldInfo{"wheel_radius_m", "wheel radius (m)", 0.0}, wheel_radius_m);
    v(FieldInfo{"wheel_width_m", "wheel width (m, drawn only: wheels are rays)", 0.0}, wheel_width_m);
    v(FieldInfo{"suspension_rest_length_m", "suspension rest length (m)", 0.0}, suspension_rest_length_m);
    v(FieldInfo{"suspension_stiffness", "suspension stiffness (Bullet, per unit of sprung mass)", 0.0}, suspension_stiffness);
    v(FieldInfo{"suspension_damping_compression", "damping while compressing (Bullet units)", 0.0}, suspension_damping_compression);
    v(FieldInfo{"suspension_damping_relaxation", "damping while extending (Bullet units)", 0.0}, suspension_damping_relaxation);
    v(FieldInfo{"max_suspension_travel_m", "maximum suspension travel (m)", 0.0}, max_suspension_travel_m);
    v(FieldInfo{"tire_friction", "Tyre friction coefficient (Bullet's frictionSlip).", 0.0}, tire_friction);
    v(FieldInfo{"roll_influence", "Scales the roll torque of side forces; < 1 keeps a small, high-grip robot from tipping.", 0.0}, roll_influence);
    v(FieldInfo{"max_steering_rad", "front wheel steering lock (rad; 30 deg)", 0.0}, max_steering_rad);
    v(FieldInfo{"steering_rate_radps", "steering servo slew rate (rad/s)", 0.0}, steering_rate_radps);
    v(FieldInfo{"max_drive_force_n", "drive force at full throttle, total over the four driven wheels (N)", 0.0}, max_drive_force_n);
    v(FieldInfo{"max_brake_force_n", "brake force at full brake, total over the four wheels (N)", 0.0}, max_brake_force_n);
    v(FieldInfo{"rolling_resistance_n", "always-on rolling resistance, total (N): an unpowered vehicle coasts to a stop", 0.0}, rolling_resistance_n);
    v(FieldInfo{"max_speed_mps", "forward speed limit (m/s)", 0.0}, max_speed_mps);
    v(FieldInfo{"max_reverse_speed_mps", "reverse speed limit (m/s)", 0.0}, max_reverse_speed_mps);
    v(FieldInfo{"lidar_height_m", "LiDAR height above flat ground at rest (m)", 0.0}, lidar_height_m);
    v(FieldInfo{"lidar_forward_m", "LiDAR position ahead of the centre of mass (m)"}, lidar_forward_m);
  }
};

/// Named presets. Throws InputError listing the valid names for an unknown one.
VehicleParams VehiclePreset(const std::string& name);

/// Throws InputError naming the field if the parameters are physically meaningless.
void ValidateVehicleParams(const VehicleParams& params);

}  // namespace fpas::vehicles
