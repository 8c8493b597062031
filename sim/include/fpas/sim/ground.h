#pragma once
// Where the ground is under a point of a world: a vertical ray through every static part (the
// terrain and the meshes), not the terrain's height grid, so a vehicle spawns on a mesh's floor
// (a tunnel, a garage deck) rather than inside it.

#include <optional>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/sim/physics_world.h"

namespace fpas::sim {

/// Heights (m) of every static surface a vertical line through xy crosses, highest first (the
/// line runs from above the highest static part to below the lowest); surfaces within 1 mm of
/// each other count once (a ray through a shared edge hits both triangles).
std::vector<double> SurfaceHeightsAt(const PhysicsWorld& world, const Vec2& xy);

/// The ground under xy: the lowest surface with at least headroom_m free above it up to the next
/// surface (a tunnel's floor under its roof, the terrain under open sky; a floor mesh a few
/// centimetres above or below the terrain wins over it, whichever is on top). With near_z, the
/// such surface nearest to near_z instead. nullopt when no surface has the headroom.
std::optional<double> GroundHeightAt(const PhysicsWorld& world, const Vec2& xy, double headroom_m,
                                     std::optional<double> near_z = std::nullopt);

}  // namespace fpas::sim
