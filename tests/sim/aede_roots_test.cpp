// Why the AEDE forest's oaks are hit but not mapped (issue 11): the chassis touches the oaks'
// roots, thin bark that runs out to 1.7 m from the trunk at 0.13-0.19 m above the ground. That is
// above the rover's 0.12 m ground clearance and below one 0.3 m map voxel, so the LiDAR's returns
// on a root fall in the same voxel layer as the ground's (or one voxel above it, a "step" the
// map's 0.35 m max_step_m calls traversable): the map cannot hold them. The geometry is checked
// here, and the LiDAR's returns from the poses the vehicle drove before its contacts are printed.
// The map keeps hit heights finer than its voxels (planner/ground_surface.h): the second test
// checks that the map built from those scans holds the roots as obstacles and the ground as free.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "fpas/planner/occupancy_map.h"
#include "fpas/sim/lidar.h"
#include "fpas/sim/physics_world.h"
#include "fpas/worlds/registry.h"

namespace fpas::sim {
namespace {

bool HaveAedeData() { return std::filesystem::exists(std::string(FPAS_SHARED_DIR) + "/data/aede/forest.world"); }
#define SKIP_WITHOUT_AEDE_DATA()                                                                                     \
  if (!HaveAedeData()) {                                                                                             \
    GTEST_SKIP() << "AEDE data not found at " << FPAS_SHARED_DIR << "/data/aede (public data; place it beside the project)"; \
  }

const worlds::MeshInstance* FindMesh(const worlds::WorldSpec& world, const std::string& name) {
  for (const worlds::MeshInstance& m : world.meshes) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

worlds::WorldSpec AedeForest() {
  return worlds::LoadWorld(std::string(FPAS_SOURCE_DIR) + "/worlds/examples/aede-forest.yaml", 1);
}

Eigen::Isometry3d SensorPose(const Vec3& pose_xy_yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(pose_xy_yaw.x(), pose_xy_yaw.y(), 0.75);
  T.linear() = Eigen::AngleAxisd(pose_xy_yaw.z(), Vec3::UnitZ()).toRotationMatrix();
  return T;
}

TEST(AedeForestOaks, RootsLieAboveTheChassisClearanceAndBelowOneMapVoxel) {
  SKIP_WITHOUT_AEDE_DATA();
  const worlds::WorldSpec world = AedeForest();
  const worlds::MeshInstance* oak = FindMesh(world, "oak_tree_clone_11_clone");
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
    const PointScan scan = lidar.Scan(SensorPose(pose), 0.0);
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

TEST(AedeForestOaks, TheMapHoldsTheRootsItsScansSee) {
  // Scans every 0.4 m along the approach the grid planner drove to this oak (seed 1), into the
  // planners' map with the rover's settings. Each cell within 2 m of the trunk where a scan hit
  // bark more than the rover's 0.12 m clearance above the ground must be an obstacle, and most
  // cells that only ever returned ground must stay free.
  SKIP_WITHOUT_AEDE_DATA();
  const worlds::WorldSpec world = AedeForest();
  const worlds::MeshInstance* oak = FindMesh(world, "oak_tree_clone_11_clone");
  ASSERT_NE(oak, nullptr);
  const Vec2 trunk = oak->T_world_mesh.translation().head<2>();
  PhysicsWorld physics(world);
  RayCastLidar lidar(physics.geometry(), LidarOptions{});
  planner::MapOptions options;
  options.sensor_height_m = 0.75;
  options.low_obstacle_height_m = 0.10;  // what the loop sets for the rover
  planner::OccupancyMap map(options);
  planner::MapOptions voxels_only_options = options;  // the counter-run: the voxel columns alone
  voxels_only_options.low_obstacle_height_m = 0.0;
  planner::OccupancyMap voxels_only(voxels_only_options);
  const Vec2 from(30.0, 29.0), to(38.19, 37.62);
  const double yaw = std::atan2(to.y() - from.y(), to.x() - from.x());
  std::vector<planner::CellIndex> root_cells, ground_cells;
  auto add_unique = [](std::vector<planner::CellIndex>& cells, const planner::CellIndex& c) {
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  };
  const int steps = static_cast<int>((to - from).norm() / 0.4);
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = from + (to - from) * (static_cast<double>(i) / steps);
    const PointScan scan = lidar.Scan(SensorPose(Vec3(p.x(), p.y(), yaw)), 0.2 * i);
    map.InsertScan(scan);
    voxels_only.InsertScan(scan);
    for (std::size_t k = 0; k < scan.size(); ++k) {
      const Eigen::Vector3d hit = scan.points_world[k].cast<double>();
      const double r = (hit.head<2>() - trunk).norm();
      if (!scan.is_return[k] || r > 2.0 || r < 0.9) continue;
      const planner::CellIndex cell = map.Grid().IndexOf(hit.head<2>());
      if (hit.z() > 0.13 && hit.z() < 0.3) add_unique(root_cells, cell);
    }
  }
  // Ground cells: seen, within 2 m of the trunk, no root hit in them or their neighbours.
  for (int dx = -7; dx <= 7; ++dx) {
    for (int dy = -7; dy <= 7; ++dy) {
      const planner::CellIndex c = map.Grid().IndexOf(trunk + Vec2(0.3 * dx, 0.3 * dy));
      if ((map.Grid().CenterOf(c) - trunk).norm() > 2.0 || !map.Grid().Cell(c).ground_observed) continue;
      bool near_root = false;
      for (const planner::CellIndex& r : root_cells) near_root = near_root || (std::abs(r.x - c.x) <= 1 && std::abs(r.y - c.y) <= 1);
      if (!near_root) add_unique(ground_cells, c);
    }
  }
  int roots_mapped = 0, ground_free = 0, roots_in_voxels_only = 0;
  for (const planner::CellIndex& c : root_cells) {
    roots_mapped += map.Grid().Cell(c).state == planner::CellState::kObstacle;
    roots_in_voxels_only += voxels_only.Grid().Cell(c).state == planner::CellState::kObstacle;
  }
  for (const planner::CellIndex& c : ground_cells) ground_free += map.Grid().Cell(c).state == planner::CellState::kFree;
  std::printf("root cells: %d of %zu obstacles; ground-only cells: %d of %zu free\n", roots_mapped, root_cells.size(),
              ground_free, ground_cells.size());
  std::printf("without the low-obstacle record: %d of %zu root cells obstacles\n", roots_in_voxels_only,
              root_cells.size());
  ASSERT_GE(root_cells.size(), 5U);
  EXPECT_LT(roots_in_voxels_only, roots_mapped);  // the record is what maps them
  EXPECT_GE(roots_mapped, static_cast<int>(0.9 * root_cells.size()));
  EXPECT_GE(ground_free, static_cast<int>(0.8 * ground_cells.size()));
}

}  // namespace
}  // namespace fpas::sim
