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

/// A unit cube as a triangle mesh (12 triangles), for mesh-instance tests.
inline std::shared_ptr<worlds::TriangleMesh> CubeMesh() {
  auto mesh = std::make_shared<worlds::TriangleMesh>();
  mesh->source = "cube (test)";
  for (int i = 0; i < 8; ++i) mesh->vertices_m.emplace_back(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f);
  mesh->triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                     {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

}  // namespace fpas::testing
