// The contact monitor and its clearance probe on hand-made geometry: a chassis-like box (the
// rover's 0.8 x 0.6 x 0.3 m body in a compound shape, offset as the vehicle's is) at known
// distances from a box obstacle and from a mesh obstacle, resting on a mesh floor and on the
// terrain, and driven into a wall with and without clearance queries (which must not change the run).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "../support/test_worlds.h"
#include "fpas/sim/clearance_probe.h"
#include "fpas/sim/contact_monitor.h"
#include "fpas/sim/physics_world.h"

namespace fpas::sim {
namespace {

constexpr double kHalfLength = 0.4, kHalfWidth = 0.3, kHalfHeight = 0.15;
constexpr double kBoxAboveOrigin = 0.07;  // the box centre above the body's origin (its centre of mass)

/// A dynamic body shaped like the rover's chassis, added to (and removed from) a physics world.
class ChassisBox {
 public:
  ChassisBox(PhysicsWorld& physics, const Vec3& box_center_m, double yaw_rad = 0.0) : physics_(physics) {
    compound_.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, static_cast<btScalar>(kBoxAboveOrigin))), &box_);
    btVector3 inertia;
    compound_.calculateLocalInertia(30.0f, inertia);
    btTransform T;
    T.setIdentity();
    T.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw_rad)));
    T.setOrigin(ToBt(Vec3(box_center_m - Vec3(0, 0, kBoxAboveOrigin))));
    state_ = std::make_unique<btDefaultMotionState>(T);
    body_ = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(30.0f, state_.get(), &compound_, inertia));
    body_->setActivationState(DISABLE_DEACTIVATION);
    body_->setUserIndex(static_cast<int>(BodyKind::kVehicle));
    physics_.dynamics().addRigidBody(body_.get());
  }
  ~ChassisBox() { physics_.dynamics().removeRigidBody(body_.get()); }
  btRigidBody& body() { return *body_; }

 private:
  PhysicsWorld& physics_;
  btBoxShape box_{btVector3(static_cast<btScalar>(kHalfLength), static_cast<btScalar>(kHalfWidth), static_cast<btScalar>(kHalfHeight))};
  btCompoundShape compound_;
  std::unique_ptr<btDefaultMotionState> state_;
  std::unique_ptr<btRigidBody> body_;
};

/// Flat ground with a 1 x 2 x 1 m box obstacle, x in [5, 6], and a 1 x 2 x 1 m cube mesh, x in [15, 16].
worlds::WorldSpec ObstacleWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddBox(world, Vec3(5, -1, 0), Vec3(6, 1, 1), "box");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(15.5, 0, 0.5);
  world.meshes.push_back({worlds::UnitCubeMesh(), T, Vec3(0.5, 1.0, 0.5), "cube mesh"});
  return world;
}

/// The box centre 0.12 m above the ground (the rover's ground clearance), its front face `gap_m`
/// short of x = face_x.
Vec3 FacingAt(double face_x, double gap_m) { return Vec3(face_x - gap_m - kHalfLength, 0, 0.12 + kHalfHeight); }

TEST(ClearanceProbe, KnownDistanceToABoxObstacle) {
  PhysicsWorld physics(ObstacleWorld());
  for (double gap : {0.01, 0.05, 0.3, 1.0, 1.9}) {
    ChassisBox chassis(physics, FacingAt(5.0, gap));
    ClearanceProbe probe(physics.dynamics(), chassis.body(), 2.0);
    const ClearanceResult r = probe.Measure();
    EXPECT_NEAR(r.distance_m, gap, 0.003) << "gap " << gap;
    EXPECT_EQ(physics.geometry().ObstacleName(r.part_index), "box");
  }
}

TEST(ClearanceProbe, KnownDistanceToAMeshObstacle) {
  PhysicsWorld physics(ObstacleWorld());
  for (double gap : {0.01, 0.05, 0.3, 1.0, 1.9}) {
    ChassisBox chassis(physics, FacingAt(15.0, gap));
    ClearanceProbe probe(physics.dynamics(), chassis.body(), 2.0);
    const ClearanceResult r = probe.Measure();
    EXPECT_NEAR(r.distance_m, gap, 0.003) << "gap " << gap;
    EXPECT_EQ(physics.geometry().ObstacleName(r.part_index), "cube mesh");
  }
  // Beside the mesh (its y = -1 face), 0.4 m off: with the body's side toward it (0.3 m from its
  // centre), then turned 90 degrees, its front (0.4 m from its centre).
  ChassisBox side(physics, Vec3(15.5, -1.0 - 0.4 - kHalfWidth, 0.27));
  EXPECT_NEAR(ClearanceProbe(physics.dynamics(), side.body(), 2.0).Measure().distance_m, 0.4, 0.003);
  ChassisBox front(physics, Vec3(15.5, -1.0 - 0.4 - kHalfLength, 0.27), M_PI / 2);
  EXPECT_NEAR(ClearanceProbe(physics.dynamics(), front.body(), 2.0).Measure().distance_m, 0.4, 0.003);
}

TEST(ClearanceProbe, ACornerIsTheNearestPointWithinBulletsMargin) {
  // Turned 45 degrees, the body's front corner (a vertical edge) is nearest: 0.4 cos 45 + 0.3 sin 45
  // = 0.495 m ahead of its centre. Bullet's box keeps a 4 cm margin that rounds its edges, so an
  // edge measures up to 0.04 (sqrt 2 - 1) = 1.7 cm farther: the physics sees the same rounded box.
  PhysicsWorld physics(ObstacleWorld());
  const double reach = kHalfLength * std::cos(M_PI / 4) + kHalfWidth * std::sin(M_PI / 4);
  ChassisBox chassis(physics, Vec3(5.0 - 0.5 - reach, 0, 0.27), M_PI / 4);
  const double d = ClearanceProbe(physics.dynamics(), chassis.body(), 2.0).Measure().distance_m;
  EXPECT_GE(d, 0.5 - 0.003);
  EXPECT_LE(d, 0.5 + 0.04 * (std::sqrt(2.0) - 1.0) + 0.003);
}

TEST(ClearanceProbe, TheTerrainIsNotAnObstacleAndNothingNearIsTheCap) {
  PhysicsWorld physics(ObstacleWorld());
  ChassisBox chassis(physics, FacingAt(5.0, 2.5));  // 2.5 m from the box, 0.12 m above the ground
  const ClearanceResult r = ClearanceProbe(physics.dynamics(), chassis.body(), 2.0).Measure();
  EXPECT_EQ(r.distance_m, 2.0);
  EXPECT_EQ(r.part_index, -1);
}

TEST(ClearanceProbe, PenetrationIsZero) {
  PhysicsWorld physics(ObstacleWorld());
  ChassisBox chassis(physics, FacingAt(5.0, -0.05));  // 5 cm into the box
  EXPECT_EQ(ClearanceProbe(physics.dynamics(), chassis.body(), 2.0).Measure().distance_m, 0.0);
}

/// Flat ground with a floor mesh: two triangles, 0.5 m above the ground, x, y in [-5, 5].
worlds::WorldSpec MeshFloorWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  auto floor = std::make_shared<worlds::TriangleMesh>();
  floor->vertices_m = {{-5, -5, 0.5}, {5, -5, 0.5}, {5, 5, 0.5}, {-5, 5, 0.5}};
  floor->triangles = {{0, 1, 2}, {0, 2, 3}};
  world.meshes.push_back({floor, Eigen::Isometry3d::Identity(), Vec3::Ones(), "floor"});
  return world;
}

TEST(ContactMonitor, AChassisRestingOnAMeshFloorIsInContact) {
  PhysicsWorld physics(MeshFloorWorld());
  ChassisBox chassis(physics, Vec3(0, 0, 0.5 + kHalfHeight + 0.01));  // dropped from 1 cm
  ContactMonitor monitor(physics, chassis.body());
  for (int i = 0; i < 200; ++i) {
    physics.Step();
    monitor.Update();
  }
  ASSERT_EQ(monitor.collision_count(), 1);
  EXPECT_EQ(monitor.events()[0].obstacle_name, "floor");
  EXPECT_TRUE(monitor.in_contact());
  EXPECT_GT(monitor.contact_time_s(), 0.9);  // from the landing (~0.05 s) to the end (1 s)
  EXPECT_EQ(monitor.min_clearance_m(), 0.0) << "the floor is an obstacle to the clearance";
}

TEST(ContactMonitor, AChassisOnTheTerrainIsInContactButHasClearance) {
  PhysicsWorld physics(ObstacleWorld());
  ChassisBox chassis(physics, Vec3(0, 0, kHalfHeight + 0.01));  // bottomed out on the ground
  ContactMonitor monitor(physics, chassis.body());
  for (int i = 0; i < 200; ++i) {
    physics.Step();
    monitor.Update();
  }
  ASSERT_EQ(monitor.collision_count(), 1);
  EXPECT_EQ(monitor.events()[0].obstacle_name, "terrain");
  EXPECT_GT(monitor.contact_time_s(), 0.9);
  EXPECT_EQ(monitor.min_clearance_m(), 2.0) << "the terrain is not an obstacle to the clearance";
  EXPECT_EQ(monitor.clearance_queries(), 1 + 200 / 10);
}

/// The box slides into the box obstacle; returns its final transform, the collisions and the
/// smallest clearance.
struct SlideResult {
  btTransform T;
  int collisions;
  double contact_time_s;
  double min_clearance_m;
};
SlideResult SlideIntoTheBox(int clearance_period_steps) {
  PhysicsWorld physics(ObstacleWorld());
  ChassisBox chassis(physics, FacingAt(5.0, 1.0) + Vec3(0, 0, 0.01));
  chassis.body().setLinearVelocity(btVector3(3, 0.2f, 0));
  ContactMonitorOptions options;
  options.clearance_period_steps = clearance_period_steps;
  ContactMonitor monitor(physics, chassis.body(), options);
  for (int i = 0; i < 400; ++i) {
    physics.Step();
    monitor.Update();
  }
  return {chassis.body().getWorldTransform(), monitor.collision_count(), monitor.contact_time_s(), monitor.min_clearance_m()};
}

TEST(ContactMonitor, ClearanceQueriesDoNotChangeThePhysics) {
  const SlideResult without = SlideIntoTheBox(0);
  const SlideResult every_step = SlideIntoTheBox(1);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(without.T.getBasis()[r][c], every_step.T.getBasis()[r][c]);
    EXPECT_EQ(without.T.getOrigin()[r], every_step.T.getOrigin()[r]);
  }
  EXPECT_GE(without.collisions, 2) << "the box and the terrain (the chassis slides on its belly)";
  EXPECT_EQ(without.collisions, every_step.collisions);
  EXPECT_EQ(without.contact_time_s, every_step.contact_time_s);
  EXPECT_EQ(without.min_clearance_m, 2.0) << "no queries: the cap";
  EXPECT_LT(every_step.min_clearance_m, 0.005);
}

/// Mean wall time of a query (us) with the chassis moved 1 cm along x per query from the start.
double MicrosecondsPerQuery(const worlds::WorldSpec& world, const char* label) {
  PhysicsWorld physics(world);
  const Vec2 start = world.start.position_m;
  ChassisBox chassis(physics, Vec3(start.x(), start.y(), world.terrain.HeightAt(start) + 0.27));
  ClearanceProbe probe(physics.dynamics(), chassis.body(), 2.0);
  constexpr int kQueries = 2000;
  double sum_m = 0.0;
  const auto began = std::chrono::steady_clock::now();
  for (int i = 0; i < kQueries; ++i) {
    btTransform T = chassis.body().getWorldTransform();
    T.setOrigin(btVector3(static_cast<btScalar>(start.x() + 0.01 * i), T.getOrigin().y(), T.getOrigin().z()));
    chassis.body().setWorldTransform(T);
    sum_m += probe.Measure().distance_m;
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - began).count() / kQueries;
  std::printf("clearance query on %s: %.1f us per query (mean clearance %.2f m)\n", label, us, sum_m / kQueries);
  return us;
}

TEST(ClearanceProbe, CostPerQuery) {
  // Not a pass/fail bound (the machine may be loaded): the number docs/simulation.md quotes.
  EXPECT_GT(MicrosecondsPerQuery(worlds::MakeBuiltinWorld("forest-small", 1), "forest-small"), 0.0);
  const std::string aede = std::string(FPAS_SOURCE_DIR) + "/worlds/examples/aede-forest.yaml";
  try {
    EXPECT_GT(MicrosecondsPerQuery(worlds::LoadWorld(aede, 1), "aede-forest"), 0.0);
  } catch (const std::exception& e) {
    std::printf("aede-forest not measured: %s\n", e.what());  // its data lies outside the repository
  }
}

}  // namespace
}  // namespace fpas::sim
