#include <gtest/gtest.h>

#include "../support/test_worlds.h"
#include "fpas/common/error.h"
#include "fpas/sim/physics_world.h"

namespace fpas::sim {
namespace {

TEST(PhysicsWorld, FixedStepOnSimulatedTime) {
  PhysicsWorld physics(worlds::MakeFlatWorld());
  for (int i = 0; i < 200; ++i) physics.Step();
  EXPECT_EQ(physics.step_count(), 200);
  EXPECT_DOUBLE_EQ(physics.time_s(), 1.0);
}

TEST(PhysicsWorld, DroppedBallRestsOnSlopedTerrain) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  // A gentle slope: z = 0.05 x over the terrain grid.
  for (int row = 0; row < world.terrain.rows; ++row) {
    for (int col = 0; col < world.terrain.cols; ++col) {
      world.terrain.heights_m[static_cast<std::size_t>(row * world.terrain.cols + col)] =
          static_cast<float>(0.05 * (world.terrain.origin_m.x() + col * world.terrain.cell_size_m));
    }
  }
  PhysicsWorld physics(world);
  btBoxShape shape(btVector3(0.2f, 0.2f, 0.2f));
  btVector3 inertia;
  shape.calculateLocalInertia(1.0f, inertia);
  btTransform T;
  T.setIdentity();
  T.setOrigin(btVector3(10, 0, 2));
  btDefaultMotionState state(T);
  btRigidBody box(btRigidBody::btRigidBodyConstructionInfo(1.0f, &state, &shape, inertia));
  physics.dynamics().addRigidBody(&box);
  for (int i = 0; i < 400; ++i) physics.Step();
  const double expected_z = world.terrain.HeightAt(Vec2(box.getWorldTransform().getOrigin().x(), 0)) + 0.2;
  EXPECT_NEAR(box.getWorldTransform().getOrigin().z(), expected_z, 0.03);
  physics.dynamics().removeRigidBody(&box);
}

TEST(PhysicsWorld, CountsTrianglesAndParts) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddBox(world, Vec3(1, 1, 0), Vec3(2, 2, 1), "b");
  testing::AddCylinder(world, Vec2(5, 5), 0.3, 2.0, "c");
  world.meshes.push_back({worlds::UnitCubeMesh(), Eigen::Isometry3d::Identity(), Vec3::Ones(), "m1"});
  world.meshes.push_back({world.meshes.back().mesh, Eigen::Isometry3d::Identity(), Vec3(2, 2, 2), "m2"});
  PhysicsWorld physics(world);
  const std::size_t terrain_triangles = 2u * (world.terrain.cols - 1) * (world.terrain.rows - 1);
  // Boxes are 12 triangles, cylinders 32-sided capped prisms (128), plus the two cube meshes.
  EXPECT_EQ(physics.geometry().TriangleCount(), terrain_triangles + 12 + 128 + 2 * 12);
  EXPECT_EQ(physics.geometry().PartCount(), 5u);
  EXPECT_EQ(physics.geometry().ObstacleName(4), "m2");
}

TEST(PhysicsWorld, RejectsInvalidWorld) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.terrain.heights_m.pop_back();
  EXPECT_THROW(PhysicsWorld{world}, InputError);
}

}  // namespace
}  // namespace fpas::sim
