#include "fpas/app/film/frame_state.h"

#include <octomap/octomap.h>

#include <algorithm>
#include <array>
#include <bit>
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

/// OcTree::search for a run of keys that lie close together: each descent starts from the
/// deepest node the previous key's path shares with this one instead of the root (a 16-level
/// descent is most of a lookup; neighbouring keys share all but the last few levels). Same
/// answers as search(); valid while the tree does not change.
class OcTreeLookup {
 public:
  explicit OcTreeLookup(const octomap::OcTree& tree) : tree_(tree) { path_[0] = tree.getRoot(); }

  bool IsOccupied(std::uint64_t packed) {
    const octomap::OcTreeNode* node = Search(packed);
    return node != nullptr && tree_.isNodeOccupied(node);
  }

 private:
  const octomap::OcTreeNode* Search(std::uint64_t packed) {
    if (path_[0] == nullptr) return nullptr;
    const octomap::OcTreeKey key(static_cast<std::uint16_t>(packed & 0xffff), static_cast<std::uint16_t>((packed >> 16) & 0xffff),
                                 static_cast<std::uint16_t>((packed >> 32) & 0xffff));
    const unsigned depth = tree_.getTreeDepth();
    // The node at depth d is fixed by the keys' bits above (depth - d): shared while those agree.
    const unsigned diff = static_cast<unsigned>((key[0] ^ last_[0]) | (key[1] ^ last_[1]) | (key[2] ^ last_[2]));
    int d = std::min(valid_depth_, static_cast<int>(depth) - static_cast<int>(std::bit_width(diff)));
    d = std::max(d, 0);
    last_ = key;
    for (; d < static_cast<int>(depth); ++d) {
      const octomap::OcTreeNode* node = path_[static_cast<std::size_t>(d)];
      const unsigned child = octomap::computeChildIdx(key, static_cast<int>(depth) - 1 - d);
      if (!tree_.nodeChildExists(node, child)) {
        valid_depth_ = d;
        return tree_.nodeHasChildren(node) ? nullptr : node;  // a pruned leaf covers the key
      }
      path_[static_cast<std::size_t>(d) + 1] = tree_.getNodeChild(node, child);
    }
    valid_depth_ = static_cast<int>(depth);
    return path_[depth];
  }

  const octomap::OcTree& tree_;
  std::array<const octomap::OcTreeNode*, 17> path_{};  // path_[d]: the last key's node at depth d
  octomap::OcTreeKey last_{0, 0, 0};
  int valid_depth_ = 0;  // path_[0..valid_depth_] belong to last_
};

std::uint64_t Pack(const octomap::OcTreeKey& k) { return PackVoxelKey(k[0], k[1], k[2]); }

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

std::uint64_t PackVoxelKey(std::uint16_t kx, std::uint16_t ky, std::uint16_t kz) {
  return static_cast<std::uint64_t>(kx) | (static_cast<std::uint64_t>(ky) << 16) | (static_cast<std::uint64_t>(kz) << 32);
}

Vec3 VoxelCenter(std::uint64_t key, double resolution_m) {
  // OcTreeBaseImpl::keyToCoord at the finest depth; tree_max_val = 2^15 for the 16-level tree.
  const auto coord = [&](std::uint64_t k) { return (static_cast<double>(static_cast<int>(k & 0xffff) - 32768) + 0.5) * resolution_m; };
  return {coord(key), coord(key >> 16), coord(key >> 32)};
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
  const octomap::OcTree& tree = map.Tree();
  const double resolution_m = tree.getResolution();
  std::vector<std::uint64_t> keys;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    if (it.getDepth() == tree.getTreeDepth()) {
      const std::uint64_t key = Pack(it.getKey());
      if (IsAboveGround(key, resolution_m, terrain)) keys.push_back(key);
      continue;
    }
    // A pruned node (only with map maintenance on): every finest voxel under it.
    const int n = static_cast<int>(std::lround(it.getSize() / resolution_m));
    const octomap::point3d c = it.getCoordinate();
    const double corner = -0.5 * it.getSize() + 0.5 * resolution_m;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < n; ++k) {
          const std::uint64_t key = Pack(tree.coordToKey(c.x() + corner + i * resolution_m, c.y() + corner + j * resolution_m,
                                                         c.z() + corner + k * resolution_m));
          if (IsAboveGround(key, resolution_m, terrain)) keys.push_back(key);
        }
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

FrameStateBuilder::FrameStateBuilder() : trail_(std::make_shared<std::vector<Eigen::Vector3f>>()) {}

void FrameStateBuilder::UpdateVoxels(const EpisodeView& view) {
  const planner::OccupancyMap& map = view.planner.Map();
  const std::size_t scans = map.ScanCount();
  if (voxels_ != nullptr && scans == scans_seen_) return;
  const double resolution_m = map.Tree().getResolution();
  std::vector<std::uint64_t> keys;
  if (voxels_ == nullptr || scans != scans_seen_ + 1 || view.last_scan.size() == 0) {
    // Frames slower than scans (or the first one): walk the whole tree.
    keys = OccupiedVoxelsAboveGround(map, view.world.terrain);
  } else {
    const octomap::OcTree& tree = map.Tree();
    OcTreeLookup lookup(tree);
    const std::vector<std::uint64_t>& before = voxels_->keys;
    // Freed voxels can only lie within the scan's free-space range (plus a voxel's diagonal).
    const Vec3 origin = view.last_scan.origin_world;
    const double reach_m = map.options().free_range_m + 2.0 * resolution_m;
    keys.reserve(before.size() + 64);
    for (std::uint64_t key : before) {
      if ((VoxelCenter(key, resolution_m) - origin).squaredNorm() > reach_m * reach_m || lookup.IsOccupied(key)) keys.push_back(key);
    }
    // New occupied voxels can only lie at the end points of the scan's returns.
    std::vector<std::uint64_t> candidates;
    candidates.reserve(view.last_scan.size());
    for (std::size_t i = 0; i < view.last_scan.size(); ++i) {
      if (!view.last_scan.is_return[i]) continue;
      const Eigen::Vector3f& p = view.last_scan.points_world[i];
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), key)) candidates.push_back(Pack(key));
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::vector<std::uint64_t> added;
    for (std::uint64_t key : candidates) {
      // Most returns are ground: the cheap height test first spares their lookups.
      if (IsAboveGround(key, resolution_m, view.world.terrain) && !std::binary_search(before.begin(), before.end(), key) &&
          lookup.IsOccupied(key)) {
        added.push_back(key);
      }
    }
    std::vector<std::uint64_t> merged(keys.size() + added.size());
    std::merge(keys.begin(), keys.end(), added.begin(), added.end(), merged.begin());
    keys = std::move(merged);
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
