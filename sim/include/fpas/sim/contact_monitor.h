#pragma once
// Watches one body (the vehicle chassis) for contacts with obstacles. Touching the terrain is not
// a collision; touching anything else is. A collision is counted once when it starts and lasts
// until the chassis has separated from that obstacle.

#include <string>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/sim/physics_world.h"

namespace fpas::sim {

struct ContactEvent {
  double start_time_s = 0.0;
  double end_time_s = -1.0;  ///< -1 while still in contact
  std::string obstacle_name;
  Vec3 position_world = Vec3::Zero();  ///< first contact point on the chassis
};

class ContactMonitor {
 public:
  /// @param penetration_threshold_m contact points closer than this count (Bullet keeps points
  ///        slightly apart, within its contact breaking threshold, that do not touch).
  ContactMonitor(PhysicsWorld& world, const btCollisionObject& watched_body,
                 double penetration_threshold_m = 0.005);

  /// Reads the contact manifolds of the step that just ran.
  void Update();

  int collision_count() const { return static_cast<int>(events_.size()); }
  const std::vector<ContactEvent>& events() const { return events_; }
  bool in_contact() const { return !open_events_.empty(); }

 private:
  PhysicsWorld& world_;
  const btCollisionObject& watched_;
  double threshold_m_;
  std::vector<ContactEvent> events_;
  std::vector<std::pair<int, std::size_t>> open_events_;  // (obstacle index, event index)
};

}  // namespace fpas::sim
