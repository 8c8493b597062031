// LiDAR ranges against geometry whose answer is known in closed form.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../support/test_worlds.h"
#include "fpas/common/error.h"
#include "fpas/common/rng.h"
#include "fpas/sim/lidar.h"
#include "fpas/sim/physics_world.h"
#include "fpas/worlds/registry.h"

namespace fpas::sim {
namespace {

constexpr double kSensorHeight = 0.75;

Eigen::Isometry3d SensorAt(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  return T;
}

double ElevationDeg(const LidarOptions& o, int ring) {
  return o.lowest_elevation_deg + (o.highest_elevation_deg - o.lowest_elevation_deg) * ring / (o.rings - 1);
}

double Range(const PointScan& scan, std::size_t i) {
  return (scan.points_world[i].cast<double>() - scan.origin_world).norm();
}

LidarOptions SmallLidar() {
  LidarOptions o;
  o.azimuth_samples = 360;
  o.threads = 1;
  return o;
}

TEST(Lidar, WallAtKnownDistance) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddBox(world, Vec3(10, -50, 0), Vec3(11, 50, 10), "wall");  // face at x = 10
  PhysicsWorld physics(world);
  const LidarOptions o = SmallLidar();
  RayCastLidar lidar(physics.geometry(), o);
  const PointScan scan = lidar.Scan(SensorAt(0, 0, kSensorHeight), 0.0);
  ASSERT_EQ(scan.size(), 16u * 360u);
  int wall_rays = 0;
  for (int ring = 0; ring < o.rings; ++ring) {
    const double elevation = DegToRad(ElevationDeg(o, ring));
    if (kSensorHeight + 10.0 * std::tan(elevation) <= 0.0) continue;  // reaches the ground first
    for (int sample : {0, 3, 357}) {  // azimuth 0, +3, -3 deg
      const double azimuth = DegToRad(sample <= 180 ? sample : sample - 360.0);
      const std::size_t i = static_cast<std::size_t>(ring * o.azimuth_samples + sample);
      ASSERT_TRUE(scan.is_return[i]) << "ring " << ring << " sample " << sample;
      EXPECT_NEAR(Range(scan, i), 10.0 / (std::cos(elevation) * std::cos(azimuth)), 2e-3);
      EXPECT_NEAR(scan.points_world[i].x(), 10.0, 2e-3);
      ++wall_rays;
    }
  }
  EXPECT_EQ(wall_rays, 3 * 10);  // rings at -3, -1, 1, ..., 15 deg reach the wall
}

TEST(Lidar, CylinderAtKnownDistance) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddCylinder(world, Vec2(8, 0), 0.5, 4.0, "trunk");
  PhysicsWorld physics(world);
  const LidarOptions o = SmallLidar();
  RayCastLidar lidar(physics.geometry(), o);
  const PointScan scan = lidar.Scan(SensorAt(0, 0, kSensorHeight), 0.0);
  for (int ring = 7; ring <= 12; ++ring) {  // -1 .. 9 deg: all cross the trunk below 4 m
    const double elevation = DegToRad(ElevationDeg(o, ring));
    const std::size_t i = static_cast<std::size_t>(ring * o.azimuth_samples);
    ASSERT_TRUE(scan.is_return[i]);
    EXPECT_NEAR(Range(scan, i), 7.5 / std::cos(elevation), 5e-3) << "ring " << ring;
  }
  // A ray 2 degrees off passes 8 * tan(2 deg) = 0.28 m from the axis: it hits the curved side at
  // the chord distance.
  const double offset = 8.0 * std::sin(DegToRad(2.0));
  const double expected_horizontal = 8.0 * std::cos(DegToRad(2.0)) - std::sqrt(0.25 - offset * offset);
  const std::size_t i = static_cast<std::size_t>(8 * o.azimuth_samples + 2);  // ring at +1 deg
  ASSERT_TRUE(scan.is_return[i]);
  EXPECT_NEAR(Range(scan, i) * std::cos(DegToRad(1.0)), expected_horizontal, 5e-3);
}

TEST(Lidar, GroundRingsFromMountHeightAndNoReturnsBeyondRange) {
  const worlds::WorldSpec world = worlds::MakeFlatWorld();
  PhysicsWorld physics(world);
  const LidarOptions o = SmallLidar();
  RayCastLidar lidar(physics.geometry(), o);
  const PointScan scan = lidar.Scan(SensorAt(3, -2, kSensorHeight), 1.5);
  EXPECT_EQ(scan.stamp_s, 1.5);
  for (int ring = 0; ring < o.rings; ++ring) {
    const double elevation = DegToRad(ElevationDeg(o, ring));
    const double ground_range = elevation < 0.0 ? kSensorHeight / std::sin(-elevation) : INFINITY;
    for (int sample = 0; sample < o.azimuth_samples; sample += 37) {
      const std::size_t i = static_cast<std::size_t>(ring * o.azimuth_samples + sample);
      if (ground_range <= o.max_range_m) {
        ASSERT_TRUE(scan.is_return[i]) << "ring " << ring;
        EXPECT_NEAR(Range(scan, i), ground_range, 2e-3 * ground_range) << "ring " << ring;
        EXPECT_NEAR(scan.points_world[i].z(), 0.0, 1e-3);
      } else {
        EXPECT_FALSE(scan.is_return[i]) << "ring " << ring;
        EXPECT_NEAR(Range(scan, i), o.max_range_m, 1e-4);
      }
    }
  }
  // -15 .. -3 deg reach the ground within 30 m (-1 deg would need 43 m).
  EXPECT_EQ(scan.ReturnCount(), 7u * 360u);
}

TEST(Lidar, ReturnsCloserThanMinimumRangeAreDropped) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddBox(world, Vec3(0.2, -5, 0), Vec3(0.22, 5, 5), "thin panel");  // inside min range
  PhysicsWorld physics(world);
  LidarOptions o = SmallLidar();
  o.min_range_m = 0.3;
  RayCastLidar lidar(physics.geometry(), o);
  const PointScan scan = lidar.Scan(SensorAt(0, 0, kSensorHeight), 0.0);
  const std::size_t forward_up = static_cast<std::size_t>(15 * o.azimuth_samples);  // +15 deg, azimuth 0
  EXPECT_FALSE(scan.is_return[forward_up]);
}

worlds::WorldSpec ClutteredWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  testing::AddBox(world, Vec3(6, -3, 0), Vec3(7, 3, 2.5), "wall");
  testing::AddCylinder(world, Vec2(-4, 2), 0.3, 3.0, "tree");
  testing::AddCylinder(world, Vec2(-2, -6), 0.8, 1.0, "stump");
  worlds::MeshInstance cube{worlds::UnitCubeMesh(), Eigen::Isometry3d::Identity(), Vec3(1, 1.5, 0.75), "crate"};  // 2 x 3 x 1.5 m
  cube.T_world_mesh.translation() = Vec3(2, 7, 0.75);
  cube.T_world_mesh.linear() = Eigen::AngleAxisd(0.4, Vec3::UnitZ()).toRotationMatrix();
  world.meshes.push_back(cube);
  return world;
}

TEST(Lidar, SeesScaledMeshInstances) {
  const worlds::WorldSpec world = ClutteredWorld();
  PhysicsWorld physics(world);
  LidarOptions o = SmallLidar();
  RayCastLidar lidar(physics.geometry(), o);
  // Looking along +y from (2, 0): the crate (scaled 3 m deep, rotated) occupies y around 7.
  const PointScan scan = lidar.Scan(SensorAt(2, 0, kSensorHeight, kPi / 2), 0.0);
  const std::size_t i = static_cast<std::size_t>(8 * o.azimuth_samples);  // +1 deg, straight ahead
  ASSERT_TRUE(scan.is_return[i]);
  EXPECT_GT(scan.points_world[i].y(), 4.5);
  EXPECT_LT(scan.points_world[i].y(), 7.0);
}

TEST(Lidar, MultiThreadedScanEqualsSingleThreadedExactly) {
  const worlds::WorldSpec world = ClutteredWorld();
  PhysicsWorld physics(world);
  LidarOptions o;
  o.azimuth_samples = 900;
  o.threads = 1;
  RayCastLidar single(physics.geometry(), o);
  o.threads = 2;
  RayCastLidar dual(physics.geometry(), o);
  o.threads = 3;
  RayCastLidar triple(physics.geometry(), o);
  Eigen::Isometry3d T = SensorAt(0.3, 0.2, 0.8, 0.3);
  T.linear() = T.linear() * Eigen::AngleAxisd(0.05, Vec3::UnitX()).toRotationMatrix();  // a little roll
  const PointScan a = single.Scan(T, 0.0), b = dual.Scan(T, 0.0), c = triple.Scan(T, 0.0);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.ReturnCount(), 1000u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.is_return[i], b.is_return[i]) << i;
    ASSERT_EQ(a.points_world[i], b.points_world[i]) << i;
    ASSERT_EQ(a.points_world[i], c.points_world[i]) << i;
  }
}

/// A mesh-heavy world: 150 instances (scaled, rotated, some tilted) of a "tree" of thin random
/// triangles (enough for the LiDAR to cut it into chunks with walk trees of their own) and of the
/// unit cube, a thin floor slab, boxes and cylinders, and an enclosing roof.
worlds::WorldSpec MeshForestWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  Rng rng(7);
  auto tree = std::make_shared<worlds::TriangleMesh>();
  for (int t = 0; t < 1200; ++t) {
    const Eigen::Vector3f c(static_cast<float>(rng.Uniform(-1.5, 1.5)), static_cast<float>(rng.Uniform(-1.5, 1.5)),
                            static_cast<float>(rng.Uniform(0.0, 5.0)));
    const auto base = static_cast<std::int32_t>(tree->vertices_m.size());
    for (int v = 0; v < 3; ++v) {
      tree->vertices_m.push_back(c + Eigen::Vector3f(static_cast<float>(rng.Uniform(-0.4, 0.4)),
                                                     static_cast<float>(rng.Uniform(-0.4, 0.4)),
                                                     static_cast<float>(rng.Uniform(-0.4, 0.4))));
    }
    tree->triangles.push_back({base, base + 1, base + 2});
  }
  for (int k = 0; k < 150; ++k) {
    worlds::MeshInstance instance;
    instance.mesh = k % 3 == 0 ? worlds::UnitCubeMesh() : tree;
    instance.T_world_mesh.translation() = Vec3(rng.Uniform(-40, 40), rng.Uniform(-40, 40), rng.Uniform(-0.5, 0.5));
    instance.T_world_mesh.linear() = (Eigen::AngleAxisd(rng.Uniform(-kPi, kPi), Vec3::UnitZ()) *
                                      Eigen::AngleAxisd(k % 5 == 0 ? 0.3 : 0.0, Vec3::UnitX()))
                                         .toRotationMatrix();
    if (k % 2 == 0) instance.scale = Vec3(rng.Uniform(0.5, 2.0), rng.Uniform(0.5, 2.0), rng.Uniform(0.5, 2.0));
    world.meshes.push_back(instance);
  }
  testing::AddBox(world, Vec3(-6, -6, 0.02), Vec3(6, 6, 0.05), "floor slab");
  testing::AddBox(world, Vec3(-50, -50, 6.0), Vec3(50, 50, 6.2), "roof");
  testing::AddBox(world, Vec3(3, -1, 0), Vec3(3.2, 1, 2), "wall");
  testing::AddCylinder(world, Vec2(-2, 1), 0.3, 3.0, "trunk");
  return world;
}

// The per-scan culling must not change a single return: every point bit for bit as a plain
// btCollisionWorld::rayTest per ray through Bullet's broadphase (the way every scan was cast
// before), from poses inside, beside and above the clutter, level and tilted.
TEST(Lidar, CulledScanEqualsPlainBroadphaseRayTestsExactly) {
  const worlds::WorldSpec world = MeshForestWorld();
  PhysicsWorld physics(world);
  for (int threads : {1, 2}) {
    LidarOptions o;
    o.threads = threads;
    o.rings = 32;  // more elevations than the default, over a wider fan
    o.lowest_elevation_deg = -40;
    o.highest_elevation_deg = 60;
    RayCastLidar lidar(physics.geometry(), o);
    std::size_t returns = 0;
    for (int pose = 0; pose < 8; ++pose) {
      Eigen::Isometry3d T = SensorAt(-35.0 + 10.0 * pose, 0.7 * pose - 3.0, pose == 7 ? 9.0 : 0.8, 0.7 * pose);
      T.linear() = T.linear() * Eigen::AngleAxisd(0.1 * (pose % 3), Vec3::UnitX()).toRotationMatrix() *
                   Eigen::AngleAxisd(-0.08 * (pose % 2), Vec3::UnitY()).toRotationMatrix();
      const PointScan a = lidar.Scan(T, 0.0), b = lidar.ScanWithBroadphase(T, 0.0);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.is_return[i], b.is_return[i]) << "pose " << pose << " ray " << i;
        ASSERT_EQ(a.points_world[i], b.points_world[i]) << "pose " << pose << " ray " << i;
      }
      returns += a.ReturnCount();
    }
    EXPECT_GT(returns, 8u * 5000u);  // most rays hit something: the comparison covers hits
  }
}

// The same on the built-in worlds with big meshes: the rough terrain of the forest and the
// tunnel's mesh (both cut into chunks), from the start and from points along the way.
TEST(Lidar, CulledScanEqualsPlainBroadphaseRayTestsOnBuiltinWorlds) {
  for (const std::string name : {"forest", "tunnel"}) {
    const worlds::WorldSpec world = worlds::MakeBuiltinWorld(name, 1);
    PhysicsWorld physics(world);
    RayCastLidar lidar(physics.geometry(), LidarOptions{});
    std::vector<Vec2> points = {world.start.position_m};
    for (const Vec2& goal : world.goals) points.push_back(0.5 * (points.back() + goal));
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Vec2& p = points[k];
      const Eigen::Isometry3d T = SensorAt(p.x(), p.y(), world.terrain.HeightAt(p) + kSensorHeight, 0.9 * static_cast<double>(k));
      const PointScan a = lidar.Scan(T, 0.0), b = lidar.ScanWithBroadphase(T, 0.0);
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.is_return[i], b.is_return[i]) << name << " point " << k << " ray " << i;
        ASSERT_EQ(a.points_world[i], b.points_world[i]) << name << " point " << k << " ray " << i;
      }
    }
  }
}

// The same on AEDE's forest (342 tree meshes, read in place from ../shared), from beside the
// oaks the vehicle used to hit.
TEST(Lidar, CulledScanEqualsPlainBroadphaseRayTestsOnAedeForest) {
  const std::string file = std::string(FPAS_SOURCE_DIR) + "/worlds/examples/aede-forest.yaml";
  if (!std::filesystem::exists(std::string(FPAS_SHARED_DIR) + "/data/aede/forest.world")) {
    GTEST_SKIP() << "AEDE data not found at " << FPAS_SHARED_DIR << "/data/aede (public data; place it beside the project)";
  }
  const worlds::WorldSpec world = worlds::LoadWorld(file, 1);
  PhysicsWorld physics(world);
  RayCastLidar lidar(physics.geometry(), LidarOptions{});
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(37.5, 37.0, 0.8), Vec3(46.0, 44.5, 0.7), Vec3(22.0, 55.5, 2.5), Vec3(-30, 20, 1.5),
                        Vec3(-55, 55, 4.0), Vec3(60, -60, 5.0), Vec3(10, -35, 3.0)}) {
    const Eigen::Isometry3d T = SensorAt(p.x(), p.y(), kSensorHeight, p.z());
    const PointScan a = lidar.Scan(T, 0.0), b = lidar.ScanWithBroadphase(T, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.is_return[i], b.is_return[i]) << "ray " << i;
      ASSERT_EQ(a.points_world[i], b.points_world[i]) << "ray " << i;
    }
  }
}

TEST(Lidar, CulledScanEqualsPlainBroadphaseRayTestsOnAedeTunnel) {
  // The sensor pose of aede-tunnel's fpas run, seed 10, at t = 8.4 s: there the walk of Bullet's
  // quantized BVH over 128-triangle chunks gave ray 1326 a hit z one float bit off the plain
  // broadphase rayTest's (-0.00807011 against -0.00807005 m), and the run's trajectory parted
  // from the reference at t = 126.4 s.
  const std::string file = std::string(FPAS_SOURCE_DIR) + "/worlds/examples/aede-tunnel.yaml";
  if (!std::filesystem::exists(std::string(FPAS_SHARED_DIR) + "/data/aede/tunnel.dae")) {
    GTEST_SKIP() << "AEDE data not found at " << FPAS_SHARED_DIR << "/data/aede (public data; place it beside the project)";
  }
  const worlds::WorldSpec world = worlds::LoadWorld(file, 1);
  PhysicsWorld physics(world);
  RayCastLidar lidar(physics.geometry(), LidarOptions{});
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M << 0.46227759122848511, 0.88673526048660278, -2.082289029203821e-05, 20.465387335862488,  //
      -0.88673526048660278, 0.46227759122848511, -7.5376096901891287e-06, -74.359096858087668,  //
      2.9420916689559817e-06, 2.1948859284748323e-05, 1, 0.74192969799041752,  //
      0, 0, 0, 1;
  const Eigen::Isometry3d T(M);
  const PointScan a = lidar.Scan(T, 8.4), b = lidar.ScanWithBroadphase(T, 8.4);
  ASSERT_GT(a.size(), 1326U);
  EXPECT_EQ(b.is_return[1326], 1);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.is_return[i], b.is_return[i]) << "ray " << i;
    ASSERT_EQ(a.points_world[i], b.points_world[i]) << "ray " << i;
  }
}

TEST(Lidar, RangeNoiseHasTheRequestedSpreadAndIsSeeded) {
  const worlds::WorldSpec world = worlds::MakeFlatWorld();
  PhysicsWorld physics(world);
  LidarOptions o = SmallLidar();
  o.range_noise_stddev_m = 0.05;
  o.noise_seed = 7;
  RayCastLidar noisy(physics.geometry(), o);
  RayCastLidar same_seed(physics.geometry(), o);
  o.noise_seed = 8;
  RayCastLidar other_seed(physics.geometry(), o);
  const Eigen::Isometry3d T = SensorAt(0, 0, kSensorHeight);
  const PointScan a = noisy.Scan(T, 0.0), b = same_seed.Scan(T, 0.0), c = other_seed.Scan(T, 0.0);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (int ring = 0; ring < 7; ++ring) {  // ground rings, known true range
    const double truth = kSensorHeight / std::sin(-DegToRad(ElevationDeg(o, ring)));
    for (int sample = 0; sample < o.azimuth_samples; ++sample) {
      const std::size_t i = static_cast<std::size_t>(ring * o.azimuth_samples + sample);
      const double error = Range(a, i) - truth;
      sum += error;
      sum_sq += error * error;
      ++n;
    }
  }
  const double mean = sum / n;
  const double stddev = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(stddev, 0.05, 0.005);
  EXPECT_EQ(a.points_world, b.points_world);
  EXPECT_NE(a.points_world, c.points_world);
}

TEST(Lidar, RejectsNonsenseOptions) {
  const worlds::WorldSpec world = worlds::MakeFlatWorld();
  PhysicsWorld physics(world);
  LidarOptions o;
  o.azimuth_samples = 0;
  EXPECT_THROW(RayCastLidar(physics.geometry(), o), InputError);
  o = {};
  o.min_range_m = 40.0;
  EXPECT_THROW(RayCastLidar(physics.geometry(), o), InputError);
  o = {};
  o.rate_hz = std::nan("");
  EXPECT_THROW(RayCastLidar(physics.geometry(), o), InputError);
}

}  // namespace
}  // namespace fpas::sim
