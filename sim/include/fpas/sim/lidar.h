#pragma once
// A spinning multi-beam LiDAR made of Bullet ray tests, VLP-16-like by default. A scan is taken
// at one instant (no motion distortion) against the static world. Each ray is tested against the
// objects its segment can reach: once per scan the objects within range are binned by the azimuth
// they cover as seen from the sensor, and each ray tests the bounding boxes of its bin nearest
// first and stops at the first box beyond its closest hit. Small shapes go through Bullet's own
// narrow phase (btCollisionWorld::rayTestSingle); big meshes are cut into chunks, each walked on a
// tree of its own that hands the triangles it reaches to Bullet's own triangle test. The returns
// are exactly those of a plain btCollisionWorld::rayTest per ray (ScanWithBroadphase, tested), at
// a fraction of the cost on mesh worlds. Rays are cast in parallel, and the result is identical to
// a single-threaded scan.

#include <cstdint>
#include <memory>
#include <vector>

#include "fpas/common/fields.h"
#include "fpas/common/rng.h"
#include "fpas/common/scan.h"
#include "fpas/sim/static_geometry.h"

namespace fpas::sim {

struct LidarOptions {
  /// Number of beams (rings), spread evenly over [lowest, highest] elevation.
  int rings = 16;
  double lowest_elevation_deg = -15.0;
  double highest_elevation_deg = 15.0;
  /// Samples per ring over 360 deg. 360 (1 deg, as AEDE's simulated VLP-16 with 350) costs 2.5x
  /// less than 900 and 5x less than the real sensor's 1800 (docs/simulation.md); a 0.3 m trunk
  /// still gets a ray at every ring out to 17 m, and the map accumulates scans.
  int azimuth_samples = 360;
  double max_range_m = 30.0;
  /// Returns closer than this are dropped (rays start here), as on the real sensor.
  double min_range_m = 0.3;
  /// 5 Hz, as in the paper's test environment (CMU's AEDE runs its VLP-16 at 5 Hz; see
  /// ../shared/reference/anchors.md). The planner runs once per scan, so this also sets the planning
  /// rate; 10 Hz doubles the LiDAR, map and planning cost per simulated second (docs/performance.md).
  double rate_hz = 5.0;
  /// Gaussian noise added to the range of each return (0 = exact).
  double range_noise_stddev_m = 0.0;
  std::uint64_t noise_seed = 1;
  /// Ray-casting threads; each owns a copy of the collision world. Results do not depend on it.
  int threads = 2;

  int RaysPerScan() const { return rings * azimuth_samples; }
  template <class V>
  void VisitFields(V& v) {  // options declared once (fpas/common/fields.h)
    v(FieldInfo{"rings", "number of beams (rings), spread evenly over [lowest, highest] elevation", 1, 1024}, rings);
    v(FieldInfo{"lowest_elevation_deg", "lowest beam elevation (deg)"}, lowest_elevation_deg);
    v(FieldInfo{"highest_elevation_deg", "highest beam elevation (deg)"}, highest_elevation_deg);
    v(FieldInfo{"azimuth_samples", "samples per ring over 360 deg", 1, 36000}, azimuth_samples);
    v(FieldInfo{"max_range_m", "maximum range (m)", 0.0}, max_range_m);
    v(FieldInfo{"min_range_m", "Returns closer than this are dropped (rays start here), as on the real sensor.", 0.0}, min_range_m);
    v(FieldInfo{"rate_hz", "scans per second (Hz; 5 as AEDE's VLP-16); the planner runs once per scan", 0.0}, rate_hz);
    v(FieldInfo{"range_noise_stddev_m", "Gaussian noise added to the range of each return (0 = exact).", 0.0}, range_noise_stddev_m);
    v(FieldInfo{"noise_seed", "seed of the range noise"}, noise_seed);
    v(FieldInfo{"threads", "ray-casting threads (results do not depend on it)", 1, 64}, threads);
  }
};

/// Throws InputError naming the field if the options make no sense.
void ValidateLidarOptions(const LidarOptions& options);

class RayCastLidar {
 public:
  RayCastLidar(const StaticGeometry& geometry, const LidarOptions& options);
  ~RayCastLidar();
  RayCastLidar(const RayCastLidar&) = delete;
  RayCastLidar& operator=(const RayCastLidar&) = delete;

  /// One full revolution seen from the sensor pose (x forward, z up). Ray i belongs to ring
  /// i / azimuth_samples and azimuth sample i % azimuth_samples.
  PointScan Scan(const Eigen::Isometry3d& T_world_sensor, double stamp_s);
  /// The same scan cast the plain way: one btCollisionWorld::rayTest per ray through a broadphase
  /// world per thread (what Scan did before the culling). The reference Scan is tested against and
  /// the benchmark's baseline; its worlds are built on first use.
  PointScan ScanWithBroadphase(const Eigen::Isometry3d& T_world_sensor, double stamp_s);

  const LidarOptions& options() const { return options_; }
  /// Unit ray directions in the sensor frame, in scan order.
  const std::vector<Eigen::Vector3d>& ray_directions_sensor() const { return directions_sensor_; }

 private:
  struct RayWorld;
  struct Culling;
  struct Chunks;
  struct Candidate;
  PointScan Cast(const Eigen::Isometry3d& T_world_sensor, double stamp_s, bool broadphase);
  /// Rays first * 64 + k * stride * 64 ... (blocks of 64): through the per-scan culling, or
  /// through ray_world's broadphase when it is given.
  void CastRange(const RayWorld* ray_world, const Eigen::Isometry3d& T_world_sensor, int first, int stride,
                 PointScan& scan, std::vector<Candidate>& scratch) const;
  void BinObjects(const Eigen::Vector3d& origin);

  LidarOptions options_;
  std::vector<Eigen::Vector3d> directions_sensor_;
  const StaticGeometry& geometry_;
  std::unique_ptr<Chunks> chunks_;  // the ray-test shapes of the big meshes
  std::vector<std::unique_ptr<btCollisionObject>> objects_;  // the static parts (big meshes in chunks), in no world
  std::unique_ptr<Culling> culling_;
  std::vector<std::unique_ptr<RayWorld>> worlds_;  // ScanWithBroadphase only
  Rng noise_rng_;
};

}  // namespace fpas::sim
