#include "fpas/sim/clearance_probe.h"

#include <algorithm>
#include <cmath>

namespace fpas::sim {

namespace {

/// Distance between two axis-aligned boxes (0 when they overlap): a lower bound on the distance
/// between anything inside them.
double AabbDistance(const btVector3& min_a, const btVector3& max_a, const btVector3& min_b, const btVector3& max_b) {
  double squared = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::max({0.0, static_cast<double>(min_b[i] - max_a[i]), static_cast<double>(min_a[i] - max_b[i])});
    squared += gap * gap;
  }
  return std::sqrt(squared);
}

/// Collects the obstacles whose broadphase boxes overlap the query box.
struct CandidateCollector final : btBroadphaseAabbCallback {
  std::vector<btCollisionObject*> objects;
  const btCollisionObject* body = nullptr;
  bool process(const btBroadphaseProxy* proxy) override {
    auto* object = static_cast<btCollisionObject*>(proxy->m_clientObject);
    if (object != body && object->getUserIndex() == static_cast<int>(BodyKind::kObstacle)) objects.push_back(object);
    return true;
  }
};

/// The smallest distance over the closest-point pairs Bullet reports.
struct NearestPoint final : btCollisionWorld::ContactResultCallback {
  double distance_m;
  explicit NearestPoint(double cap_m) : distance_m(cap_m) { m_closestDistanceThreshold = static_cast<btScalar>(cap_m); }
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int, const btCollisionObjectWrapper*, int,
                           int) override {
    distance_m = std::min(distance_m, static_cast<double>(point.getDistance()));
    return 0;
  }
};

}  // namespace

ClearanceProbe::ClearanceProbe(btCollisionWorld& world, const btCollisionObject& body, double cap_m)
    : world_(world), body_(body), cap_m_(cap_m) {}

ClearanceResult ClearanceProbe::Measure() {
  btVector3 body_min, body_max;
  body_.getCollisionShape()->getAabb(body_.getWorldTransform(), body_min, body_max);
  const btVector3 grow(static_cast<btScalar>(cap_m_), static_cast<btScalar>(cap_m_), static_cast<btScalar>(cap_m_));
  CandidateCollector collector;
  collector.body = &body_;
  world_.getBroadphase()->aabbTest(body_min - grow, body_max + grow, collector);
  candidates_.clear();
  for (btCollisionObject* object : collector.objects) {
    btVector3 min, max;
    object->getCollisionShape()->getAabb(object->getWorldTransform(), min, max);
    const double lower_bound = AabbDistance(body_min, body_max, min, max);
    if (lower_bound < cap_m_) candidates_.push_back({lower_bound, object});
  }
  // Nearest box first (ties by part index, so the order never depends on the broadphase's).
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    if (a.aabb_distance_m != b.aabb_distance_m) return a.aabb_distance_m < b.aabb_distance_m;
    return a.object->getUserIndex2() < b.object->getUserIndex2();
  });
  ClearanceResult result{cap_m_, -1};
  auto* body = const_cast<btCollisionObject*>(&body_);  // contactPairTest only reads it
  for (const Candidate& candidate : candidates_) {
    if (candidate.aabb_distance_m >= result.distance_m) break;  // no nearer point in this or any later box
    NearestPoint nearest(result.distance_m);
    world_.contactPairTest(body, candidate.object, nearest);
    if (nearest.distance_m < result.distance_m) {
      result.distance_m = std::max(0.0, nearest.distance_m);
      result.part_index = candidate.object->getUserIndex2();
    }
  }
  return result;
}

}  // namespace fpas::sim
