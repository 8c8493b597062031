#include "fpas/planner/occupancy_map.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <octomap/OcTree.h>

#include "fpas/common/error.h"
#include "fpas/common/output_file.h"
#include "fpas/common/stats.h"

namespace fpas::planner {

namespace {

// Keys travel packed (VoxelKey::Packed) through the key sets, which hash them cheaply.
std::uint64_t Pack(const octomap::OcTreeKey& k) { return VoxelKey{k[0], k[1], k[2]}.Packed(); }
octomap::OcTreeKey Unpack(std::uint64_t packed) {
  const VoxelKey key = VoxelKey::FromPacked(packed);
  return octomap::OcTreeKey(key.x, key.y, key.z);
}
// A voxel column (the 2.5D cell) as kx << 16 | ky: sorted, columns are re-derived x-major.
std::uint32_t ColumnOf(std::uint64_t packed) {
  const VoxelKey key = VoxelKey::FromPacked(packed);
  return (static_cast<std::uint32_t>(key.x) << 16) | key.y;
}

constexpr std::int32_t kKeyOffset = VoxelKey::kOffset;

// Open-addressing set of packed keys, for deduplicating ~10^5 ray keys per scan: an order of
// magnitude cheaper than sorting them or than octomap::KeySet (a node-based unordered_set).
// Generation stamps make Reset O(1), so the table is allocated once, not per scan.
class FlatKeySet {
 public:
  void Reset(std::size_t max_keys) {
    std::size_t capacity = 1024;
    while (capacity < max_keys * 2) capacity <<= 1;
    if (capacity > keys_.size()) {
      keys_.assign(capacity, 0);
      stamps_.assign(capacity, 0);
      generation_ = 0;
    }
    mask_ = keys_.size() - 1;
    if (++generation_ == 0) {  // wrapped: clear the stamps once every 2^32 scans
      std::fill(stamps_.begin(), stamps_.end(), 0U);
      generation_ = 1;
    }
  }
  /// True when the key was not in the set yet.
  bool Insert(std::uint64_t key) {
    std::size_t i = Hash(key) & mask_;
    while (stamps_[i] == generation_) {
      if (keys_[i] == key) return false;
      i = (i + 1) & mask_;
    }
    stamps_[i] = generation_;
    keys_[i] = key;
    return true;
  }

 private:
  static std::size_t Hash(std::uint64_t key) {
    key ^= key >> 29;
    key *= 0xbf58476d1ce4e5b9ULL;
    key ^= key >> 32;
    return static_cast<std::size_t>(key);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> stamps_;
  std::size_t mask_ = 0;
  std::uint32_t generation_ = 0;
};

struct RayBatchResult {
  std::vector<std::uint64_t> free_keys;
  std::vector<std::uint64_t> occupied_keys;
};

// Keeps the first occurrence of each key, in order.
void DedupeInPlace(std::vector<std::uint64_t>& keys, FlatKeySet& seen) {
  std::size_t out = 0;
  for (std::uint64_t key : keys) {
    if (seen.Insert(key)) keys[out++] = key;
  }
  keys.resize(out);
}

// Restricts t in [t0, t1] to c * t >= r.
void KeepHalfLine(double c, double r, double& t0, double& t1) {
  if (std::abs(c) < 1e-12) {
    if (r > 0.0) t1 = t0 - 1.0;  // infeasible everywhere
  } else if (c > 0.0) {
    t0 = std::max(t0, r / c);
  } else {
    t1 = std::min(t1, r / c);
  }
}

}  // namespace

// The band is a cone: [ref - window - d s, ref + window + clearance + d s] at horizontal distance
// d from the sensor, s = tan(band_slope_deg), so terrain sloping up to band_slope_deg stays inside.
struct OccupancyMap::Band {
  double ref_z_m;
  double lo_m;     // ref - ground_window
  double hi_m;     // ref + ground_window + clearance
  double slope;    // tan(band_slope_deg)
  double LoAt(double d_m) const { return lo_m - d_m * slope; }
  double HiAt(double d_m) const { return hi_m + d_m * slope; }
  // Clips the segment a + t (b - a), t in [t0, t1] (a = the sensor origin) to the band.
  bool Clip(const Vec3& a, const Vec3& b, double& t0, double& t1) const {
    const double dz = b.z() - a.z();
    const double h = (b - a).head<2>().norm() * slope;
    KeepHalfLine(dz + h, lo_m - a.z(), t0, t1);   // z(t) >= lo - d(t) s
    KeepHalfLine(h - dz, a.z() - hi_m, t0, t1);   // z(t) <= hi + d(t) s
    return t0 < t1;
  }
};

namespace {

// Median angle between consecutive rays' directions (the azimuth step for a ring-major scan).
double MedianConsecutiveAngle(const PointScan& scan) {
  std::vector<double> angles;
  const std::size_t stride = std::max<std::size_t>(1, scan.size() / 256);
  for (std::size_t i = 0; i + 1 < scan.size(); i += stride) {
    const Vec3 a = scan.points_world[i].cast<double>() - scan.origin_world;
    const Vec3 b = scan.points_world[i + 1].cast<double>() - scan.origin_world;
    const double na = a.norm();
    const double nb = b.norm();
    if (na < 1e-6 || nb < 1e-6) continue;
    angles.push_back(std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)));
  }
  const double median = Median(std::move(angles));
  return median > 1e-4 ? median : 1e-4;
}

}  // namespace

// Buffers reused from scan to scan (no per-scan allocation or page faults).
struct OccupancyMap::Scratch {
  std::vector<RayBatchResult> batches;
  FlatKeySet seen;
};

OccupancyMap::OccupancyMap(const MapOptions& options)
    : options_(options),
      tree_(std::make_unique<octomap::OcTree>(options.resolution_m)),
      grid_(options.resolution_m, options.traversability),
      scratch_(std::make_unique<Scratch>()),
      ground_surface_(options.resolution_m),
      body_hits_(options.resolution_m) {
  if (tree_->getTreeDepth() != 16) throw std::logic_error("OccupancyMap: VoxelKey assumes OctoMap's 16-level tree");
  if (options.free_range_m <= 0.0 || options.hit_range_m <= 0.0) {
    throw InputError("MapOptions: free_range_m and hit_range_m must be > 0");
  }
  if (options.key_threads < 1 || options.key_threads > kMaxKeyThreads) {
    throw InputError("MapOptions: key_threads " + std::to_string(options.key_threads) + " must be from 1 to " +
                     std::to_string(kMaxKeyThreads));
  }
  if (options.free_space_decimation < 1) throw InputError("MapOptions: free_space_decimation must be >= 1");
  tree_->setProbHit(options.prob_hit);
  tree_->setProbMiss(options.prob_miss);
  tree_->setClampingThresMin(options.clamping_min);
  tree_->setClampingThresMax(options.clamping_max);
}

OccupancyMap::~OccupancyMap() = default;

InsertStats OccupancyMap::InsertScan(const PointScan& scan) {
  if (scan.is_return.size() != scan.points_world.size()) {
    throw InputError("PointScan: is_return has " + std::to_string(scan.is_return.size()) +
                     " entries for " + std::to_string(scan.points_world.size()) + " points");
  }
  InsertStats stats;
  stats.rays = scan.size();
  const Vec3 origin = scan.origin_world;
  reference_ground_z_m_ = origin.z() - options_.sensor_height_m;
  const Band band = MakeBand(reference_ground_z_m_);

  // Near the sensor neighbouring rays cross the same voxels, so free space there is cleared by a
  // thinned subset: ray i starts clearing at full_density_range / 2^min(tz(i), 6) (tz = trailing
  // zero bits), keeping >= ~2 rays per voxel width at every range. Layout-free: the angular step
  // is measured between consecutive rays.
  // With free_space_decimation D, scan k clears free space with the rays i = k (mod D) only (the
  // others still insert their hits): the interleaved subsets cover the same space over D scans.
  const auto decimation = static_cast<std::size_t>(options_.free_space_decimation);
  const std::size_t phase = scan_count_ % decimation;
  const double full_density_range_m =
      options_.thin_near_rays
          ? 0.5 * options_.resolution_m / (MedianConsecutiveAngle(scan) * static_cast<double>(decimation))
          : 0.0;
  auto compute_keys = [&](std::size_t begin, std::size_t end, RayBatchResult& out) {
    octomap::KeyRay ray;
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3 p = scan.points_world[i].cast<double>();
      const double length_m = (p - origin).norm();
      if (length_m < options_.min_range_m || length_m < 1e-6) continue;
      const bool hit = scan.is_return[i] != 0 && length_m <= options_.hit_range_m;
      const double d_m = (p - origin).head<2>().norm();
      if (hit && p.z() >= band.LoAt(d_m) && p.z() <= band.HiAt(d_m)) {
        octomap::OcTreeKey key;
        if (tree_->coordToKeyChecked(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                                      static_cast<float>(p.z())),
                                     key)) {
          out.occupied_keys.push_back(Pack(key));
        }
      }
      if (i % decimation != phase) continue;
      const std::size_t j = i / decimation;  // index within this scan's free-space subset
      const int tz = j == 0 ? 6 : std::min(6, std::countr_zero(j));
      double t0 = full_density_range_m / static_cast<double>(1 << tz) / length_m;
      double t1 = std::min(1.0, options_.free_range_m / length_m);
      if (!band.Clip(origin, p, t0, t1)) continue;
      const Vec3 a = origin + (p - origin) * t0;
      const Vec3 b = origin + (p - origin) * t1;
      // computeRayKeys excludes the end voxel: right for a hit, a negligible loss otherwise.
      if (!tree_->computeRayKeys(octomap::point3d(static_cast<float>(a.x()), static_cast<float>(a.y()),
                                                  static_cast<float>(a.z())),
                                 octomap::point3d(static_cast<float>(b.x()), static_cast<float>(b.y()),
                                                  static_cast<float>(b.z())),
                                 ray)) {
        continue;
      }
      for (const octomap::OcTreeKey& key : ray) out.free_keys.push_back(Pack(key));
    }
  };

  const int threads = std::max(1, options_.key_threads);
  std::vector<RayBatchResult>& results = scratch_->batches;
  results.resize(static_cast<std::size_t>(threads));
  for (RayBatchResult& r : results) {
    r.free_keys.clear();
    r.occupied_keys.clear();
  }
  if (threads == 1) {
    compute_keys(0, scan.size(), results[0]);
  } else {
    // jthreads join on unwinding, so a failed thread start throws instead of terminating.
    std::vector<std::jthread> workers;
    const std::size_t chunk = (scan.size() + threads - 1) / threads;
    for (int t = 0; t < threads; ++t) {
      const std::size_t begin = std::min(scan.size(), chunk * t);
      const std::size_t end = std::min(scan.size(), begin + chunk);
      workers.emplace_back(compute_keys, begin, end, std::ref(results[static_cast<std::size_t>(t)]));
    }
    for (std::jthread& w : workers) w.join();
    for (int t = 1; t < threads; ++t) {
      auto& r = results[static_cast<std::size_t>(t)];
      results[0].free_keys.insert(results[0].free_keys.end(), r.free_keys.begin(), r.free_keys.end());
      results[0].occupied_keys.insert(results[0].occupied_keys.end(), r.occupied_keys.begin(),
                                      r.occupied_keys.end());
    }
  }
  std::vector<std::uint64_t>& free_keys = results[0].free_keys;
  std::vector<std::uint64_t>& occupied_keys = results[0].occupied_keys;
  // Occupied first: a voxel both hit and crossed in one scan is occupied (as in OctoMap's
  // insertPointCloud), so inserting the hits first removes them from the free list too.
  FlatKeySet& seen = scratch_->seen;
  seen.Reset(free_keys.size() + occupied_keys.size());
  DedupeInPlace(occupied_keys, seen);
  // Most free keys of a scan are voxels already saturated free: the column mask says so for the
  // price of a grid lookup, where the OcTree would need a 16-level search.
  std::size_t out = 0;
  for (std::uint64_t key : free_keys) {
    if (!IsSaturatedFree(key) && seen.Insert(key)) free_keys[out++] = key;
  }
  free_keys.resize(out);
  const std::vector<std::uint64_t>& free_only = free_keys;
  stats.free_keys = free_only.size();
  stats.occupied_keys = occupied_keys.size();

  ApplyUpdates(free_only, occupied_keys, stats);
  if (options_.low_obstacle_height_m > 0.0) RecordGroundSurface(scan, band);
  RecordBodyHits(scan);
  for (std::uint32_t column : changed_columns_) ReclassifyColumn(column, band, origin.head<2>());
  stats.changed_columns = changed_columns_.size();

  ++scan_count_;
  if (options_.maintenance_every_scans > 0 &&
      scan_count_ % static_cast<std::size_t>(options_.maintenance_every_scans) == 0) {
    tree_->updateInnerOccupancy();
    tree_->prune();
  }
  return stats;
}

void OccupancyMap::ApplyUpdates(const std::vector<std::uint64_t>& free_keys,
                                const std::vector<std::uint64_t>& occupied_keys, InsertStats& stats) {
  changed_columns_.clear();
  changed_voxels_.clear();
  const float clamp_min = tree_->getClampingThresMinLog();
  const float clamp_max = tree_->getClampingThresMaxLog();
  auto apply = [&](const std::vector<std::uint64_t>& keys, bool occupied) {
    for (std::uint64_t packed : keys) {
      const octomap::OcTreeKey key = Unpack(packed);
      const octomap::OcTreeNode* before = tree_->search(key);
      // Saturated in the same direction: nothing changes (OctoMap would search again to find out).
      if (before != nullptr &&
          (occupied ? before->getLogOdds() >= clamp_max : before->getLogOdds() <= clamp_min)) {
        if (!occupied) SetSaturatedFree(packed, true);
        continue;
      }
      const VoxelState old_state = before == nullptr ? VoxelState::kUnknown
                                   : tree_->isNodeOccupied(before) ? VoxelState::kOccupied
                                                                   : VoxelState::kFree;
      // Lazy: inner nodes are refreshed only at maintenance / save time; all queries are leaf-level.
      const octomap::OcTreeNode* after = tree_->updateNode(key, occupied, /*lazy_eval=*/true);
      const VoxelState new_state = tree_->isNodeOccupied(after) ? VoxelState::kOccupied : VoxelState::kFree;
      SetSaturatedFree(packed, !occupied && after->getLogOdds() <= clamp_min);
      if (new_state != old_state) {
        ++stats.changed_voxels;
        changed_columns_.push_back(ColumnOf(packed));
        changed_voxels_.push_back({VoxelKey::FromPacked(packed), new_state});
      }
    }
  };
  apply(free_keys, false);
  apply(occupied_keys, true);
  std::sort(changed_columns_.begin(), changed_columns_.end());
  changed_columns_.erase(std::unique(changed_columns_.begin(), changed_columns_.end()),
                         changed_columns_.end());
}

// The hits the voxels keep, at their real heights: the cells whose record moved (and their
// neighbours, see GroundSurface::AddHit) join this scan's columns to re-derive.
void OccupancyMap::RecordGroundSurface(const PointScan& scan, const Band& band) {
  surface_changed_.clear();
  const Vec3 origin = scan.origin_world;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.is_return[i] == 0) continue;
    const Vec3 p = scan.points_world[i].cast<double>();
    const double length_m = (p - origin).norm();
    if (length_m < options_.min_range_m || length_m > options_.hit_range_m) continue;
    const double d_m = (p - origin).head<2>().norm();
    if (p.z() < band.LoAt(d_m) || p.z() > band.HiAt(d_m)) continue;
    // A hit within 1 mm of a cell boundary could belong to either cell: on the MRPB maps at
    // scale 2 every wall face lies on a 0.3 m boundary, and its hits in the cell in front made
    // that cell a low obstacle, narrowing 2 m corridors by a cell (mrpb-track-s0: no path).
    const double res = options_.resolution_m;
    const auto on_boundary = [&](double v) { return std::abs(v / res - std::round(v / res)) * res < 1e-3; };
    if (on_boundary(p.x()) || on_boundary(p.y())) continue;
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                                   static_cast<float>(p.z())),
                                  key)) {
      continue;
    }
    ground_surface_.AddHit(VoxelKey{key[0], key[1], key[2]}.Column(), p, surface_changed_);
  }
  if (surface_changed_.empty()) return;
  for (const CellIndex& cell : surface_changed_) {
    const std::int32_t kx = cell.x + kKeyOffset;
    const std::int32_t ky = cell.y + kKeyOffset;
    if (kx < 0 || kx > 0xFFFF || ky < 0 || ky > 0xFFFF) continue;
    changed_columns_.push_back((static_cast<std::uint32_t>(kx) << 16) | static_cast<std::uint32_t>(ky));
  }
  std::sort(changed_columns_.begin(), changed_columns_.end());
  changed_columns_.erase(std::unique(changed_columns_.begin(), changed_columns_.end()), changed_columns_.end());
}

// Hits between the body's underside and the clearance height, binned as OctoMap bins them. The
// underside is taken from the lower of the scan's reference ground and the cell's lowest hit, so a
// root on ground below the vehicle's is recorded too (more hits only make the guard stricter; floor
// hits in an obstacle cell are harmless, and in a free cell the mask is never read). The
// classification stays the columns'; this only says where in an obstacle cell its surface lies.
void OccupancyMap::RecordBodyHits(const PointScan& scan) {
  const Vec3 origin = scan.origin_world;
  const bool record_low = options_.low_obstacle_height_m > 0.0;
  const double underside_m = record_low ? options_.low_obstacle_height_m : options_.traversability.max_step_m;
  const double hi_z = reference_ground_z_m_ + options_.clearance_height_m;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.is_return[i] == 0) continue;
    const Vec3 p = scan.points_world[i].cast<double>();
    if (p.z() > hi_z) continue;
    const double length_m = (p - origin).norm();
    if (length_m < options_.min_range_m || length_m > options_.hit_range_m) continue;
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())),
                                  key)) {
      continue;
    }
    const CellIndex cell = VoxelKey{key[0], key[1], key[2]}.Column();
    double ground_z = reference_ground_z_m_;
    if (record_low) {
      if (const std::optional<double> low_z = ground_surface_.LowHitZ(cell)) ground_z = std::min(ground_z, *low_z);
    }
    if (p.z() < ground_z + underside_m) continue;
    body_hits_.Add(cell, p.head<2>());
  }
}

void OccupancyMap::UpdateVoxels(const std::vector<Vec3>& occupied_world,
                                const std::vector<Vec3>& free_world, double ground_ref_z_m) {
  std::vector<std::uint32_t> columns;
  auto apply = [&](const std::vector<Vec3>& points, bool occupied) {
    for (const Vec3& p : points) {
      octomap::OcTreeKey key;
      if (!tree_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) {
        throw InputError("OccupancyMap::UpdateVoxels: point outside the OcTree's range");
      }
      tree_->updateNode(key, occupied, /*lazy_eval=*/true);
      SetSaturatedFree(Pack(key), false);  // conservative: the next scan looks it up again
      columns.push_back(ColumnOf(Pack(key)));
    }
  };
  apply(free_world, false);
  apply(occupied_world, true);
  std::sort(columns.begin(), columns.end());
  columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  reference_ground_z_m_ = ground_ref_z_m;
  Band band = MakeBand(ground_ref_z_m);
  band.slope = 0.0;  // no sensor position: a flat band
  for (std::uint32_t column : columns) ReclassifyColumn(column, band, Vec2::Zero());
}

bool OccupancyMap::IsSaturatedFree(std::uint64_t packed) const {
  const VoxelKey key = VoxelKey::FromPacked(packed);
  const SaturatedFreeColumn* column = saturated_free_.Find(key.Column());
  if (column == nullptr || column->bits == 0) return false;
  const std::int32_t bit = std::int32_t{key.z} - column->base_kz;
  return bit >= 0 && bit < 64 && ((column->bits >> bit) & 1U) != 0;
}

void OccupancyMap::SetSaturatedFree(std::uint64_t packed, bool saturated) {
  const VoxelKey key = VoxelKey::FromPacked(packed);
  const std::int32_t kz = key.z;
  SaturatedFreeColumn& column = saturated_free_.Mutable(key.Column());
  if (column.bits == 0) column.base_kz = kz - 32;  // (re)centre an empty window on this voxel
  const std::int32_t bit = kz - column.base_kz;
  if (bit < 0 || bit >= 64) return;  // outside the cached window: always looked up in the tree
  const std::uint64_t mask = std::uint64_t{1} << bit;
  column.bits = saturated ? (column.bits | mask) : (column.bits & ~mask);
}

OccupancyMap::Band OccupancyMap::MakeBand(double ref_z_m) const {
  return Band{ref_z_m, ref_z_m - options_.ground_window_m,
              ref_z_m + options_.ground_window_m + options_.clearance_height_m,
              std::tan(DegToRad(options_.band_slope_deg))};
}

// Derives one 2.5D cell from its voxel column; the rules are in docs/algorithm.md ("2.5D view").
void OccupancyMap::ReclassifyColumn(std::uint32_t column, const Band& band, const Vec2& sensor_xy) {
  const auto kx = static_cast<octomap::key_type>(column >> 16);
  const auto ky = static_cast<octomap::key_type>(column & 0xFFFF);
  const CellIndex index{static_cast<std::int32_t>(kx) - kKeyOffset, static_cast<std::int32_t>(ky) - kKeyOffset};
  const double res = options_.resolution_m;
  const double ref_z = band.ref_z_m;
  const double d_m = (grid_.CenterOf(index) - sensor_xy).norm();
  auto key_z = [&](double z) { return static_cast<int>(std::floor(z / res)) + kKeyOffset; };
  const int clearance_voxels = std::max(1, static_cast<int>(std::lround(options_.clearance_height_m / res)));
  constexpr int kMaxVoxels = 64;
  const int k_lo = key_z(band.LoAt(d_m));
  const int k_ground_hi = std::min(key_z(band.HiAt(d_m)) - clearance_voxels, k_lo + kMaxVoxels - 1 - clearance_voxels);
  const int n = k_ground_hi + clearance_voxels - k_lo + 1;

  // State of each voxel in the band, bottom to top; saturated-free voxels need no tree search.
  VoxelState states[kMaxVoxels];
  const SaturatedFreeColumn* saturated = saturated_free_.Find(index);
  for (int i = 0; i < n; ++i) {
    if (saturated != nullptr) {
      const int bit = k_lo + i - saturated->base_kz;
      if (bit >= 0 && bit < 64 && ((saturated->bits >> bit) & 1U) != 0) {
        states[i] = VoxelState::kFree;
        continue;
      }
    }
    const octomap::OcTreeNode* node =
        tree_->search(octomap::OcTreeKey(kx, ky, static_cast<octomap::key_type>(k_lo + i)));
    states[i] = node == nullptr ? VoxelState::kUnknown
                : tree_->isNodeOccupied(node) ? VoxelState::kOccupied
                                              : VoxelState::kFree;
  }
  auto center_z = [&](int i) { return (k_lo + i - kKeyOffset + 0.5) * res; };

  // Ground: an occupied voxel in the ground window with no occupied voxel and at least one
  // observed free voxel within the clearance above it; the one nearest the reference height.
  int ground = -1;
  for (int i = 0; i <= k_ground_hi - k_lo; ++i) {
    if (states[i] != VoxelState::kOccupied) continue;
    bool blocked = false;
    bool seen_free = false;
    for (int j = i + 1; j <= std::min(n - 1, i + clearance_voxels); ++j) {
      blocked = blocked || states[j] == VoxelState::kOccupied;
      seen_free = seen_free || states[j] == VoxelState::kFree;
    }
    if (blocked || !seen_free) continue;
    if (ground < 0 || std::abs(center_z(i) - ref_z) < std::abs(center_z(ground) - ref_z)) ground = i;
  }
  if (ground >= 0) {
    // The top of a tall occupied run (a wall, a box) is not ground: slopes stack at most ~2 voxels.
    int run = 1;
    while (ground - run >= 0 && states[ground - run] == VoxelState::kOccupied) ++run;
    const bool tall = run * res >= options_.obstacle_run_m;
    // Lower than a voxel, higher than the body's underside: a root, a kerb (ground_surface.h).
    // The record keeps what it saw (static worlds): rays that pass over a root clear its voxel
    // without contradicting it, so the voxels cannot say when a low obstacle has gone.
    // Only where the record's lowest hit is this ground (in its voxel or the one below): under a
    // deck the record holds the floor's hits and the column the deck's.
    const std::optional<double> low_z = ground_surface_.LowHitZ(index);
    const double ground_bottom_z = center_z(ground) - 0.5 * res;
    const bool low_obstacle = !tall && options_.low_obstacle_height_m > 0.0 && low_z && *low_z >= ground_bottom_z - res &&
                              *low_z <= ground_bottom_z + res &&
                              ground_surface_.ProtrusionM(index).value_or(0.0) > options_.low_obstacle_height_m;
    grid_.SetCell(index, tall || low_obstacle ? CellState::kObstacle : CellState::kFree, center_z(ground),
                  /*ground_observed=*/true);
    return;
  }
  // No ground seen: classify the body band above the reference height.
  const int body_lo = std::max(0, key_z(ref_z + options_.traversability.max_step_m) - k_lo);
  const int body_hi = std::min(n - 1, key_z(ref_z + options_.clearance_height_m) - k_lo);
  bool any_occupied = false;
  bool any_free = false;
  for (int i = body_lo; i <= body_hi; ++i) {
    any_occupied = any_occupied || states[i] == VoxelState::kOccupied;
    any_free = any_free || states[i] == VoxelState::kFree;
  }
  CellState state = any_occupied ? CellState::kObstacle
                    : any_free   ? CellState::kFree
                                 : CellState::kUnknown;
  // Beyond the free range (MapOptions::far_obstacles_need_span): only hits spanning
  // obstacle_run_m make an obstacle; a ramp's single hits stay unknown, not a wall.
  // An overhang (MapOptions::overhangs_unknown): rays passed under the occupied voxel (free voxels
  // below it in the column) and no ground was seen, so what is here is the underside of something
  // (the deck above a garage's lower level, seen from its ramp) over ground too low to find.
  if (options_.overhangs_unknown && state == CellState::kObstacle) {
    int lowest_occupied = -1;
    for (int i = body_lo; i <= body_hi && lowest_occupied < 0; ++i) {
      if (states[i] == VoxelState::kOccupied) lowest_occupied = i;
    }
    bool free_below = false;
    for (int i = 0; i < lowest_occupied; ++i) {
      if (states[i] == VoxelState::kOccupied) {
        free_below = false;  // something solid lower down: a wall's lower part, not an overhang
        break;
      }
      free_below = free_below || states[i] == VoxelState::kFree;
    }
    if (free_below) state = CellState::kUnknown;
  }
  if (options_.far_obstacles_need_span && state == CellState::kObstacle && d_m > options_.free_range_m) {
    int lowest = -1;
    int highest = -1;
    bool column_free = false;
    for (int i = 0; i < n; ++i) {
      column_free = column_free || states[i] == VoxelState::kFree;
      if (states[i] != VoxelState::kOccupied) continue;
      if (lowest < 0) lowest = i;
      highest = i;
    }
    if (!column_free && (highest - lowest + 1) * res < options_.obstacle_run_m) state = CellState::kUnknown;
  }
  grid_.SetCell(index, state, ref_z, /*ground_observed=*/false);
}

VoxelState OccupancyMap::Voxel(const Vec3& p_world) const {
  const octomap::OcTreeNode* node = tree_->search(p_world.x(), p_world.y(), p_world.z());
  if (node == nullptr) return VoxelState::kUnknown;
  return tree_->isNodeOccupied(node) ? VoxelState::kOccupied : VoxelState::kFree;
}

std::size_t OccupancyMap::LeafCount() const { return tree_->getNumLeafNodes(); }

std::size_t OccupancyMap::MemoryUsageBytes() const { return tree_->memoryUsage(); }

std::optional<VoxelKey> OccupancyMap::KeyOf(const Vec3& p_world) const {
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(octomap::point3d(static_cast<float>(p_world.x()), static_cast<float>(p_world.y()),
                                                 static_cast<float>(p_world.z())),
                                key)) {
    return std::nullopt;
  }
  return VoxelKey{key[0], key[1], key[2]};
}

void OccupancyMap::ForEachOccupiedVoxel(const std::function<void(const VoxelKey&)>& f) const {
  const double resolution_m = options_.resolution_m;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    if (it.getDepth() == tree_->getTreeDepth()) {
      const octomap::OcTreeKey k = it.getKey();
      f(VoxelKey{k[0], k[1], k[2]});
      continue;
    }
    // A pruned node (only with map maintenance on): every finest voxel under it.
    const int n = static_cast<int>(std::lround(it.getSize() / resolution_m));
    const octomap::point3d c = it.getCoordinate();
    const double corner = -0.5 * it.getSize() + 0.5 * resolution_m;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < n; ++k) {
          const octomap::OcTreeKey key = tree_->coordToKey(c.x() + corner + i * resolution_m, c.y() + corner + j * resolution_m,
                                                           c.z() + corner + k * resolution_m);
          f(VoxelKey{key[0], key[1], key[2]});
        }
      }
    }
  }
}

void OccupancyMap::WriteBinary(const std::string& path) {
  tree_->updateInnerOccupancy();
  CheckOutputFile(path, "map file");
  {
    std::ofstream out(PartialPathOf(path), std::ios::binary | std::ios::trunc);
    if (!out || !tree_->writeBinaryConst(out) || !out.flush()) {
      out.close();
      RemovePartialFile(path);
      throw InputError("map file: cannot write '" + path + "' (disk full?)");
    }
  }
  CommitPartialFile(path, "map file");
}

}  // namespace fpas::planner
