#pragma once
// Watches one body (the vehicle chassis) for contacts and measures its clearance.
//
// Contacts: touching anything is a collision, the terrain included (the chassis box must never
// touch the ground: the wheels are rays and never count, so a chassis-terrain contact is a body
// that bottomed out or rolled over). A collision is counted once when it starts and lasts until
// the chassis has separated from that part; contact_time_s() sums the steps with any contact.
//
// Clearance: every clearance_period_steps physics steps, the smallest true distance from the
// chassis to any obstacle (every static part but the terrain; a mesh floor counts), from
// Bullet's closest-point queries (ClearanceProbe), capped at clearance_cap_m.

#include <cstdint>
#include <string>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/sim/clearance_probe.h"
#include "fpas/sim/physics_world.h"

namespace fpas::sim {

struct ContactEvent {
  double start_time_s = 0.0;
  double end_time_s = -1.0;  ///< -1 while still in contact
  std::string obstacle_name;
  Vec3 position_world = Vec3::Zero();  ///< first contact point on the chassis
};

struct ContactMonitorOptions {
  /// Contact points closer than this count (Bullet keeps points slightly apart, within its
  /// contact breaking threshold of 2 cm, that do not touch).
  double penetration_threshold_m = 0.005;
  /// Clearance beyond this is reported as this (a closest-point query costs more the farther it looks).
  double clearance_cap_m = 2.0;
  /// Physics steps between clearance queries: 10 at 200 Hz is 20 Hz, 10 cm of travel at 2 m/s
  /// (docs/simulation.md); 0 disables the queries (clearance stays at the cap).
  int clearance_period_steps = 10;
};

class ContactMonitor {
 public:
  ContactMonitor(PhysicsWorld& world, const btCollisionObject& watched_body, const ContactMonitorOptions& options = {});

  /// Reads the contact manifolds of the step that just ran; measures the clearance when due.
  void Update();

  int collision_count() const { return static_cast<int>(events_.size()); }
  const std::vector<ContactEvent>& events() const { return events_; }
  bool in_contact() const { return !open_events_.empty(); }
  /// Simulated time with the chassis touching anything (sum of the steps that ended in contact).
  double contact_time_s() const { return static_cast<double>(contact_steps_) * world_.step_s(); }
  /// The last measured clearance (m): 0 while touching an obstacle, the cap when none is nearer.
  double clearance_m() const { return clearance_m_; }
  /// The smallest clearance measured so far.
  double min_clearance_m() const { return min_clearance_m_; }
  std::int64_t clearance_queries() const { return clearance_queries_; }
  double clearance_cap_m() const { return options_.clearance_cap_m; }

 private:
  void MeasureClearance();

  PhysicsWorld& world_;
  const btCollisionObject& watched_;
  ContactMonitorOptions options_;
  ClearanceProbe probe_;
  std::vector<ContactEvent> events_;
  std::vector<std::pair<int, std::size_t>> open_events_;  // (part index, event index)
  std::int64_t contact_steps_ = 0;  // (a count, so the time is as exact as the clock's)
  double clearance_m_;
  double min_clearance_m_;
  std::int64_t clearance_queries_ = 0;
};

}  // namespace fpas::sim
