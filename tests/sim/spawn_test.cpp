// The vehicle spawns on the ground under its start: a vertical ray through the terrain and the
// meshes (a tunnel's floor under its roof), not the terrain's height grid.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <limits>

#include "../support/test_worlds.h"
#include "fpas/sim/ground.h"
#include "fpas/sim/physics_world.h"
#include "fpas/vehicles/raycast_vehicle.h"
#include "fpas/worlds/registry.h"

namespace fpas::sim {
namespace {

/// A horizontal square of two triangles, side 2 * half_m, at height z_m.
std::shared_ptr<const worlds::TriangleMesh> Square(double half_m, double z_m) {
  auto mesh = std::make_shared<worlds::TriangleMesh>();
  const float h = static_cast<float>(half_m), z = static_cast<float>(z_m);
  mesh->vertices_m = {{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}};
  mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

/// Flat terrain at 0 under a mesh floor at floor_z_m (a 12 m square) and a mesh roof at 3 m.
worlds::WorldSpec FloorUnderRoof(double floor_z_m) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.meshes.push_back({Square(6.0, floor_z_m), Eigen::Isometry3d::Identity(), Vec3::Ones(), "floor"});
  world.meshes.push_back({Square(8.0, 3.0), Eigen::Isometry3d::Identity(), Vec3::Ones(), "roof"});
  return world;
}

/// The smallest distance of any contact point between the chassis and a static part (m).
double ClosestChassisContact(PhysicsWorld& physics, const btRigidBody& chassis) {
  double closest = std::numeric_limits<double>::infinity();
  btDispatcher& dispatcher = *physics.dynamics().getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    if (manifold->getBody0() != &chassis && manifold->getBody1() != &chassis) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      closest = std::min(closest, static_cast<double>(manifold->getContactPoint(p).getDistance()));
    }
  }
  return closest;
}

TEST(Ground, LowestSurfaceWithHeadroomUnderTheRoof) {
  PhysicsWorld physics(FloorUnderRoof(0.4));
  const std::vector<double> heights = SurfaceHeightsAt(physics, Vec2(1, 1));  // on the squares' diagonals: each surface once
  ASSERT_EQ(heights.size(), 3u);  // roof, floor, terrain
  EXPECT_NEAR(heights[0], 3.0, 1e-5);
  EXPECT_NEAR(*GroundHeightAt(physics, Vec2(1, 1), 1.0), 0.4, 1e-5);   // the floor, not the roof
  EXPECT_NEAR(*GroundHeightAt(physics, Vec2(7, 1), 1.0), 0.0, 1e-5);   // beside the floor: terrain
  EXPECT_NEAR(*GroundHeightAt(physics, Vec2(1, 1), 5.0), 3.0, 1e-5);   // 5 m of room: only on the roof
}

class SpawnOnFloor : public ::testing::TestWithParam<double> {};

// A start above a mesh floor spawns on it (and one a few centimetres under the terrain spawns on
// the terrain), not in contact at t = 0, and drives off.
TEST_P(SpawnOnFloor, RestsOnTheFloorWithoutContactAndDrives) {
  const double floor_z = GetParam();
  PhysicsWorld physics(FloorUnderRoof(floor_z));
  const vehicles::VehicleParams params;  // the rover
  vehicles::RaycastVehicle vehicle(physics, params, Pose2{Vec2(-3, 0), 0.0});
  const double ground = std::max(floor_z, 0.0);
  EXPECT_NEAR(vehicle.State().T_world_chassis.translation().z(), ground + params.center_of_mass_height_m, 0.01);
  physics.Step();
  EXPECT_GT(ClosestChassisContact(physics, vehicle.chassis()), 0.005) << "the chassis touches something at t = 0";
  for (int i = 0; i < 200; ++i) physics.Step();  // settle for 1 s
  EXPECT_NEAR(vehicle.State().T_world_chassis.translation().z(), ground + params.center_of_mass_height_m, 0.02);
  for (int w = 0; w < 4; ++w) EXPECT_TRUE(vehicle.WheelInContact(w)) << "wheel " << w;
  vehicle.SetControls({0.3, 0.0, 0.0});
  for (int i = 0; i < 600; ++i) physics.Step();  // 3 s: on the floor
  EXPECT_GT(vehicle.State().pose.position_m.x(), 0.0);
  EXPECT_GT(ClosestChassisContact(physics, vehicle.chassis()), 0.005);
  if (std::abs(floor_z) < 0.05) {  // a floor a few centimetres off the terrain: over its edge at x = 6
    for (int i = 0; i < 600; ++i) physics.Step();
    EXPECT_GT(vehicle.State().pose.position_m.x(), 7.0);
    EXPECT_GT(ClosestChassisContact(physics, vehicle.chassis()), 0.005);
  }
}

INSTANTIATE_TEST_SUITE_P(FloorHeights, SpawnOnFloor, ::testing::Values(0.4, 0.03, -0.03));

// AEDE's tunnel (read in place from ../shared): the start is on the tunnel's floor mesh, above
// the terrain plane at the mesh's lowest point; the chassis used to start inside the floor.
TEST(SpawnOnFloor, AedeTunnelStartsOnItsFloorWithoutContact) {
  const std::string file = std::string(FPAS_SOURCE_DIR) + "/worlds/examples/aede-tunnel.yaml";
  if (!std::filesystem::exists(std::string(FPAS_SHARED_DIR) + "/data/aede/tunnel.dae")) {
    GTEST_SKIP() << "AEDE data not found at " << FPAS_SHARED_DIR << "/data/aede (public data; place it beside the project)";
  }
  const worlds::WorldSpec world = worlds::LoadWorld(file, 1);
  PhysicsWorld physics(world);
  for (double z : SurfaceHeightsAt(physics, world.start.position_m)) std::printf("surface at z = %.4f m\n", z);
  const vehicles::VehicleParams params;
  vehicles::RaycastVehicle vehicle(physics, params, world.start);
  std::printf("terrain %.4f m, chassis %.4f m\n", world.terrain.HeightAt(world.start.position_m),
              vehicle.State().T_world_chassis.translation().z());
  physics.Step();
  EXPECT_GT(ClosestChassisContact(physics, vehicle.chassis()), 0.005) << "the chassis touches something at t = 0";
  for (int i = 0; i < 200; ++i) physics.Step();
  for (int w = 0; w < 4; ++w) EXPECT_TRUE(vehicle.WheelInContact(w)) << "wheel " << w;
  vehicle.SetControls({0.3, 0.0, 0.0});
  for (int i = 0; i < 400; ++i) physics.Step();
  EXPECT_GT(vehicle.State().pose.position_m.x() - world.start.position_m.x(), 2.0);
  EXPECT_GT(ClosestChassisContact(physics, vehicle.chassis()), 0.005);
}

}  // namespace
}  // namespace fpas::sim
