#include "fpas/sim/physics_world.h"

namespace fpas::sim {

PhysicsWorld::PhysicsWorld(const worlds::WorldSpec& world, const PhysicsOptions& options)
    : spec_(world), options_(options) {
  worlds::ValidateWorldSpec(spec_);
  geometry_ = std::make_unique<StaticGeometry>(spec_);
  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  dynamics_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                         collision_config_.get());
  dynamics_->setGravity(btVector3(0, 0, static_cast<btScalar>(-options_.gravity_mps2)));
  geometry_->AddTo(*dynamics_, static_objects_);
  for (auto& object : static_objects_) {
    object->setFriction(static_cast<btScalar>(options_.surface_friction));
    // Static parts never move: keep Bullet from recomputing their bounding boxes every step.
    object->setActivationState(ISLAND_SLEEPING);
  }
  dynamics_->setForceUpdateAllAabbs(false);
  dynamics_->updateAabbs();
  broadphase_->optimize();
}

PhysicsWorld::~PhysicsWorld() {
  // Bodies and actions added by others (the vehicle) must be removed by their owners first.
  for (auto& object : static_objects_) dynamics_->removeCollisionObject(object.get());
}

void PhysicsWorld::Step() {
  // maxSubSteps = 0: exactly one internal step of exactly step_s, no interpolation.
  dynamics_->stepSimulation(static_cast<btScalar>(options_.step_s), 0);
  ++step_count_;
}

}  // namespace fpas::sim
