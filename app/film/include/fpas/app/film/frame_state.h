#pragma once
// What one video frame shows, as plain data: the vehicle's chassis and wheel transforms, the
// current LiDAR returns, the map's occupied voxels, the planner's frontiers, tree, graph and path,
// the trail driven so far and the HUD values. The live video renders FrameStates built from the
// running episode; the episode log stores them, so `fpas render` draws exactly the same frames
// afterwards without re-running physics or planner.

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "fpas/app/harness/episode.h"
#include "fpas/vehicles/vehicle_params.h"

namespace fpas::app {

/// A rigid transform at float precision (a frame needs no more; the log stores it bit-exact).
struct RigidPose {
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();

  static RigidPose From(const Eigen::Isometry3d& T);
  Eigen::Isometry3d ToIsometry() const;
  bool operator==(const RigidPose& other) const;
};

/// The vehicle's drawn dimensions (constant over a run; from VehicleParams).
struct VehicleShape {
  double body_length_m = 0.8;
  double body_width_m = 0.6;
  double body_height_m = 0.3;
  double ground_clearance_m = 0.12;
  double center_of_mass_height_m = 0.2;
  double wheel_radius_m = 0.12;
  double wheel_width_m = 0.08;

  static VehicleShape Of(const vehicles::VehicleParams& params);
};

/// The map's occupied voxels standing above the ground (0.3 m over the terrain; ground voxels
/// would carpet the picture), as OcTree keys at the map's finest depth packed x | y << 16 | z << 32,
/// sorted. Frames share one set until the map changes.
struct VoxelSet {
  double resolution_m = 0.3;
  std::vector<std::uint64_t> keys;
};
std::uint64_t PackVoxelKey(std::uint16_t kx, std::uint16_t ky, std::uint16_t kz);
/// Centre of a packed key's voxel (OctoMap's key-to-coordinate rule at the finest depth).
Vec3 VoxelCenter(std::uint64_t key, double resolution_m);

/// LiDAR returns are kept as offsets from the sensor origin in centimetres: invisible at any
/// video resolution, and it keeps a forest run's log to a few MB (docs/rendering.md).
inline constexpr double kLidarQuantumM = 0.01;
using LidarOffset = std::array<std::int16_t, 3>;

struct FrameState {
  // HUD.
  double time_s = 0.0;
  std::uint32_t goal_index = 0;  ///< 0-based goal being driven to (== goal count when all are reached)
  double travel_distance_m = 0.0;
  double planner_ms = 0.0;       ///< the last planning cycle
  planner::Stage stage = planner::Stage::kNone;
  std::uint32_t graph_node_count = 0;
  // The vehicle at its Bullet transforms.
  RigidPose chassis;              ///< centre of mass
  std::array<RigidPose, 4> wheels;  ///< Bullet's wheel frames (axle along local y)
  // The current scan's returns (what the planner inserted).
  Eigen::Vector3f lidar_origin_world = Eigen::Vector3f::Zero();
  std::vector<LidarOffset> lidar_returns;
  // The planner's state (world frame, z = ground).
  std::vector<Eigen::Vector3f> local_frontiers;
  std::vector<Eigen::Vector3f> global_frontiers;
  std::vector<Eigen::Vector3f> tree_nodes;
  std::vector<std::int32_t> tree_parents;  ///< -1 for the root
  std::vector<Eigen::Vector3f> graph_nodes;
  std::vector<std::pair<std::int32_t, std::int32_t>> graph_edges;
  std::vector<Eigen::Vector2f> path;
  // The trail driven so far: the first trail_size points of a buffer that only grows, shared by
  // every frame of a run (a copy per frame would cost O(run length)).
  std::shared_ptr<const std::vector<Eigen::Vector3f>> trail;
  std::size_t trail_size = 0;
  std::shared_ptr<const VoxelSet> voxels;

  Eigen::Vector3f LidarReturnWorld(std::size_t i) const;
};

/// Same content (pointers compared by what they point to); for tests of the log round trip.
bool SameFrame(const FrameState& a, const FrameState& b);

/// Every occupied voxel of the map standing above the terrain, by walking the whole OcTree. The
/// reference the incremental tracker is tested against, and its fallback.
std::vector<std::uint64_t> OccupiedVoxelsAboveGround(const planner::OccupancyMap& map, const worlds::HeightGrid& terrain);

/// Builds FrameStates from the live episode. Keeps the voxel set up to date incrementally: a scan
/// can only make voxels occupied at its returns' end points and free within its free-space range,
/// so only those are looked up in the OcTree (a full walk per frame would slow the run).
class FrameStateBuilder {
 public:
  FrameStateBuilder();
  FrameState Capture(const EpisodeView& view);

 private:
  void UpdateVoxels(const EpisodeView& view);

  std::shared_ptr<std::vector<Eigen::Vector3f>> trail_;
  std::shared_ptr<const VoxelSet> voxels_;
  std::size_t scans_seen_ = 0;
  // The last scan, quantized (a scan shows in several frames).
  std::shared_ptr<const std::vector<LidarOffset>> lidar_returns_;
  double lidar_stamp_s_ = 0.0;
  std::size_t lidar_rays_ = 0;
  Eigen::Vector3f lidar_origin_ = Eigen::Vector3f::Zero();
};

/// Anything that takes frames (the video, the episode log) at its own rate of simulated time.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual double frame_rate_hz() const = 0;
  virtual void Consume(const FrameState& frame) = 0;
};

/// The episode observer that films: builds one FrameState per frame and hands it to every sink
/// whose next frame is due, so the video and the log see identical frames.
class FrameCapture final : public EpisodeObserver {
 public:
  /// The sinks are borrowed and must outlive the run.
  explicit FrameCapture(std::vector<FrameSink*> sinks);
  double frame_rate_hz() const override { return rate_hz_; }
  void OnFrame(const EpisodeView& view) override;
  /// Seconds spent building frames (the sinks time their own work).
  double capture_seconds() const { return capture_s_; }

 private:
  std::vector<FrameSink*> sinks_;
  std::vector<std::int64_t> frames_;  // per sink
  double rate_hz_ = 0.0;
  FrameStateBuilder builder_;
  double capture_s_ = 0.0;
};

}  // namespace fpas::app
