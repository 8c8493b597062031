// The real AEDE worlds (read from ../shared/data/aede, never copied into the project).

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/importers.h"
#include "fpas/worlds/registry.h"
#include "test_data.h"

namespace fpas::worlds {
namespace {

using testing::AedeFile;

#define SKIP_WITHOUT(file)                                                                              \
  if (!std::filesystem::exists(AedeFile(file))) GTEST_SKIP() << "AEDE data not found at " << AedeFile(file) \
                                                             << " (public data; place it beside the project to run this test)"

TEST(AedeForest, CountsAndExtents) {
  SKIP_WITHOUT("forest.world");
  std::vector<std::string> missing;
  const WorldSpec w = LoadSdfWorld(AedeFile("forest.world"), {}, &missing);
  EXPECT_EQ(w.bounds.Size(), Vec2(150, 150));
  EXPECT_NEAR(w.bounds.min_m.x(), 6.27224 - 75, 1e-9);  // the ground plane's pose
  std::size_t oaks = 0, pines = 0;
  std::set<const TriangleMesh*> meshes;
  for (const MeshInstance& m : w.meshes) {
    oaks += m.name.rfind("oak_tree", 0) == 0;
    pines += m.name.rfind("pine_tree", 0) == 0;
    meshes.insert(m.mesh.get());
  }
  EXPECT_EQ(oaks, 234u);
  EXPECT_EQ(pines, 108u);
  EXPECT_EQ(meshes.size(), 2u);  // 342 instances share two meshes
  std::size_t walls = 0, stand_ins = 0;
  for (const BoxObstacle& b : w.boxes) {
    if (b.name.rfind("grey_wall", 0) == 0) {
      ++walls;
      EXPECT_TRUE(b.half_extents_m.isApprox(Vec3(3.75, 0.1, 1.4))) << b.name;
      EXPECT_NEAR(b.T_world_box.translation().z(), 1.4, 1e-9);
    }
    stand_ins += b.name.find("(stand-in)") != std::string::npos;
  }
  EXPECT_EQ(walls, 80u);
  EXPECT_EQ(stand_ins, 3u);
  EXPECT_EQ(missing.size(), 2u);  // house_1 (twice in the file) and house_2
  EXPECT_TRUE(w.meshes.front().mesh->triangles.size() > 100u);
  // Trees stand upright (Z up, as the files say): from the ground to 5-7 m. Read Y up they
  // would reach 4-6 m below the ground.
  for (const TriangleMesh* mesh : meshes) {
    Eigen::AlignedBox3f tree;
    for (const auto& v : mesh->vertices_m) tree.extend(v);
    EXPECT_NEAR(tree.min().z(), 0.0f, 0.1f) << mesh->source;
    EXPECT_GT(tree.max().z(), 5.0f) << mesh->source;
    EXPECT_LT(tree.max().z(), 7.0f) << mesh->source;
  }
}

TEST(AedeForest, StateOverridesModelPose) {
  SKIP_WITHOUT("forest.world");
  const WorldSpec w = LoadSdfWorld(AedeFile("forest.world"));
  // <model name='House 1'> has yaw 0 in its definition, -1.55974 in the saved <state>.
  for (const BoxObstacle& b : w.boxes) {
    if (b.name == "House 1 (stand-in)") {
      EXPECT_NEAR(YawOf(b.T_world_box.linear()), -1.55974, 1e-6);
      EXPECT_NEAR(b.T_world_box.translation().x(), 60.0955, 1e-6);
      return;
    }
  }
  FAIL() << "no stand-in for House 1";
}

TEST(AedeTunnel, ExtentsAndInterior) {
  SKIP_WITHOUT("tunnel.dae");
  const WorldSpec w = LoadWorld(AedeFile("tunnel.dae"), 1);
  ASSERT_EQ(w.meshes.size(), 1u);
  EXPECT_EQ(w.meshes[0].mesh->triangles.size(), 13880u);
  // 252 x 327 m (anchors.md), plus the mesh world's 1 m margin.
  EXPECT_NEAR(w.bounds.Size().x(), 252.33 + 2, 0.01);
  EXPECT_NEAR(w.bounds.Size().y(), 327.24 + 2, 0.01);
  // The start is inside the tunnel: the open ground outside the mesh (the 1 m margin corner)
  // is free but cannot be reached from it.
  const OccupancyGrid2 grid = RasterizeObstacles(w, GroundTruthOptions{});
  const OccupancyGrid2 inflated = Inflate(grid, kDefaultVehicleRadius_m);
  const Vec2 outside = w.bounds.min_m + Vec2(0.5, 0.5);
  ASSERT_FALSE(inflated.BlockedAt(outside));
  EXPECT_FALSE(ShortestPath(inflated, w.start.position_m, outside).reachable);
  EXPECT_FALSE(grid.BlockedAt(w.start.position_m));
  // Most of the tunnel's floor is open: the mesh's floor raised the band.
  EXPECT_LT(static_cast<double>(grid.OccupiedCount()) / grid.occupied.size(), 0.2);
}

}  // namespace
}  // namespace fpas::worlds

namespace fpas::worlds {
namespace {

TEST(AedeExamples, GoalSequencesAreReachable) {
  SKIP_WITHOUT("forest.world");
  SKIP_WITHOUT("tunnel.dae");
  for (const char* name : {"aede-forest.yaml", "aede-tunnel.yaml"}) {
    const WorldSpec w = LoadWorld(std::string(FPAS_SOURCE_DIR) + "/worlds/examples/" + name, 1);
    const GroundTruth t = ComputeGroundTruth(w);
    EXPECT_TRUE(t.all_reachable) << name;
    for (const GoalLeg& leg : t.legs) {
      EXPECT_TRUE(leg.optimum.reachable) << name << ": " << leg.problem;
      // Any-angle paths are never shorter than the straight line, and in these worlds never
      // more than twice as long (the tunnel's corridors are long but direct).
      EXPECT_GE(leg.optimum.length_m, (leg.to - leg.from).norm() - 1e-9);
      EXPECT_LT(leg.optimum.length_m, 2.0 * (leg.to - leg.from).norm());
    }
  }
}

}  // namespace
}  // namespace fpas::worlds
