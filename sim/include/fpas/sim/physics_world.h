#pragma once
// A Bullet dynamics world built from a WorldSpec and stepped at a fixed rate on simulated time.
// Nothing here reads the wall clock: a run is a pure function of its inputs and seeds.

#include "fpas/common/fields.h"
#include <cstdint>
#include <memory>
#include <vector>

#include "fpas/sim/bullet.h"
#include "fpas/sim/static_geometry.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::sim {

struct PhysicsOptions {
  /// Fixed physics step. btRaycastVehicle is stable and accurate at 200 Hz.
  double step_s = 1.0 / 200.0;
  /// Gravity along -z.
  double gravity_mps2 = 9.81;
  /// Friction of the terrain and obstacle surfaces (chassis contacts; the wheels use their own).
  double surface_friction = 0.8;

  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"step_s", "fixed physics step (s; 200 Hz)", 1e-5, 0.1}, step_s);
    v(FieldInfo{"gravity_mps2", "gravity along -z (m/s^2)", 0.0}, gravity_mps2);
    v(FieldInfo{"surface_friction", "Friction of the terrain and obstacle surfaces (chassis contacts; the wheels use their own).", 0.0}, surface_friction);
  }
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const worlds::WorldSpec& world, const PhysicsOptions& options = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Advances the world by exactly one fixed step.
  void Step();

  /// Simulated time: step count times the step (no accumulated rounding).
  double time_s() const { return static_cast<double>(step_count_) * options_.step_s; }
  std::int64_t step_count() const { return step_count_; }
  double step_s() const { return options_.step_s; }

  btDiscreteDynamicsWorld& dynamics() { return *dynamics_; }
  const btDiscreteDynamicsWorld& dynamics() const { return *dynamics_; }
  const StaticGeometry& geometry() const { return *geometry_; }
  const worlds::WorldSpec& spec() const { return spec_; }
  const PhysicsOptions& options() const { return options_; }

 private:
  worlds::WorldSpec spec_;
  PhysicsOptions options_;
  std::unique_ptr<StaticGeometry> geometry_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::vector<std::unique_ptr<btCollisionObject>> static_objects_;
  std::int64_t step_count_ = 0;
};

}  // namespace fpas::sim
