#pragma once
// Small hand-made worlds for the simulation tests.

#include "fpas/worlds/registry.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::testing {

/// The flat world plus an axis-aligned box given by its x-y-z minimum and maximum corners.
inline void AddBox(worlds::WorldSpec& world, const Vec3& min_m, const Vec3& max_m, const std::string& name) {
  worlds::BoxObstacle box;
  box.T_world_box.translation() = 0.5 * (min_m + max_m);
  box.half_extents_m = 0.5 * (max_m - min_m);
  box.name = name;
  world.boxes.push_back(box);
}

inline void AddCylinder(worlds::WorldSpec& world, const Vec2& center_m, double radius_m, double height_m,
                        const std::string& name) {
  world.cylinders.push_back({Vec3(center_m.x(), center_m.y(), 0.5 * height_m), radius_m, height_m, name});
}

}  // namespace fpas::testing
