#include <gtest/gtest.h>

#include <filesystem>

#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {
namespace {

TEST(HeightGrid, InterpolatesOnTheTriangulation) {
  HeightGrid grid;
  grid.origin_m = Vec2(10, 20);
  grid.cell_size_m = 2.0;
  grid.cols = 2;
  grid.rows = 2;
  grid.heights_m = {0.0f, 2.0f, 4.0f, 8.0f};  // (0,0)=0 (1,0)=2 (0,1)=4 (1,1)=8
  EXPECT_DOUBLE_EQ(grid.HeightAt(Vec2(10, 20)), 0.0);
  EXPECT_DOUBLE_EQ(grid.HeightAt(Vec2(12, 22)), 8.0);
  // Below the diagonal: plane through (0,0,0), (1,0,2), (1,1,8) at u=0.5, v=0.25.
  EXPECT_DOUBLE_EQ(grid.HeightAt(Vec2(11, 20.5)), 0.5 * 2.0 + 0.25 * 6.0);
  // Above the diagonal: plane through (0,0,0), (1,1,8), (0,1,4) at u=0.25, v=0.5.
  EXPECT_DOUBLE_EQ(grid.HeightAt(Vec2(10.5, 21)), 0.5 * 4.0 + 0.25 * 4.0);
  // Clamped outside the grid.
  EXPECT_DOUBLE_EQ(grid.HeightAt(Vec2(0, 0)), 0.0);
}

TEST(FlatWorld, MatchesItsDescription) {
  const WorldSpec world = MakeBuiltinWorld("flat", 0);
  EXPECT_EQ(world.name, "flat");
  EXPECT_EQ(world.bounds.Size(), Vec2(200, 200));
  EXPECT_EQ(world.start.position_m, Vec2::Zero());
  EXPECT_EQ(world.start.yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(world.terrain.HeightAt(Vec2(33, -71)), 0.0);
  EXPECT_GE(world.terrain.Extent().x(), 200.0);
}

TEST(Registry, UnknownNameListsTheValidOnes) {
  try {
    MakeBuiltinWorld("atlantis", 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("atlantis"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("flat"), std::string::npos);
  }
}

TEST(Validate, RejectsGoalOutsideBoundsNamingIt) {
  WorldSpec world = MakeFlatWorld();
  world.goals = {Vec2(10, 10), Vec2(500, 0)};
  try {
    ValidateWorldSpec(world);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal 2"), std::string::npos) << e.what();
  }
}

TEST(Validate, RejectsNonPositiveBoxExtents) {
  WorldSpec world = MakeFlatWorld();
  world.boxes.push_back({Eigen::Isometry3d::Identity(), Vec3(1, 0, 1), "wall"});
  EXPECT_THROW(ValidateWorldSpec(world), InputError);
}

TEST(Validate, RejectsMeshWithoutTriangles) {
  WorldSpec world = MakeFlatWorld();
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "empty.obj";
  world.meshes.push_back({mesh, Eigen::Isometry3d::Identity(), Vec3::Ones(), "m"});
  try {
    ValidateWorldSpec(world);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.obj"), std::string::npos) << e.what();
  }
}

TEST(Registry, BuiltinNameWinsOverAFolderOfThatName) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fpas_registry_test";
  std::filesystem::create_directories(dir / "flat");
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const WorldSpec world = LoadWorld("flat", 0);
  std::filesystem::current_path(cwd);
  EXPECT_EQ(world.name, "flat");
}

}  // namespace
}  // namespace fpas::worlds

namespace fpas::worlds {
namespace {

TEST(HeightGrid, TriangulationAgreesWithHeightAt) {
  HeightGrid grid;
  grid.origin_m = Vec2(-3, 2);
  grid.cell_size_m = 1.5;
  grid.cols = 4;
  grid.rows = 3;
  grid.heights_m = {0.1f, 0.7f, -0.4f, 0.2f, 1.0f, 0.3f, 0.9f, -0.2f, 0.5f, 0.0f, 0.8f, 0.4f};
  const TriangleMesh mesh = TriangulateTerrain(grid);
  ASSERT_EQ(mesh.vertices_m.size(), 12u);
  ASSERT_EQ(mesh.triangles.size(), 2u * 3u * 2u);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices_m[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3f& b = mesh.vertices_m[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3f& c = mesh.vertices_m[static_cast<std::size_t>(t[2])];
    EXPECT_GT((b - a).cross(c - a).z(), 0.0f);  // faces up
    const Eigen::Vector3f centroid = (a + b + c) / 3.0f;
    EXPECT_NEAR(grid.HeightAt(Vec2(centroid.x(), centroid.y())), centroid.z(), 1e-5);
  }
}

}  // namespace
}  // namespace fpas::worlds
