#include "fpas/app/film/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "fpas/common/error.h"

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

/// Voxels are drawn in square tiles of this size (one cached mesh each, rebuilt only when its
/// voxels change), for the tiles within kVoxelRadiusM of the vehicle: what the cameras near it
/// show, at a cost per frame that does not grow with the map.
constexpr double kVoxelTileM = 8.0;
constexpr double kVoxelRadiusM = 30.0;
/// Top and overview cameras leave out what hangs at least this high over the ground (ceilings).
constexpr double kCeilingCutawayHeightM = 2.0;

/// Occupied voxels coloured by height: blue low, through green, to red high (a jet ramp).
Color HeightColor(double z, double z_low, double z_high) {
  const double t = std::clamp((z - z_low) / std::max(z_high - z_low, 1e-6), 0.0, 1.0);
  const auto ramp = [](double x) { return static_cast<float>(std::clamp(1.5 - std::abs(4.0 * x), 0.0, 1.0)); };
  return {ramp(t - 0.75), ramp(t - 0.5), ramp(t - 0.25), 1.0f};
}

/// One batched mesh of coloured cubes (one draw call for a tile's voxels, not one per voxel).
/// max_height_m: voxels at least this high above the terrain are left out (the ceiling cutaway).
std::shared_ptr<const render::Mesh> VoxelMesh(const std::vector<std::uint64_t>& keys, double resolution_m,
                                              const worlds::HeightGrid& terrain, double max_height_m) {
  auto mesh = std::make_shared<render::Mesh>();
  const render::Mesh& cube = *render::UnitCube();
  const float half = static_cast<float>(0.5 * resolution_m);
  mesh->positions.reserve(keys.size() * cube.positions.size());
  mesh->normals.reserve(keys.size() * cube.positions.size());
  mesh->colors.reserve(keys.size() * cube.positions.size());
  for (std::uint64_t key : keys) {
    const Vec3 c = VoxelCenter(key, resolution_m);
    const double height_m = c.z() - terrain.HeightAt(c.head<2>());
    if (height_m >= max_height_m) continue;
    const Color color = HeightColor(height_m, 0.3, 3.0);
    const Eigen::Vector3f cf = c.cast<float>();
    for (std::size_t k = 0; k < cube.positions.size(); ++k) {
      mesh->positions.push_back(cf + half * cube.positions[k]);
      mesh->normals.push_back(cube.normals[k]);
      mesh->colors.push_back(color);
    }
  }
  return mesh;
}

std::pair<int, int> TileOf(const Vec3& p_world) {
  return {static_cast<int>(std::floor(p_world.x() / kVoxelTileM)), static_cast<int>(std::floor(p_world.y() / kVoxelTileM))};
}

/// Heading of a chassis pose: its forward axis in the x-y plane (as VehicleState computes it).
double HeadingOf(const Eigen::Isometry3d& T_world_chassis) {
  const Vec3 forward = T_world_chassis.linear().col(0);
  return std::atan2(forward.y(), forward.x());
}

/// The scan's returns, the frontiers, the RRT and the global graph, lifted over the ground.
void AddPlannerState(const FrameState& frame, render::Scene& scene) {
  render::PointSet lidar{{}, {}, kLidar, 2.0f};
  lidar.points_world.reserve(frame.lidar_returns.size());
  for (std::size_t i = 0; i < frame.lidar_returns.size(); ++i) lidar.points_world.push_back(frame.LidarReturnWorld(i));
  scene.points.push_back(std::move(lidar));

  const Eigen::Vector3f lift(0, 0, 0.15f);
  render::PointSet local{{}, {}, kLocalFrontier, 5.0f}, global{{}, {}, kGlobalFrontier, 5.0f};
  for (const Eigen::Vector3f& f : frame.local_frontiers) local.points_world.push_back(f + lift);
  for (const Eigen::Vector3f& f : frame.global_frontiers) global.points_world.push_back(f + lift);
  scene.points.push_back(std::move(local));
  scene.points.push_back(std::move(global));

  render::LineSet tree{{}, kTree, 1.0f};
  for (std::size_t i = 0; i < frame.tree_nodes.size() && i < frame.tree_parents.size(); ++i) {
    const std::int32_t parent = frame.tree_parents[i];
    if (parent < 0 || static_cast<std::size_t>(parent) >= frame.tree_nodes.size()) continue;
    tree.vertices_world.push_back(frame.tree_nodes[i] + lift);
    tree.vertices_world.push_back(frame.tree_nodes[static_cast<std::size_t>(parent)] + lift);
  }
  scene.lines.push_back(std::move(tree));
  render::LineSet graph{{}, kGraph, 1.5f};
  for (const auto& [a, b] : frame.graph_edges) {
    if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= frame.graph_nodes.size() || static_cast<std::size_t>(b) >= frame.graph_nodes.size()) {
      continue;
    }
    graph.vertices_world.push_back(frame.graph_nodes[static_cast<std::size_t>(a)] + 2.0f * lift);
    graph.vertices_world.push_back(frame.graph_nodes[static_cast<std::size_t>(b)] + 2.0f * lift);
  }
  scene.lines.push_back(std::move(graph));
  render::PointSet graph_nodes{{}, {}, kGraph, 4.0f};
  for (const Eigen::Vector3f& n : frame.graph_nodes) graph_nodes.points_world.push_back(n + 2.0f * lift);
  scene.points.push_back(std::move(graph_nodes));
}

/// The planned path (at path_z) and the trail driven so far.
void AddPathAndTrail(const FrameState& frame, float path_z, render::Scene& scene) {
  render::LineSet path{{}, kPath, 3.0f};
  for (std::size_t i = 1; i < frame.path.size(); ++i) {
    path.vertices_world.emplace_back(frame.path[i - 1].x(), frame.path[i - 1].y(), path_z);
    path.vertices_world.emplace_back(frame.path[i].x(), frame.path[i].y(), path_z);
  }
  scene.lines.push_back(std::move(path));
  render::LineSet trail{{}, kTrail, 2.0f};
  if (frame.trail != nullptr) {
    const std::size_t n = std::min(frame.trail_size, frame.trail->size());
    for (std::size_t i = 1; i < n; ++i) {
      trail.vertices_world.push_back((*frame.trail)[i - 1]);
      trail.vertices_world.push_back((*frame.trail)[i]);
    }
  }
  scene.lines.push_back(std::move(trail));
}

std::vector<std::string> HudLines(const FrameState& frame, std::size_t goal_count) {
  char line[4][96];
  std::snprintf(line[0], sizeof line[0], "t %.1f s   goal %zu/%zu", frame.time_s,
                std::min(static_cast<std::size_t>(frame.goal_index) + 1, goal_count), goal_count);
  std::snprintf(line[1], sizeof line[1], "stage %s", planner::ToString(frame.stage));
  std::snprintf(line[2], sizeof line[2], "distance %.1f m", frame.travel_distance_m);
  std::snprintf(line[3], sizeof line[3], "planner %.2f ms   graph %u", frame.planner_ms, frame.graph_node_count);
  return {line[0], line[1], line[2], line[3]};
}

}  // namespace

CameraMode ParseCameraMode(const std::string& name) {
  if (name == "chase") return CameraMode::kChase;
  if (name == "top") return CameraMode::kTop;
  if (name == "overview") return CameraMode::kOverview;
  throw InputError("unknown camera '" + name + "'; cameras: chase, top, overview");
}

const char* ToString(CameraMode mode) {
  switch (mode) {
    case CameraMode::kChase: return "chase";
    case CameraMode::kTop: return "top";
    case CameraMode::kOverview: return "overview";
  }
  return "?";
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

FrameRenderer::FrameRenderer(const worlds::WorldSpec& world, const VehicleShape& vehicle, const FrameRenderSettings& settings)
    : world_(world),
      vehicle_(vehicle),
      settings_(settings),
      wheel_mesh_(render::UnitCylinder(12)),
      cylinder_mesh_(render::UnitCylinder(16)) {
  if (!(settings_.fps > 0.0) || !std::isfinite(settings_.fps)) {
    throw InputError("video frame rate " + std::to_string(settings_.fps) + ": must be positive");
  }
  renderer_ = std::make_unique<render::OsMesaRenderer>(settings_.width, settings_.height);
  const worlds::TriangleMesh terrain = worlds::TriangulateTerrain(world.terrain);
  static_scene_.meshes.push_back(
      {render::MeshFromTriangles(terrain.vertices_m, terrain.triangles), Eigen::Isometry3d::Identity(), Vec3::Ones(), kTerrain});
  // Cutaway for the cameras above: anything whose underside is this far above the ground under it
  // (a tunnel's or a garage's ceiling, a roof) hides the vehicle from up there, so it is not drawn.
  const bool cut_away_ceilings = settings_.camera != CameraMode::kChase;
  auto overhead = [&](const Vec3& lowest_point_m, const Vec3& centre_m) {
    return cut_away_ceilings && lowest_point_m.z() - world.terrain.HeightAt(centre_m.head<2>()) >= kCeilingCutawayHeightM;
  };
  for (const worlds::BoxObstacle& box : world.boxes) {
    const Vec3 centre = box.T_world_box.translation();
    const double half_height_m = (box.T_world_box.linear().cwiseAbs() * box.half_extents_m).z();
    if (overhead(centre - Vec3(0, 0, half_height_m), centre)) continue;
    static_scene_.meshes.push_back({render::UnitCube(), box.T_world_box, box.half_extents_m, kObstacle});
  }
  for (const worlds::CylinderObstacle& c : world.cylinders) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = c.center_m;
    static_scene_.meshes.push_back({cylinder_mesh_, T, Vec3(c.radius_m, c.radius_m, 0.5 * c.height_m), kObstacle});
  }
  std::map<const worlds::TriangleMesh*, std::shared_ptr<const render::Mesh>> converted;
  for (const worlds::MeshInstance& m : world.meshes) {
    if (cut_away_ceilings && !m.mesh->vertices_m.empty()) {
      Vec3 lowest = Vec3::Constant(std::numeric_limits<double>::infinity());
      Vec3 sum = Vec3::Zero();
      for (const auto& v : m.mesh->vertices_m) {
        const Vec3 p = m.T_world_mesh * (m.scale.cwiseProduct(v.cast<double>()));
        if (p.z() < lowest.z()) lowest = p;
        sum += p;
      }
      if (overhead(lowest, sum / static_cast<double>(m.mesh->vertices_m.size()))) continue;
    }
    auto& mesh = converted[m.mesh.get()];
    if (!mesh) mesh = render::MeshFromTriangles(m.mesh->vertices_m, m.mesh->triangles);
    static_scene_.meshes.push_back({mesh, m.T_world_mesh, m.scale, kObstacle});
  }
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::UpdateVoxelTiles(const std::shared_ptr<const VoxelSet>& set) {
  if (set == tiled_voxels_) return;
  tiled_voxels_ = set;
  const VoxelSet& voxels = *set;
  std::map<std::pair<int, int>, std::vector<std::uint64_t>> keys_by_tile;
  for (std::uint64_t key : voxels.keys) keys_by_tile[TileOf(VoxelCenter(key, voxels.resolution_m))].push_back(key);
  for (auto it = voxel_tiles_.begin(); it != voxel_tiles_.end();) {
    it = keys_by_tile.count(it->first) != 0 ? std::next(it) : voxel_tiles_.erase(it);
  }
  for (auto& [tile, keys] : keys_by_tile) {
    VoxelTile& cached = voxel_tiles_[tile];
    if (cached.mesh != nullptr && cached.keys == keys) continue;
    cached.mesh = VoxelMesh(keys, voxels.resolution_m, world_.terrain,
                            settings_.camera == CameraMode::kChase ? std::numeric_limits<double>::infinity() : kCeilingCutawayHeightM);
    cached.keys = std::move(keys);
  }
}

render::Camera FrameRenderer::NextCamera(const FrameState& frame) {
  const Eigen::Isometry3d T_world_chassis = frame.chassis.ToIsometry();
  const Vec3 vehicle = T_world_chassis.translation();
  const double yaw = HeadingOf(T_world_chassis);
  const Vec3 heading(std::cos(yaw), std::sin(yaw), 0.0);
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
      const Vec2 center = 0.5 * (world_.bounds.min_m + world_.bounds.max_m);
      const double size = world_.bounds.Size().maxCoeff();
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

void FrameRenderer::AddVehicle(const FrameState& frame, render::Scene& scene) const {
  const VehicleShape& v = vehicle_;
  // Body and wheels at their Bullet transforms.
  Eigen::Isometry3d T_body = frame.chassis.ToIsometry();
  T_body.translate(Vec3(0, 0, v.ground_clearance_m + 0.5 * v.body_height_m - v.center_of_mass_height_m));
  scene.meshes.push_back({render::UnitCube(), T_body, 0.5 * Vec3(v.body_length_m, v.body_width_m, v.body_height_m), kChassis});
  for (const RigidPose& wheel : frame.wheels) {
    Eigen::Isometry3d T_wheel = wheel.ToIsometry();
    // Bullet's wheel frame has the axle along its local -y (our axle); the unit cylinder is along z.
    T_wheel.rotate(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));
    scene.meshes.push_back({wheel_mesh_, T_wheel, Vec3(v.wheel_radius_m, v.wheel_radius_m, 0.5 * v.wheel_width_m), kWheel});
  }
}

void FrameRenderer::AddVoxels(const FrameState& frame, const Vec3& vehicle_position, render::Scene& scene) {
  // Occupied voxels near the vehicle, coloured by height.
  if (frame.voxels != nullptr) UpdateVoxelTiles(frame.voxels);
  const auto [lo_x, lo_y] = TileOf(vehicle_position - Vec3(kVoxelRadiusM, kVoxelRadiusM, 0));
  const auto [hi_x, hi_y] = TileOf(vehicle_position + Vec3(kVoxelRadiusM, kVoxelRadiusM, 0));
  for (auto it = voxel_tiles_.lower_bound({lo_x, lo_y}); it != voxel_tiles_.end() && it->first.first <= hi_x; ++it) {
    if (it->first.second < lo_y || it->first.second > hi_y) continue;
    scene.meshes.push_back({it->second.mesh, Eigen::Isometry3d::Identity(), Vec3::Ones(), {}});
  }
}

void FrameRenderer::AddGoals(const FrameState& frame, render::Scene& scene) const {
  for (std::size_t g = 0; g < world_.goals.size(); ++g) {
    const Vec2& goal = world_.goals[g];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Vec3(goal.x(), goal.y(), world_.terrain.HeightAt(goal) + 1.5);
    scene.meshes.push_back({cylinder_mesh_, T, Vec3(0.4, 0.4, 1.5), g < frame.goal_index ? kGoalDone : kGoal});
  }
}

const render::Image& FrameRenderer::Render(const FrameState& frame) {
  render::Scene scene = static_scene_;
  scene.camera = NextCamera(frame);
  const Vec3 vehicle_position = frame.chassis.ToIsometry().translation();
  AddVehicle(frame, scene);
  AddVoxels(frame, vehicle_position, scene);
  AddPlannerState(frame, scene);
  const float path_z = static_cast<float>(vehicle_position.z() - vehicle_.center_of_mass_height_m + 0.3);
  AddPathAndTrail(frame, path_z, scene);
  AddGoals(frame, scene);
  scene.hud_lines = HudLines(frame, world_.goals.size());
  return renderer_->Render(scene);
}

}  // namespace fpas::app
