#include "fpas/sim/lidar.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "fpas/common/error.h"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

namespace fpas::sim {

namespace {
constexpr int kRaysPerBlock = 64;
}  // namespace

struct RayCastLidar::RayWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionObject>> objects;

  ~RayWorld() {
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }
};

void ValidateLidarOptions(const LidarOptions& o) {
  auto fail = [](const std::string& field, double value, const std::string& why) {
    throw InputError("lidar option '" + field + "' = " + std::to_string(value) + ": " + why);
  };
  if (o.rings < 1) fail("rings", o.rings, "must be at least 1");
  if (o.azimuth_samples < 1) fail("azimuth_samples", o.azimuth_samples, "must be at least 1");
  if (!(o.highest_elevation_deg >= o.lowest_elevation_deg) || std::abs(o.lowest_elevation_deg) > 90.0 ||
      std::abs(o.highest_elevation_deg) > 90.0) {
    fail("highest_elevation_deg", o.highest_elevation_deg, "elevations must lie in [-90, 90] with highest >= lowest");
  }
  if (o.rings > 1 && o.highest_elevation_deg == o.lowest_elevation_deg) {
    fail("rings", o.rings, "several rings need distinct lowest and highest elevations");
  }
  if (!(o.max_range_m > 0.0) || !std::isfinite(o.max_range_m)) fail("max_range_m", o.max_range_m, "must be positive");
  if (!(o.min_range_m >= 0.0) || !(o.min_range_m < o.max_range_m)) {
    fail("min_range_m", o.min_range_m, "must be in [0, max_range_m)");
  }
  if (!(o.rate_hz > 0.0) || !std::isfinite(o.rate_hz)) fail("rate_hz", o.rate_hz, "must be positive");
  if (!(o.range_noise_stddev_m >= 0.0) || !std::isfinite(o.range_noise_stddev_m)) {
    fail("range_noise_stddev_m", o.range_noise_stddev_m, "must be >= 0");
  }
  if (o.threads < 1 || o.threads > 64) fail("threads", o.threads, "must be in [1, 64]");
}

RayCastLidar::RayCastLidar(const StaticGeometry& geometry, const LidarOptions& options)
    : options_(options), noise_rng_(options.noise_seed) {
  ValidateLidarOptions(options_);
  directions_sensor_.reserve(static_cast<std::size_t>(options_.RaysPerScan()));
  for (int ring = 0; ring < options_.rings; ++ring) {
    const double elevation_deg =
        options_.rings == 1
            ? options_.lowest_elevation_deg
            : options_.lowest_elevation_deg +
                  (options_.highest_elevation_deg - options_.lowest_elevation_deg) * ring / (options_.rings - 1);
    const double elevation = DegToRad(elevation_deg);
    for (int sample = 0; sample < options_.azimuth_samples; ++sample) {
      const double azimuth = 2.0 * kPi * sample / options_.azimuth_samples;
      directions_sensor_.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                      std::sin(elevation));
    }
  }
  for (int t = 0; t < options_.threads; ++t) {
    auto world = std::make_unique<RayWorld>();
    geometry.AddTo(world->world, world->objects);
    world->world.updateAabbs();
    // Objects added one by one leave an incrementally built tree; a top-down rebuild makes the
    // broadphase ray traversal (the largest cost of a scan) about a third cheaper (callgrind).
    world->broadphase.optimize();
    worlds_.push_back(std::move(world));
  }
}

RayCastLidar::~RayCastLidar() = default;

void RayCastLidar::CastRange(const RayWorld& ray_world, const Eigen::Isometry3d& T_world_sensor, int first, int stride,
                             PointScan& scan) const {
  const Eigen::Vector3d origin = T_world_sensor.translation();
  const Eigen::Matrix3d R = T_world_sensor.linear();
  const int count = static_cast<int>(directions_sensor_.size());
  for (int block = first * kRaysPerBlock; block < count; block += stride * kRaysPerBlock) {
    for (int i = block; i < std::min(block + kRaysPerBlock, count); ++i) {
      const Eigen::Vector3d direction = R * directions_sensor_[static_cast<std::size_t>(i)];
      const btVector3 from = ToBt(Vec3(origin + options_.min_range_m * direction));
      const btVector3 to = ToBt(Vec3(origin + options_.max_range_m * direction));
      btCollisionWorld::ClosestRayResultCallback callback(from, to);
      // Exact on convex shapes too (Bullet's default sub-simplex cast is ~1 cm off on cylinders).
      callback.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
      ray_world.world.rayTest(from, to, callback);
      const std::size_t k = static_cast<std::size_t>(i);
      if (callback.hasHit()) {
        scan.points_world[k] =
            Eigen::Vector3f(callback.m_hitPointWorld.x(), callback.m_hitPointWorld.y(), callback.m_hitPointWorld.z());
        scan.is_return[k] = 1;
      } else {
        scan.points_world[k] = (origin + options_.max_range_m * direction).cast<float>();
        scan.is_return[k] = 0;
      }
    }
  }
}

PointScan RayCastLidar::Scan(const Eigen::Isometry3d& T_world_sensor, double stamp_s) {
  PointScan scan;
  scan.stamp_s = stamp_s;
  scan.origin_world = T_world_sensor.translation();
  scan.max_range_m = options_.max_range_m;
  scan.points_world.resize(directions_sensor_.size());
  scan.is_return.resize(directions_sensor_.size());

  // Interleaved blocks of rays balance the load (low rings hit the ground early, high rings fly to
  // max range) while each thread writes whole cache lines of its own.
  const int thread_count = static_cast<int>(worlds_.size());
  std::vector<std::jthread> helpers;  // joined on unwinding too, if a thread fails to start
  helpers.reserve(static_cast<std::size_t>(thread_count - 1));
  for (int t = 1; t < thread_count; ++t) {
    helpers.emplace_back(
        [&, t] { CastRange(*worlds_[static_cast<std::size_t>(t)], T_world_sensor, t, thread_count, scan); });
  }
  CastRange(*worlds_.front(), T_world_sensor, 0, thread_count, scan);
  for (std::jthread& helper : helpers) helper.join();

  // Noise is drawn sequentially in ray order after casting, so it does not depend on threading.
  if (options_.range_noise_stddev_m > 0.0) {
    const Eigen::Vector3f origin = scan.origin_world.cast<float>();
    for (std::size_t i = 0; i < scan.points_world.size(); ++i) {
      if (!scan.is_return[i]) continue;
      const Eigen::Vector3f offset = scan.points_world[i] - origin;
      const double range = offset.norm();
      const double noisy = std::clamp(range + noise_rng_.Normal(0.0, options_.range_noise_stddev_m),
                                      options_.min_range_m, options_.max_range_m);
      scan.points_world[i] = origin + offset * static_cast<float>(noisy / range);
    }
  }
  return scan;
}

}  // namespace fpas::sim
