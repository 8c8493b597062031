// Why the AEDE forest's oaks are hit but not mapped (issue 11): the chassis touches the oaks'
// roots, thin bark that runs out to 1.7 m from the trunk at 0.13-0.19 m above the ground. That is
// above the rover's 0.12 m ground clearance and below one 0.3 m map voxel, so the LiDAR's returns
// on a root fall in the same voxel layer as the ground's (or one voxel above it, a "step" the
// map's 0.35 m max_step_m calls traversable): the map cannot hold them. The geometry is checked
// here, and the LiDAR's returns from the poses the vehicle drove before its contacts are printed.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "fpas/sim/lidar.h"
#include "fpas/sim/physics_world.h"
#include "fpas/worlds/registry.h"

namespace fpas::sim {
namespace {

TEST(AedeForestOaks, RootsLieAboveTheChassisClearanceAndBelowOneMapVoxel) {
  const std::string file = std::string(FPAS_SOURCE_DIR) + "/worlds/examples/aede-forest.yaml";
  if (!std::filesystem::exists(std::string(FPAS_SHARED_DIR) + "/data/aede/forest.world")) {
    GTEST_SKIP() << "AEDE data not found at " << FPAS_SHARED_DIR << "/data/aede (public data; place it beside the project)";
  }
  const worlds::WorldSpec world = worlds::LoadWorld(file, 1);
  const worlds::MeshInstance* oak = nullptr;
  for (const worlds::MeshInstance& m : world.meshes) {
    if (m.name == "oak_tree_clone_11_clone") oak = &m;
  }
  ASSERT_NE(oak, nullptr);
  // The oak mesh: bark vertices beyond the trunk (r > 0.9 m from its axis) low over the ground.
  double root_reach_m = 0.0, root_top_m = 0.0;
  for (const Eigen::Vector3f& v : oak->mesh->vertices_m) {
    const double r = std::hypot(v.x(), v.y());
    if (v.z() < 0.35 && r > 0.9) {
      root_reach_m = std::max(root_reach_m, r);
      root_top_m = std::max(root_top_m, static_cast<double>(v.z()));
    }
  }
  std::printf("oak roots: reach %.2f m from the trunk axis, top %.2f m above the ground\n", root_reach_m, root_top_m);
  EXPECT_GT(root_reach_m, 1.5);
  EXPECT_GT(root_top_m, 0.12);  // the rover's ground clearance
  EXPECT_LT(root_top_m, 0.30);  // one map voxel

  // The LiDAR from the poses the vehicle drove (grid planner, seed 1) before its first contacts
  // at (39.37, 38.73), a root of this oak, at t = 28.07 s.
  PhysicsWorld physics(world);
  RayCastLidar lidar(physics.geometry(), LidarOptions{});
  const Vec2 trunk = oak->T_world_mesh.translation().head<2>();
  for (const Vec3& pose : {Vec3(34.99, 35.22, 0.79), Vec3(36.53, 36.50, 0.65), Vec3(37.35, 37.07, 0.60), Vec3(38.19, 37.62, 0.58)}) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Vec3(pose.x(), pose.y(), 0.75);
    T.linear() = Eigen::AngleAxisd(pose.z(), Vec3::UnitZ()).toRotationMatrix();
    const PointScan scan = lidar.Scan(T, 0.0);
    int root_hits = 0, trunk_hits = 0, ground_hits = 0;
    double root_z_min = 1e9, root_z_max = -1e9;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!scan.is_return[i]) continue;
      const Eigen::Vector3d p = scan.points_world[i].cast<double>();
      const double r = (p.head<2>() - trunk).norm();
      if (r > 2.0) continue;
      if (p.z() < 0.01) {
        ++ground_hits;
      } else if (p.z() < 0.35 && r > 0.9) {
        ++root_hits;
        root_z_min = std::min(root_z_min, p.z());
        root_z_max = std::max(root_z_max, p.z());
      } else if (p.z() >= 0.12 && p.z() < 1.2) {
        ++trunk_hits;
      }
    }
    std::printf("from (%.2f, %.2f), %.1f m from the trunk: %d ground, %d root (z %.2f..%.2f, voxel layer %d..%d), "
                "%d trunk/body-band returns within 2 m of the trunk\n",
                pose.x(), pose.y(), (pose.head<2>() - trunk).norm(), ground_hits, root_hits, root_hits ? root_z_min : 0.0,
                root_hits ? root_z_max : 0.0, root_hits ? static_cast<int>(std::floor(root_z_min / 0.3)) : 0,
                root_hits ? static_cast<int>(std::floor(root_z_max / 0.3)) : 0, trunk_hits);
  }
}

}  // namespace
}  // namespace fpas::sim
