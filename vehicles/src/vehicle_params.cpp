#include "fpas/vehicles/vehicle_params.h"

#include <cmath>

#include "fpas/common/error.h"

namespace fpas::vehicles {

double VehicleParams::MinTurningRadius() const { return wheelbase_m / std::tan(max_steering_rad); }

double VehicleParams::FootprintRadius() const { return 0.5 * std::hypot(body_length_m, body_width_m); }

VehicleParams VehiclePreset(const std::string& name) {
  if (name == "rover") return VehicleParams{};
  throw InputError("unknown vehicle preset '" + name + "'; presets: rover");
}

void ValidateVehicleParams(const VehicleParams& p) {
  auto require = [&](bool ok, const char* field, double value, const char* why) {
    if (!ok) throw InputError("vehicle '" + p.name + "': " + field + " = " + std::to_string(value) + ": " + why);
  };
  auto positive = [&](double value, const char* field) { require(value > 0.0 && std::isfinite(value), field, value, "must be positive"); };
  positive(p.mass_kg, "mass_kg");
  positive(p.body_length_m, "body_length_m");
  positive(p.body_width_m, "body_width_m");
  positive(p.body_height_m, "body_height_m");
  positive(p.wheelbase_m, "wheelbase_m");
  positive(p.track_width_m, "track_width_m");
  positive(p.wheel_radius_m, "wheel_radius_m");
  positive(p.suspension_rest_length_m, "suspension_rest_length_m");
  positive(p.suspension_stiffness, "suspension_stiffness");
  positive(p.tire_friction, "tire_friction");
  positive(p.steering_rate_radps, "steering_rate_radps");
  positive(p.max_drive_force_n, "max_drive_force_n");
  positive(p.max_brake_force_n, "max_brake_force_n");
  positive(p.max_speed_mps, "max_speed_mps");
  positive(p.max_reverse_speed_mps, "max_reverse_speed_mps");
  positive(p.lidar_height_m, "lidar_height_m");
  require(p.max_steering_rad > 0.0 && p.max_steering_rad < 1.4, "max_steering_rad", p.max_steering_rad, "must be in (0, 1.4)");
  require(p.wheelbase_m < p.body_length_m, "wheelbase_m", p.wheelbase_m, "wheels must lie under the body (wheelbase < body_length_m)");
  require(p.track_width_m + p.wheel_width_m <= p.body_width_m + 1e-9, "track_width_m", p.track_width_m,
          "wheels must lie under the body (track + wheel width <= body_width_m)");
  require(p.ground_clearance_m >= p.wheel_radius_m * 0.5 && p.ground_clearance_m < p.lidar_height_m, "ground_clearance_m",
          p.ground_clearance_m, "must be at least half the wheel radius and below the LiDAR");
  require(p.center_of_mass_height_m > p.wheel_radius_m - p.suspension_rest_length_m && p.center_of_mass_height_m < p.lidar_height_m,
          "center_of_mass_height_m", p.center_of_mass_height_m, "must lie between the axles' reach and the LiDAR");
  require(p.rolling_resistance_n >= 0.0, "rolling_resistance_n", p.rolling_resistance_n, "must be >= 0");
}

}  // namespace fpas::vehicles
