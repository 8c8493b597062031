#include "fpas/app/film/frame_state.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fpas/app/harness/sim_rig.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app {

namespace {

/// Voxels closer than this above the terrain are the ground itself and are not drawn.
constexpr double kAboveGroundM = 0.3;

Eigen::Vector3f F(const Vec3& v) { return v.cast<float>(); }

bool IsAboveGround(std::uint64_t key, double resolution_m, const worlds::HeightGrid& terrain) {
  const Vec3 c = VoxelCenter(key, resolution_m);
  return c.z() >= terrain.HeightAt(c.head<2>()) + kAboveGroundM;
}


}  // namespace

RigidPose RigidPose::From(const Eigen::Isometry3d& T) {
  return {T.translation().cast<float>(), Eigen::Quaterniond(T.linear()).cast<float>()};
}

Eigen::Isometry3d RigidPose::ToIsometry() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation.cast<double>().normalized().toRotationMatrix();
  T.translation() = translation.cast<double>();
  return T;
}

bool RigidPose::operator==(const RigidPose& other) const {
  return translation == other.translation && rotation.coeffs() == other.rotation.coeffs();
}

VehicleShape VehicleShape::Of(const vehicles::VehicleParams& p) {
  return {p.body_length_m,          p.body_width_m,   p.body_height_m, p.ground_clearance_m,
          p.center_of_mass_height_m, p.wheel_radius_m, p.wheel_width_m};
}

// The map's one voxel key packing and centre (planner::VoxelKey), for the keys the sets carry.
std::uint64_t PackVoxelKey(std::uint16_t kx, std::uint16_t ky, std::uint16_t kz) { return planner::VoxelKey{kx, ky, kz}.Packed(); }

Vec3 VoxelCenter(std::uint64_t key, double resolution_m) {
  return planner::VoxelCenter(planner::VoxelKey::FromPacked(key), resolution_m);
}

Eigen::Vector3f FrameState::LidarReturnWorld(std::size_t i) const {
  const LidarOffset& o = lidar_returns[i];
  return lidar_origin_world + static_cast<float>(kLidarQuantumM) * Eigen::Vector3f(o[0], o[1], o[2]);
}

bool SameFrame(const FrameState& a, const FrameState& b) {
  const auto same_trail = [&] {
    if (a.trail_size != b.trail_size) return false;
    if (a.trail_size == 0) return true;
    if (a.trail == nullptr || b.trail == nullptr || a.trail->size() < a.trail_size || b.trail->size() < b.trail_size) return false;
    return std::equal(a.trail->begin(), a.trail->begin() + static_cast<std::ptrdiff_t>(a.trail_size), b.trail->begin());
  };
  const auto same_voxels = [&] {  // no set and an empty set look alike
    const bool a_empty = a.voxels == nullptr || a.voxels->keys.empty(), b_empty = b.voxels == nullptr || b.voxels->keys.empty();
    if (a_empty || b_empty) return a_empty == b_empty;
    return a.voxels->resolution_m == b.voxels->resolution_m && a.voxels->keys == b.voxels->keys;
  };
  return a.time_s == b.time_s && a.goal_index == b.goal_index && a.travel_distance_m == b.travel_distance_m &&
         a.planner_ms == b.planner_ms && a.stage == b.stage && a.graph_node_count == b.graph_node_count && a.chassis == b.chassis &&
         a.wheels == b.wheels && a.lidar_origin_world == b.lidar_origin_world && a.lidar_returns == b.lidar_returns &&
         a.local_frontiers == b.local_frontiers && a.global_frontiers == b.global_frontiers && a.tree_nodes == b.tree_nodes &&
         a.tree_parents == b.tree_parents && a.graph_nodes == b.graph_nodes && a.graph_edges == b.graph_edges && a.path == b.path &&
         same_trail() && same_voxels();
}

std::vector<std::uint64_t> OccupiedVoxelsAboveGround(const planner::OccupancyMap& map, const worlds::HeightGrid& terrain) {
  const double resolution_m = map.options().resolution_m;
  std::vector<std::uint64_t> keys;
  map.ForEachOccupiedVoxel([&](const planner::VoxelKey& voxel) {
    const std::uint64_t key = voxel.Packed();
    if (IsAboveGround(key, resolution_m, terrain)) keys.push_back(key);
  });
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

FrameStateBuilder::FrameStateBuilder() : trail_(std::make_shared<std::vector<Eigen::Vector3f>>()) {}

void FrameStateBuilder::UpdateVoxels(const EpisodeView& view) {
  const planner::OccupancyMap& map = view.planner.Map();
  const std::size_t scans = map.ScanCount();
  if (voxels_ != nullptr && scans == scans_seen_) return;
  const double resolution_m = map.options().resolution_m;
  std::vector<std::uint64_t> keys;
  if (voxels_ == nullptr || scans != scans_seen_ + 1) {
    // Frames slower than scans (or the first one): walk the whole tree.
    keys = OccupiedVoxelsAboveGround(map, view.world.terrain);
  } else {
    // One scan since the last frame: the voxels it changed are the only difference.
    std::vector<std::uint64_t> freed;
    std::vector<std::uint64_t> added;
    for (const planner::VoxelChange& change : map.LastChangedVoxels()) {
      const std::uint64_t key = change.key.Packed();
      if (change.state != planner::VoxelState::kOccupied) {
        freed.push_back(key);
      } else if (IsAboveGround(key, resolution_m, view.world.terrain)) {
        added.push_back(key);
      }
    }
    std::sort(freed.begin(), freed.end());
    std::sort(added.begin(), added.end());
    const std::vector<std::uint64_t>& before = voxels_->keys;
    std::vector<std::uint64_t> kept;
    kept.reserve(before.size());
    std::set_difference(before.begin(), before.end(), freed.begin(), freed.end(), std::back_inserter(kept));
    keys.reserve(kept.size() + added.size());
    std::set_union(kept.begin(), kept.end(), added.begin(), added.end(), std::back_inserter(keys));
  }
  scans_seen_ = scans;
  if (voxels_ == nullptr || keys != voxels_->keys) voxels_ = std::make_shared<const VoxelSet>(VoxelSet{resolution_m, std::move(keys)});
}

FrameState FrameStateBuilder::Capture(const EpisodeView& view) {
  FrameState f;
  f.time_s = view.time_s;
  f.goal_index = static_cast<std::uint32_t>(view.goal_index);
  f.travel_distance_m = view.travel_distance_m;
  f.planner_ms = view.last_plan_ms;
  const planner::PlannerDiagnostics& d = view.planner.Diagnostics();
  f.stage = d.stage;
  f.graph_node_count = static_cast<std::uint32_t>(d.graph_node_count);

  const vehicles::RaycastVehicle& vehicle = view.rig.vehicle();
  f.chassis = RigidPose::From(vehicle.State().T_world_chassis);
  for (int w = 0; w < 4; ++w) f.wheels[static_cast<std::size_t>(w)] = RigidPose::From(vehicle.T_world_wheel(w));

  // A scan lasts several frames: quantize it once.
  const PointScan& scan = view.last_scan;
  if (lidar_returns_ == nullptr || scan.stamp_s != lidar_stamp_s_ || scan.size() != lidar_rays_ ||
      scan.origin_world.cast<float>() != lidar_origin_) {
    lidar_stamp_s_ = scan.stamp_s;
    lidar_rays_ = scan.size();
    lidar_origin_ = scan.origin_world.cast<float>();
    auto returns = std::make_shared<std::vector<LidarOffset>>();
    returns->reserve(scan.ReturnCount());
    constexpr double kLimit = std::numeric_limits<std::int16_t>::max();
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!scan.is_return[i]) continue;
      const Eigen::Vector3d offset = (scan.points_world[i] - lidar_origin_).cast<double>() / kLidarQuantumM;
      if (offset.cwiseAbs().maxCoeff() > kLimit) continue;  // beyond 327 m: no LiDAR reaches there
      returns->push_back({static_cast<std::int16_t>(std::lround(offset.x())), static_cast<std::int16_t>(std::lround(offset.y())),
                          static_cast<std::int16_t>(std::lround(offset.z()))});
    }
    lidar_returns_ = std::move(returns);
  }
  f.lidar_origin_world = lidar_origin_;
  f.lidar_returns = *lidar_returns_;

  const auto to_float = [](const std::vector<Vec3>& points) {
    std::vector<Eigen::Vector3f> out;
    out.reserve(points.size());
    for (const Vec3& p : points) out.push_back(F(p));
    return out;
  };
  f.local_frontiers = to_float(d.local_frontiers);
  f.global_frontiers = to_float(d.global_frontiers);
  f.tree_nodes = to_float(d.tree_nodes);
  f.tree_parents.assign(d.tree_parents.begin(), d.tree_parents.end());
  f.graph_nodes = to_float(d.graph_nodes);
  f.graph_edges.reserve(d.graph_edges.size());
  for (const auto& [a, b] : d.graph_edges) f.graph_edges.emplace_back(a, b);
  f.path.reserve(d.path.size());
  for (const Vec2& p : d.path) f.path.push_back(p.cast<float>());

  for (std::size_t i = trail_->size(); i < view.trajectory.size(); ++i) trail_->push_back(F(view.trajectory[i].position_m));
  f.trail = trail_;
  f.trail_size = trail_->size();

  UpdateVoxels(view);
  f.voxels = voxels_;
  return f;
}

FrameCapture::FrameCapture(std::vector<FrameSink*> sinks) : sinks_(std::move(sinks)), frames_(sinks_.size(), 0) {
  for (const FrameSink* sink : sinks_) rate_hz_ = std::max(rate_hz_, sink->frame_rate_hz());
  if (sinks_.empty() || !(rate_hz_ > 0.0)) throw std::logic_error("FrameCapture needs at least one sink with a positive frame rate");
}

void FrameCapture::OnFrame(const EpisodeView& view) {
  std::vector<FrameSink*> due;
  for (std::size_t i = 0; i < sinks_.size(); ++i) {
    if (view.time_s >= static_cast<double>(frames_[i]) / sinks_[i]->frame_rate_hz()) {
      due.push_back(sinks_[i]);
      ++frames_[i];
    }
  }
  if (due.empty()) return;
  const Stopwatch timer;
  const FrameState frame = builder_.Capture(view);
  capture_s_ += timer.ElapsedSeconds();
  for (FrameSink* sink : due) sink->Consume(frame);
}

}  // namespace fpas::app
