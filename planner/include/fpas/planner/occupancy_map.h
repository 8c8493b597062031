#pragma once
// The planner's map: a real OctoMap OcTree built from LiDAR scans plus the 2.5D traversability
// view derived from it. Insertion is engineered for the closed loop's budget (see
// docs/algorithm.md, "Map insertion"): rays are cropped to the vehicle's height band, free space is
// cleared to a shorter range than hits are kept, ray keys are computed once and deduplicated, the
// OcTree is updated lazily with change detection, and only the voxel columns whose classification
// changed are re-derived into the 2.5D grid.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/common/scan.h"
#include "fpas/planner/ground_surface.h"
#include "fpas/planner/sub_cell_hits.h"
#include "fpas/planner/traversability_grid.h"

namespace octomap {
class OcTree;
}

namespace fpas::planner {

/// More key threads than this never pay (a scan is 5760 rays) and only risk the thread limit.
inline constexpr int kMaxKeyThreads = 64;

struct MapOptions {
  /// Voxel edge length. DSVP uses 0.35 m; 0.3 m keeps a 0.8 m wide door 2+ cells wide while the
  /// cost (distinct voxels touched per scan) stays within the budget.
  double resolution_m = 0.3;
  /// OctoMap sensor model (DSVP: 0.65 / 0.4); clamping keeps voxels able to flip back quickly.
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamping_min = 0.12;
  double clamping_max = 0.97;
  /// Height of the sensor origin above the ground under the vehicle: the reference ground height
  /// of a scan is origin.z - sensor_height_m.
  double sensor_height_m = 0.75;
  /// Rays clear free space only up to this range (hits are kept out to hit_range_m). The single
  /// biggest insertion-cost lever; it also sets the "sensor range" of the frontier logic.
  double free_range_m = 15.0;
  /// Hits farther than this are ignored (the LiDAR's 30 m).
  double hit_range_m = 30.0;
  /// Rays ending closer than this are dropped entirely: self-hits on the vehicle's own body (a
  /// VLP-16 reports nothing under ~0.3 m either).
  double min_range_m = 0.3;
  /// The height band, relative to the reference ground height, that is inserted and classified:
  /// [-ground_window_m, ground_window_m + clearance_height_m]. Ground is searched within
  /// +-ground_window_m (slopes / ramps up to that rise stay traversable); anything occupied within
  /// clearance_height_m above the ground is an obstacle, anything higher (ceiling, canopy) is not.
  double ground_window_m = 1.0;
  double clearance_height_m = 1.2;
  /// The band widens by tan(band_slope_deg) per metre of horizontal distance from the sensor, so
  /// terrain sloping up or down by that much stays inside it (ramps, hills), on top of the
  /// +-ground_window_m. 5 deg: a 10 deg ramp is classified out to ~11 m (beyond, its cells stay unknown until
  /// closer); 10 deg costs ~60% more insertion time (bench: BM_InsertScan band_slope_deg).
  double band_slope_deg = 5.0;
  /// A vertical run of occupied voxels at least this tall is an obstacle even when its top has
  /// free space above (a wall seen over its top). Sloped ground stacks at most ~2 voxels.
  double obstacle_run_m = 0.75;
  /// A cell whose column reads as ground is still an obstacle where a hit stands more than this
  /// above the local ground surface (planner/ground_surface.h): roots, kerbs and rocks lower than
  /// a voxel but higher than the body's underside. The loop sets it to the vehicle's ground
  /// clearance less 2 cm (suspension travel and pitch). It assumes range noise well below it
  /// (the default LiDAR is exact) and a static world: what it saw low stays (the voxels cannot
  /// tell when a sub-voxel obstacle has gone). 0 = off.
  double low_obstacle_height_m = 0.10;
  /// Beyond free_range_m nothing is cleared, so hits alone cannot tell rising ground (a ramp seen
  /// from its foot, one hit per column) from an obstacle. true: such a column is an obstacle only
  /// if its hits span obstacle_run_m vertically, else unknown until the vehicle is near enough to
  /// clear space above it; false: any hit in the body band makes it an obstacle.
  bool far_obstacles_need_span = false;
  /// A column with no ground found whose lowest occupied voxel in the body band has free voxels
  /// (and nothing occupied) below it is an overhang over ground too low to see: true = unknown,
  /// false = obstacle. From a garage ramp, the deck over the lower level is such an overhang; as
  /// obstacles its cells wiped out every lower-level frontier and the goal upstairs was declared
  /// unreachable before the vehicle got there.
  bool overhangs_unknown = true;
  /// Near the sensor, clear free space with a thinned subset of rays (neighbouring rays cross the
  /// same voxels there anyway): ~30% fewer ray keys at 16 x 360, ~60% at 16 x 900.
  bool thin_near_rays = true;
  /// Free space is cleared by every D-th ray per scan, interleaved over D consecutive scans (hits
  /// are inserted from every ray, every scan). At 5 Hz and 2 m/s the vehicle moves 0.4 m per
  /// scan, so D = 2 clears each subset every 0.8 m driven, with free space at most one scan old.
  int free_space_decimation = 2;
  /// Threads computing ray keys (the OcTree update itself is single-threaded). 1 on this shared
  /// 2-core machine; see the benchmark for the trade-off. From 1 to kMaxKeyThreads.
  int key_threads = 1;
  /// Every this many scans the inner nodes are refreshed and the tree pruned, halving memory
  /// (19 -> 11 MB after a 150 m forest drive) but costing O(tree size) each time, which grows with
  /// the route (~0.5 ms per scan on average at 150 m with 100). 0 = never (WriteBinary still
  /// refreshes): ~0.13 MB per metre driven is affordable, a growing per-scan cost is not.
  int maintenance_every_scans = 0;
  TraversabilityOptions traversability;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"resolution_m", "voxel edge length (m)", 1e-3, 10.0}, resolution_m);
    v(FieldInfo{"prob_hit", "OctoMap sensor model: occupancy probability of a hit", 0.5, 0.999}, prob_hit);
    v(FieldInfo{"prob_miss", "OctoMap sensor model: occupancy probability of a miss", 1e-3, 0.5}, prob_miss);
    v(FieldInfo{"clamping_min", "OctoMap lower clamping probability", 1e-3, 0.5}, clamping_min);
    v(FieldInfo{"clamping_max", "OctoMap upper clamping probability", 0.5, 0.999}, clamping_max);
    // sensor_height_m is not listed: the closed loop sets it from the vehicle's LiDAR mount.
    v(FieldInfo{"free_range_m", "rays clear free space up to this range (m)", 1e-3}, free_range_m);
    v(FieldInfo{"hit_range_m", "hits farther than this are ignored (m)", 1e-3}, hit_range_m);
    v(FieldInfo{"min_range_m", "rays ending closer than this are dropped (m)", 0.0}, min_range_m);
    v(FieldInfo{"ground_window_m", "ground is searched within +- this of the reference height (m)", 0.0}, ground_window_m);
    v(FieldInfo{"clearance_height_m", "occupied within this above the ground is an obstacle (m)", 1e-3}, clearance_height_m);
    v(FieldInfo{"band_slope_deg", "the height band widens by tan(this) per metre from the sensor (deg)", 0.0, 89.0},
      band_slope_deg);
    v(FieldInfo{"obstacle_run_m", "an occupied vertical run this tall is an obstacle (m)", 0.0}, obstacle_run_m);
    // low_obstacle_height_m is not listed: the closed loop sets it from the vehicle's ground clearance.
    v(FieldInfo{"far_obstacles_need_span", "beyond free_range_m only hits spanning obstacle_run_m make an obstacle"},
      far_obstacles_need_span);
    v(FieldInfo{"overhangs_unknown", "a column with free space under its lowest hit and no ground is unknown"},
      overhangs_unknown);
    v(FieldInfo{"thin_near_rays", "clear free space near the sensor with a thinned subset of rays"}, thin_near_rays);
    v(FieldInfo{"free_space_decimation", "free space is cleared by every D-th ray, interleaved over D scans", 1, 1e6},
      free_space_decimation);
    v(FieldInfo{"key_threads", "threads computing ray keys", 1, kMaxKeyThreads}, key_threads);
    v(FieldInfo{"maintenance_every_scans", "refresh inner nodes and prune every this many scans (0 = never)", 0, 1e9},
      maintenance_every_scans);
    v.Section("traversability", traversability);
  }
};

/// Occupancy of one voxel as the planners see it.
enum class VoxelState : std::uint8_t { kUnknown, kFree, kOccupied };

/// A voxel of the map at its finest depth, by its index on each axis plus kVoxelKeyOffset (what
/// OctoMap calls an OcTreeKey). The one key type of the map, filming and the episode logs.
struct VoxelKey {
  /// OctoMap's tree_max_val for its 16-level trees: index 0 is key 32768.
  static constexpr std::int32_t kOffset = 1 << 15;

  std::uint16_t x = 0;
  std::uint16_t y = 0;
  std::uint16_t z = 0;

  /// The one 64-bit packing: x | y << 16 | z << 32 (sorted packed keys run layer by layer).
  constexpr std::uint64_t Packed() const {
    return static_cast<std::uint64_t>(x) | (static_cast<std::uint64_t>(y) << 16) | (static_cast<std::uint64_t>(z) << 32);
  }
  static constexpr VoxelKey FromPacked(std::uint64_t packed) {
    return {static_cast<std::uint16_t>(packed & 0xFFFF), static_cast<std::uint16_t>((packed >> 16) & 0xFFFF),
            static_cast<std::uint16_t>((packed >> 32) & 0xFFFF)};
  }
  /// The 2.5D cell of the voxel's column.
  constexpr CellIndex Column() const { return {std::int32_t{x} - kOffset, std::int32_t{y} - kOffset}; }
  friend constexpr bool operator==(const VoxelKey&, const VoxelKey&) = default;
};

/// Centre of a voxel in a map of this resolution (OctoMap's keyToCoord at the finest depth).
inline Vec3 VoxelCenter(const VoxelKey& key, double resolution_m) {
  const auto coord = [&](std::uint16_t k) { return (static_cast<double>(std::int32_t{k} - VoxelKey::kOffset) + 0.5) * resolution_m; };
  return {coord(key.x), coord(key.y), coord(key.z)};
}

/// A voxel whose state changed, and its state now.
struct VoxelChange {
  VoxelKey key;
  VoxelState state = VoxelState::kUnknown;
};

/// What one insertion did (diagnostics and benchmark counters).
struct InsertStats {
  std::size_t rays = 0;
  std::size_t free_keys = 0;       ///< distinct voxels cleared (not already saturated free)
  std::size_t occupied_keys = 0;   ///< distinct voxels marked occupied
  std::size_t changed_voxels = 0;  ///< voxels whose state (unknown / free / occupied) changed
  std::size_t changed_columns = 0; ///< 2.5D cells re-derived
};

class OccupancyMap {
 public:
  explicit OccupancyMap(const MapOptions& options = {});
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  /// Inserts one scan: hits mark occupied, every ray (no-returns to max range) clears free space,
  /// both cropped to the height band around origin.z - sensor_height_m.
  InsertStats InsertScan(const PointScan& scan);

  /// Direct voxel writes (tests, prior maps): each point gets one hit / miss update; then the
  /// touched columns are re-derived with reference ground height ground_ref_z_m.
  void UpdateVoxels(const std::vector<Vec3>& occupied_world, const std::vector<Vec3>& free_world,
                    double ground_ref_z_m);

  VoxelState Voxel(const Vec3& p_world) const;
  /// The voxel containing p, or nothing outside the map's range.
  std::optional<VoxelKey> KeyOf(const Vec3& p_world) const;
  /// f(key) for every occupied voxel at the finest depth (pruned nodes expanded), in tree order.
  void ForEachOccupiedVoxel(const std::function<void(const VoxelKey&)>& f) const;
  /// The voxels whose state (unknown / free / occupied) the last InsertScan changed, in the order
  /// it changed them (each at most once). Direct writes (UpdateVoxels) are not recorded.
  const std::vector<VoxelChange>& LastChangedVoxels() const { return changed_voxels_; }
  const TraversabilityGrid& Grid() const { return grid_; }
  /// Hit heights finer than the voxels (low obstacles; ground_surface.h).
  const GroundSurface& Surface() const { return ground_surface_; }
  /// Where in each cell hits at body height fell, finer than the cells (sub_cell_hits.h).
  const SubCellHits& BodyHits() const { return body_hits_; }
  /// For tests and baselines that write the 2.5D view directly.
  TraversabilityGrid& MutableGrid() { return grid_; }
  const MapOptions& options() const { return options_; }

  /// Reference ground height of the last inserted scan (0 before the first one).
  double ReferenceGroundZ() const { return reference_ground_z_m_; }
  std::size_t ScanCount() const { return scan_count_; }
  std::size_t LeafCount() const;
  /// The OcTree's memory use (bytes).
  std::size_t MemoryUsageBytes() const;

  /// Writes the OcTree as OctoMap binary (.bt, opens in octovis). Refreshes inner nodes first.
  /// Throws InputError when the file cannot be written.
  void WriteBinary(const std::string& path);

 private:
  void ApplyUpdates(const std::vector<std::uint64_t>& free_keys,
                    const std::vector<std::uint64_t>& occupied_keys, InsertStats& stats);
  struct Band;
  Band MakeBand(double ref_z_m) const;
  void ReclassifyColumn(std::uint32_t column, const Band& band, const Vec2& sensor_xy);
  void RecordGroundSurface(const PointScan& scan, const Band& band);
  void RecordBodyHits(const PointScan& scan);

  MapOptions options_;
  std::unique_ptr<octomap::OcTree> tree_;
  TraversabilityGrid grid_;
  double reference_ground_z_m_ = 0.0;
  std::size_t scan_count_ = 0;
  std::vector<std::uint32_t> changed_columns_;  // scratch, reused between scans
  std::vector<VoxelChange> changed_voxels_;     // LastChangedVoxels
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
  // Which voxels of each column are at the free clamping threshold (a free update changes
  // nothing there). A cache of OcTree state kept exact by ApplyUpdates; 64 voxels per column.
  struct SaturatedFreeColumn {
    std::int32_t base_kz = 0;
    std::uint64_t bits = 0;
  };
  bool IsSaturatedFree(std::uint64_t packed_key) const;
  void SetSaturatedFree(std::uint64_t packed_key, bool saturated);
  TiledGrid<SaturatedFreeColumn> saturated_free_;
  GroundSurface ground_surface_;
  SubCellHits body_hits_;
  std::vector<CellIndex> surface_changed_;  // scratch: cells whose ground record moved this scan
};

}  // namespace fpas::planner
