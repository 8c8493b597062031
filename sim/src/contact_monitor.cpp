#include "fpas/sim/contact_monitor.h"

#include <algorithm>

namespace fpas::sim {

ContactMonitor::ContactMonitor(PhysicsWorld& world, const btCollisionObject& watched_body, const ContactMonitorOptions& options)
    : world_(world),
      watched_(watched_body),
      options_(options),
      probe_(world.dynamics(), watched_body, options.clearance_cap_m),
      clearance_m_(options.clearance_cap_m),
      min_clearance_m_(options.clearance_cap_m) {
  if (options_.clearance_period_steps > 0) MeasureClearance();  // where the body starts
}

void ContactMonitor::Update() {
  const double now_s = world_.time_s();
  std::vector<std::pair<int, Vec3>> touching;  // part index, contact point
  btDispatcher& dispatcher = *world_.dynamics().getDispatcher();
  const int manifold_count = dispatcher.getNumManifolds();
  for (int m = 0; m < manifold_count; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const btCollisionObject* other = a == &watched_ ? b : (b == &watched_ ? a : nullptr);
    if (other == nullptr) continue;
    // Every static part counts, the terrain too: only the chassis box has a shape (the wheels are
    // rays), and it must never touch the ground.
    const int kind = other->getUserIndex();
    if (kind != static_cast<int>(BodyKind::kObstacle) && kind != static_cast<int>(BodyKind::kTerrain)) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() <= options_.penetration_threshold_m) {
        const btVector3& on_watched = a == &watched_ ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
        touching.emplace_back(other->getUserIndex2(), ToEigen(on_watched));
        break;
      }
    }
  }
  if (!touching.empty()) ++contact_steps_;
  // Close events whose part is no longer touched.
  std::erase_if(open_events_, [&](const std::pair<int, std::size_t>& open) {
    const bool still = std::any_of(touching.begin(), touching.end(), [&](const auto& t) { return t.first == open.first; });
    if (!still) events_[open.second].end_time_s = now_s;
    return !still;
  });
  // Open events for newly touched parts.
  for (const auto& [part, point] : touching) {
    // A named copy: clang before 16 cannot capture a structured binding (the fuzz build uses clang 14).
    const int touched = part;
    const bool open = std::any_of(open_events_.begin(), open_events_.end(), [&](const auto& o) { return o.first == touched; });
    if (open) continue;
    events_.push_back({now_s, -1.0, world_.geometry().ObstacleName(part), point});
    open_events_.emplace_back(part, events_.size() - 1);
  }
  if (options_.clearance_period_steps > 0 && world_.step_count() % options_.clearance_period_steps == 0) MeasureClearance();
}

void ContactMonitor::MeasureClearance() {
  clearance_m_ = probe_.Measure().distance_m;
  min_clearance_m_ = std::min(min_clearance_m_, clearance_m_);
  ++clearance_queries_;
}

}  // namespace fpas::sim
