#pragma once
// The true distance from one body (the vehicle chassis) to the nearest obstacle, from Bullet's
// closest-point queries: btCollisionWorld::contactPairTest with a ContactResultCallback whose
// m_closestDistanceThreshold is the cap reports the pairs of closest points within that distance,
// btManifoldPoint::getDistance() > 0 being the separation. It works convex against concave
// (every obstacle here is a triangle mesh: boxes, cylinders and meshes alike).
//
// Candidates come from the broadphase (the body's bounding box grown by the cap) and are queried
// nearest bounding box first, stopping once a box is farther than the best distance found. Only
// parts marked BodyKind::kObstacle count: the terrain under the car is not an obstacle.
//
// A query reads the world and changes nothing in it (Bullet's temporary algorithms and manifolds
// are created and released again), so measuring never changes a run.

#include <vector>

#include "fpas/sim/bullet.h"

namespace fpas::sim {

struct ClearanceResult {
  double distance_m = 0.0;  ///< >= 0; the cap when no obstacle is within it; 0 when touching or penetrating
  int part_index = -1;      ///< user index 2 of the nearest obstacle; -1 when none within the cap
};

class ClearanceProbe {
 public:
  ClearanceProbe(btCollisionWorld& world, const btCollisionObject& body, double cap_m);

  ClearanceResult Measure();
  double cap_m() const { return cap_m_; }

 private:
  struct Candidate {
    double aabb_distance_m;
    btCollisionObject* object;
  };
  btCollisionWorld& world_;
  const btCollisionObject& body_;
  double cap_m_;
  std::vector<Candidate> candidates_;  // reused between queries
};

}  // namespace fpas::sim
