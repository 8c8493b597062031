#include "fpas/sim/contact_monitor.h"

#include <algorithm>

namespace fpas::sim {

ContactMonitor::ContactMonitor(PhysicsWorld& world, const btCollisionObject& watched_body,
                               double penetration_threshold_m)
    : world_(world), watched_(watched_body), threshold_m_(penetration_threshold_m) {}

void ContactMonitor::Update() {
  const double now_s = world_.time_s();
  std::vector<std::pair<int, Vec3>> touching;  // obstacle index, contact point
  btDispatcher& dispatcher = *world_.dynamics().getDispatcher();
  const int manifold_count = dispatcher.getNumManifolds();
  for (int m = 0; m < manifold_count; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const btCollisionObject* other = a == &watched_ ? b : (b == &watched_ ? a : nullptr);
    if (other == nullptr || other->getUserIndex() != static_cast<int>(BodyKind::kObstacle)) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() <= threshold_m_) {
        const btVector3& on_watched = a == &watched_ ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
        touching.emplace_back(other->getUserIndex2(), ToEigen(on_watched));
        break;
      }
    }
  }
  // Close events whose obstacle is no longer touched.
  std::erase_if(open_events_, [&](const std::pair<int, std::size_t>& open) {
    const bool still = std::any_of(touching.begin(), touching.end(), [&](const auto& t) { return t.first == open.first; });
    if (!still) events_[open.second].end_time_s = now_s;
    return !still;
  });
  // Open events for newly touched obstacles.
  for (const auto& [obstacle, point] : touching) {
    const bool open = std::any_of(open_events_.begin(), open_events_.end(), [&](const auto& o) { return o.first == obstacle; });
    if (open) continue;
    events_.push_back({now_s, -1.0, world_.geometry().ObstacleName(obstacle), point});
    open_events_.emplace_back(obstacle, events_.size() - 1);
  }
}

}  // namespace fpas::sim
