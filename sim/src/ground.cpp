#include "fpas/sim/ground.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fpas::sim {

std::vector<double> SurfaceHeightsAt(const PhysicsWorld& world, const Vec2& xy) {
  const btCollisionWorld& dynamics = world.dynamics();
  double z_low = std::numeric_limits<double>::infinity(), z_high = -z_low;
  const btCollisionObjectArray& objects = dynamics.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    if (!objects[i]->isStaticObject()) continue;
    btVector3 lo, hi;
    objects[i]->getCollisionShape()->getAabb(objects[i]->getWorldTransform(), lo, hi);
    z_low = std::min(z_low, static_cast<double>(lo.z()));
    z_high = std::max(z_high, static_cast<double>(hi.z()));
  }
  std::vector<double> heights;
  if (!(z_low <= z_high)) return heights;
  const btVector3 from = ToBt(Vec3(xy.x(), xy.y(), z_high + 1.0));
  const btVector3 to = ToBt(Vec3(xy.x(), xy.y(), z_low - 1.0));
  btCollisionWorld::AllHitsRayResultCallback callback(from, to);
  dynamics.rayTest(from, to, callback);
  for (int i = 0; i < callback.m_hitPointWorld.size(); ++i) {
    if (callback.m_collisionObjects[i]->isStaticObject()) heights.push_back(callback.m_hitPointWorld[i].z());
  }
  std::sort(heights.begin(), heights.end(), std::greater<>());
  // A ray through a shared edge hits both triangles: one surface.
  heights.erase(std::unique(heights.begin(), heights.end(), [](double a, double b) { return a - b < 1e-3; }), heights.end());
  return heights;
}

std::optional<double> GroundHeightAt(const PhysicsWorld& world, const Vec2& xy, double headroom_m,
                                     std::optional<double> near_z) {
  const std::vector<double> heights = SurfaceHeightsAt(world, xy);
  std::optional<double> ground;
  for (std::size_t i = 0; i < heights.size(); ++i) {
    const double above = i == 0 ? std::numeric_limits<double>::infinity() : heights[i - 1];
    if (above - heights[i] < headroom_m) continue;
    if (!near_z || !ground || std::abs(heights[i] - *near_z) < std::abs(*ground - *near_z)) ground = heights[i];
  }
  return ground;
}

}  // namespace fpas::sim
