#include "fpas/app/episode_video.h"

#include <octomap/octomap.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "fpas/app/sim_rig.h"
#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app {

using render::Color;

namespace {

constexpr Color kTerrain{0.42f, 0.52f, 0.34f, 1.0f};
constexpr Color kObstacle{0.62f, 0.58f, 0.52f, 1.0f};
constexpr Color kChassis{0.90f, 0.45f, 0.10f, 1.0f};
constexpr Color kWheel{0.12f, 0.12f, 0.12f, 1.0f};
constexpr Color kLidar{1.0f, 0.15f, 0.15f, 1.0f};
constexpr Color kLocalFrontier{1.0f, 0.9f, 0.1f, 1.0f};
constexpr Color kGlobalFrontier{1.0f, 0.5f, 0.0f, 1.0f};
constexpr Color kTree{0.35f, 0.75f, 1.0f, 0.6f};
constexpr Color kGraph{0.1f, 0.85f, 0.3f, 1.0f};
constexpr Color kPath{1.0f, 0.1f, 0.9f, 1.0f};
constexpr Color kTrail{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Color kGoal{0.95f, 0.1f, 0.1f, 0.9f};
constexpr Color kGoalDone{0.2f, 0.6f, 1.0f, 0.9f};

/// Occupied voxels coloured by height: blue low, through green, to red high (a jet ramp).
Color HeightColor(double z, double z_low, double z_high) {
  const double t = std::clamp((z - z_low) / std::max(z_high - z_low, 1e-6), 0.0, 1.0);
  const auto ramp = [](double x) { return static_cast<float>(std::clamp(1.5 - std::abs(4.0 * x), 0.0, 1.0)); };
  return {ramp(t - 0.75), ramp(t - 0.5), ramp(t - 0.25), 1.0f};
}

/// One batched mesh of coloured cubes (a draw call for all voxels, not one per voxel). Voxels of
/// the ground itself are left out (they would carpet the picture): only those standing above it.
std::shared_ptr<const render::Mesh> VoxelMesh(const octomap::OcTree& tree, const worlds::HeightGrid& terrain,
                                              const Vec3& center, double radius_m) {
  auto mesh = std::make_shared<render::Mesh>();
  const render::Mesh& cube = *render::UnitCube();
  const octomap::point3d min(static_cast<float>(center.x() - radius_m), static_cast<float>(center.y() - radius_m),
                             static_cast<float>(center.z() - 5.0));
  const octomap::point3d max(static_cast<float>(center.x() + radius_m), static_cast<float>(center.y() + radius_m),
                             static_cast<float>(center.z() + 5.0));
  for (auto it = tree.begin_leafs_bbx(min, max), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    const double ground_z = terrain.HeightAt(Vec2(c.x(), c.y()));
    if (c.z() < ground_z + 0.3) continue;
    const float half = static_cast<float>(0.5 * it.getSize());
    const Color color = HeightColor(c.z() - ground_z, 0.3, 3.0);
    for (std::size_t k = 0; k < cube.positions.size(); ++k) {
      mesh->positions.emplace_back(c.x() + half * cube.positions[k].x(), c.y() + half * cube.positions[k].y(),
                                   c.z() + half * cube.positions[k].z());
      mesh->normals.push_back(cube.normals[k]);
      mesh->colors.push_back(color);
    }
  }
  return mesh;
}

Eigen::Vector3f F(const Vec3& v) { return v.cast<float>(); }

}  // namespace

CameraMode ParseCameraMode(const std::string& name) {
  if (name == "chase") return CameraMode::kChase;
  if (name == "top") return CameraMode::kTop;
  if (name == "overview") return CameraMode::kOverview;
  throw InputError("unknown camera '" + name + "'; cameras: chase, top, overview");
}

void ParseResolution(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 || h < 16 || w > 7680 || h > 4320 ||
      w % 2 != 0 || h % 2 != 0) {
    throw InputError("--resolution '" + text + "': expected WIDTHxHEIGHT with even sides from 16x16 to 7680x4320");
  }
  *width = w;
  *height = h;
}

EpisodeVideo::EpisodeVideo(const worlds::WorldSpec& world, const VideoSettings& settings) : settings_(settings) {
  if (settings_.file.extension() != ".mp4") throw InputError("--video '" + settings_.file.string() + "': the file must end in .mp4");
  renderer_ = std::make_unique<render::OsMesaRenderer>(settings_.width, settings_.height);
  encoder_ = std::make_unique<render::VideoEncoder>(settings_.file, settings_.width, settings_.height, render::VideoOptions{.fps = settings_.fps});

  const worlds::TriangleMesh terrain = worlds::TriangulateTerrain(world.terrain);
  static_scene_.meshes.push_back(
      {render::MeshFromTriangles(terrain.vertices_m, terrain.triangles), Eigen::Isometry3d::Identity(), Vec3::Ones(), kTerrain});
  for (const worlds::BoxObstacle& box : world.boxes) {
    static_scene_.meshes.push_back({render::UnitCube(), box.T_world_box, box.half_extents_m, kObstacle});
  }
  for (const worlds::CylinderObstacle& c : world.cylinders) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = c.center_m;
    static_scene_.meshes.push_back({cylinder_mesh_, T, Vec3(c.radius_m, c.radius_m, 0.5 * c.height_m), kObstacle});
  }
  std::map<const worlds::TriangleMesh*, std::shared_ptr<const render::Mesh>> converted;
  for (const worlds::MeshInstance& m : world.meshes) {
    auto& mesh = converted[m.mesh.get()];
    if (!mesh) mesh = render::MeshFromTriangles(m.mesh->vertices_m, m.mesh->triangles);
    static_scene_.meshes.push_back({mesh, m.T_world_mesh, m.scale, kObstacle});
  }
}

EpisodeVideo::~EpisodeVideo() = default;

void EpisodeVideo::Finish() { encoder_->Finish(); }

render::Camera EpisodeVideo::NextCamera(const EpisodeView& view) {
  const vehicles::VehicleState state = view.rig.vehicle().State();
  const Vec3 vehicle = state.T_world_chassis.translation();
  const Vec3 heading(std::cos(state.pose.yaw_rad), std::sin(state.pose.yaw_rad), 0.0);
  render::Camera camera;
  Vec3 eye = vehicle, target = vehicle;
  switch (settings_.camera) {
    case CameraMode::kChase:
      // Low behind the vehicle: under forest canopies (from 2.2 m) and tunnel ceilings (2.8 m).
      eye = vehicle - 5.0 * heading + Vec3(0, 0, 1.6);
      target = vehicle + 4.0 * heading + Vec3(0, 0, 0.2);
      break;
    case CameraMode::kTop:
      eye = vehicle + Vec3(0, -0.01, 45.0);
      target = vehicle;
      camera.up = Vec3::UnitY();
      break;
    case CameraMode::kOverview: {
      const Vec2 center = 0.5 * (view.world.bounds.min_m + view.world.bounds.max_m);
      const double size = view.world.bounds.Size().maxCoeff();
      camera.eye_world = Vec3(center.x(), center.y() - 0.75 * size, 0.8 * size);
      camera.target_world = Vec3(center.x(), center.y(), 0.0);
      return camera;
    }
  }
  // Exponential smoothing in sim time (0.4 s) so the picture does not shake with the chassis.
  const double alpha = have_camera_ ? 1.0 - std::exp(-(1.0 / settings_.fps) / 0.4) : 1.0;
  smoothed_eye_ += alpha * (eye - smoothed_eye_);
  smoothed_target_ += alpha * (target - smoothed_target_);
  have_camera_ = true;
  camera.eye_world = smoothed_eye_;
  camera.target_world = smoothed_target_;
  return camera;
}

void EpisodeVideo::OnFrame(const EpisodeView& view) {
  const Stopwatch timer;
  render::Scene scene = static_scene_;
  scene.camera = NextCamera(view);
  const vehicles::RaycastVehicle& vehicle = view.rig.vehicle();
  const vehicles::VehicleParams& p = vehicle.params();
  const vehicles::VehicleState state = vehicle.State();

  // The vehicle: body and wheels at their Bullet transforms.
  Eigen::Isometry3d T_body = state.T_world_chassis;
  T_body.translate(Vec3(0, 0, p.ground_clearance_m + 0.5 * p.body_height_m - p.center_of_mass_height_m));
  scene.meshes.push_back({render::UnitCube(), T_body, 0.5 * Vec3(p.body_length_m, p.body_width_m, p.body_height_m), kChassis});
  for (int w = 0; w < 4; ++w) {
    Eigen::Isometry3d T_wheel = vehicle.T_world_wheel(w);
    // Bullet's wheel frame has the axle along its local -y (our axle); the unit cylinder is along z.
    T_wheel.rotate(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));
    scene.meshes.push_back({wheel_mesh_, T_wheel, Vec3(p.wheel_radius_m, p.wheel_radius_m, 0.5 * p.wheel_width_m), kWheel});
  }

  // The map: occupied voxels near the vehicle, coloured by height.
  const Vec3 vehicle_position = state.T_world_chassis.translation();
  scene.meshes.push_back({VoxelMesh(view.planner.Map().Tree(), view.world.terrain, vehicle_position, 30.0), Eigen::Isometry3d::Identity(), Vec3::Ones(), {}});

  // The current LiDAR returns.
  render::PointSet lidar{{}, {}, kLidar, 2.0f};
  for (std::size_t i = 0; i < view.last_scan.size(); ++i) {
    if (view.last_scan.is_return[i]) lidar.points_world.push_back(view.last_scan.points_world[i]);
  }
  scene.points.push_back(std::move(lidar));

  const planner::PlannerDiagnostics& d = view.planner.Diagnostics();
  const Vec3 lift(0, 0, 0.15);
  render::PointSet local{{}, {}, kLocalFrontier, 5.0f}, global{{}, {}, kGlobalFrontier, 5.0f};
  for (const Vec3& f : d.local_frontiers) local.points_world.push_back(F(f + lift));
  for (const Vec3& f : d.global_frontiers) global.points_world.push_back(F(f + lift));
  scene.points.push_back(std::move(local));
  scene.points.push_back(std::move(global));

  render::LineSet tree{{}, kTree, 1.0f};
  for (std::size_t i = 0; i < d.tree_nodes.size() && i < d.tree_parents.size(); ++i) {
    if (d.tree_parents[i] < 0) continue;
    tree.vertices_world.push_back(F(d.tree_nodes[i] + lift));
    tree.vertices_world.push_back(F(d.tree_nodes[static_cast<std::size_t>(d.tree_parents[i])] + lift));
  }
  scene.lines.push_back(std::move(tree));
  render::LineSet graph{{}, kGraph, 1.5f};
  for (const auto& [a, b] : d.graph_edges) {
    graph.vertices_world.push_back(F(d.graph_nodes[static_cast<std::size_t>(a)] + 2.0 * lift));
    graph.vertices_world.push_back(F(d.graph_nodes[static_cast<std::size_t>(b)] + 2.0 * lift));
  }
  scene.lines.push_back(std::move(graph));
  render::PointSet graph_nodes{{}, {}, kGraph, 4.0f};
  for (const Vec3& n : d.graph_nodes) graph_nodes.points_world.push_back(F(n + 2.0 * lift));
  scene.points.push_back(std::move(graph_nodes));

  const double ground_z = vehicle_position.z() - p.center_of_mass_height_m;
  render::LineSet path{{}, kPath, 3.0f};
  for (std::size_t i = 1; i < d.path.size(); ++i) {
    path.vertices_world.push_back(F(Vec3(d.path[i - 1].x(), d.path[i - 1].y(), ground_z + 0.3)));
    path.vertices_world.push_back(F(Vec3(d.path[i].x(), d.path[i].y(), ground_z + 0.3)));
  }
  scene.lines.push_back(std::move(path));
  render::LineSet trail{{}, kTrail, 2.0f};
  for (std::size_t i = 1; i < view.trajectory.size(); ++i) {
    trail.vertices_world.push_back(F(view.trajectory[i - 1].position_m));
    trail.vertices_world.push_back(F(view.trajectory[i].position_m));
  }
  scene.lines.push_back(std::move(trail));

  for (std::size_t g = 0; g < view.world.goals.size(); ++g) {
    const Vec2& goal = view.world.goals[g];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Vec3(goal.x(), goal.y(), view.world.terrain.HeightAt(goal) + 1.5);
    scene.meshes.push_back({cylinder_mesh_, T, Vec3(0.4, 0.4, 1.5), g < view.goal_index ? kGoalDone : kGoal});
  }

  const char* stage = planner::ToString(d.stage);
  char line[4][96];
  std::snprintf(line[0], sizeof line[0], "t %.1f s   goal %zu/%zu", view.time_s, std::min(view.goal_index + 1, view.world.goals.size()),
                view.world.goals.size());
  std::snprintf(line[1], sizeof line[1], "stage %s", stage);
  std::snprintf(line[2], sizeof line[2], "distance %.1f m", view.travel_distance_m);
  std::snprintf(line[3], sizeof line[3], "planner %.2f ms   graph %zu", view.last_plan_ms, d.graph_node_count);
  scene.hud_lines = {line[0], line[1], line[2], line[3]};

  encoder_->AddFrame(renderer_->Render(scene));
  render_s_ += timer.ElapsedSeconds();
}

}  // namespace fpas::app
