// Simulation kernels: physics steps per second and LiDAR scan cost, on a forest-like scene
// (flat ground, 300 trunks, 40 walls) so ray tests meet realistic clutter.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>

#include "fpas/app/harness/sim_rig.h"
#include "fpas/common/rng.h"
#include "fpas/worlds/registry.h"

namespace {

using namespace fpas;

worlds::WorldSpec ForestLikeScene() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.terrain = worlds::HeightGrid::Flat(world.bounds, 1.0);  // 1 m cells: 80k triangles, as rough terrain has
  Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    const Vec2 p(rng.Uniform(-75, 75), rng.Uniform(-75, 75));
    if (p.norm() < 3.0) continue;
    world.cylinders.push_back({Vec3(p.x(), p.y(), 2.0), rng.Uniform(0.15, 0.5), 4.0, "trunk"});
  }
  for (int i = 0; i < 40; ++i) {
    worlds::BoxObstacle wall;
    wall.T_world_box.translation() = Vec3(rng.Uniform(-70, 70), rng.Uniform(-70, 70), 1.4);
    wall.T_world_box.linear() = Eigen::AngleAxisd(rng.Uniform(0, kPi), Vec3::UnitZ()).toRotationMatrix();
    wall.half_extents_m = Vec3(3.75, 0.1, 1.4);
    wall.name = "wall";
    world.boxes.push_back(wall);
  }
  return world;
}

void BM_PhysicsStep(benchmark::State& state) {
  app::SimRig rig(ForestLikeScene(), {{}, {}, std::nullopt});
  rig.vehicle().SetControls({0.3, 0.0, 0.2});  // circling slowly near the origin
  for (auto _ : state) rig.Step();
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep);

void BM_LidarScan(benchmark::State& state) {
  const worlds::WorldSpec world = ForestLikeScene();
  sim::PhysicsWorld physics(world);
  sim::LidarOptions options;
  options.azimuth_samples = static_cast<int>(state.range(0));
  options.threads = static_cast<int>(state.range(1));
  sim::RayCastLidar lidar(physics.geometry(), options);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(0, 0, 0.75);
  for (auto _ : state) benchmark::DoNotOptimize(lidar.Scan(T, 0.0));
  const double rays = static_cast<double>(state.iterations()) * options.RaysPerScan();
  state.SetItemsProcessed(static_cast<std::int64_t>(rays));
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LidarScan)
    ->ArgNames({"azimuth", "threads"})
    ->Args({360, 1})
    ->Args({360, 2})
    ->Args({900, 1})
    ->Args({900, 2})
    ->Args({1800, 1})
    ->Args({1800, 2})
    ->UseRealTime()  // the scan's own threads do work the main thread's CPU time does not show
    ->Unit(benchmark::kMillisecond);

/// Default LiDAR (16 x 360, 2 threads) from the start pose of each built-in world; "/broadphase":
/// cast the plain way (a broadphase rayTest per ray, what every scan did before the culling).
void BM_LidarScanWorld(benchmark::State& state, const std::string& name, bool broadphase = false) {
  const worlds::WorldSpec world = worlds::MakeBuiltinWorld(name, 1);
  sim::PhysicsWorld physics(world);
  sim::RayCastLidar lidar(physics.geometry(), sim::LidarOptions{});
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(world.start.position_m.x(), world.start.position_m.y(),
                         world.terrain.HeightAt(world.start.position_m) + 0.75);
  T.linear() = Eigen::AngleAxisd(world.start.yaw_rad, Vec3::UnitZ()).toRotationMatrix();
  for (auto _ : state) benchmark::DoNotOptimize(broadphase ? lidar.ScanWithBroadphase(T, 0.0) : lidar.Scan(T, 0.0));
  const double rays = static_cast<double>(state.iterations()) * lidar.options().RaysPerScan();
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(physics.geometry().TriangleCount());
}
BENCHMARK_CAPTURE(BM_LidarScanWorld, forest_small, std::string("forest-small"))->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanWorld, forest, std::string("forest"))->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanWorld, tunnel, std::string("tunnel"))->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanWorld, garage, std::string("garage"))->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanWorld, forest_small/broadphase, std::string("forest-small"), true)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanWorld, forest/broadphase, std::string("forest"), true)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanWorld, tunnel/broadphase, std::string("tunnel"), true)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanWorld, garage/broadphase, std::string("garage"), true)->UseRealTime()->Unit(benchmark::kMillisecond);

/// Default LiDAR (16 x 360; 1 or 2 threads) on AEDE's forest (342 tree meshes, read in place from
/// ../shared; skipped without it), from the start and from beside the oaks the vehicle used to hit,
/// cast the current way (per-scan culling, "culled") and the plain way (a broadphase rayTest per
/// ray, "broadphase": what every scan did before), so one run gives the ratio.
void BM_LidarScanAedeForest(benchmark::State& state, bool broadphase) {
  sim::LidarOptions options;
  options.threads = static_cast<int>(state.range(0));
  const std::string file = std::string(FPAS_SOURCE_DIR) + "/worlds/examples/aede-forest.yaml";
  if (!std::filesystem::exists(std::string(FPAS_SHARED_DIR) + "/data/aede/forest.world")) {
    state.SkipWithError("AEDE data not found beside the project (../shared/data/aede)");
    return;
  }
  std::streambuf* cerr = std::cerr.rdbuf(nullptr);  // the house stand-in warnings
  const worlds::WorldSpec world = worlds::LoadWorld(file, 1);
  std::cerr.rdbuf(cerr);
  sim::PhysicsWorld physics(world);
  sim::RayCastLidar lidar(physics.geometry(), options);
  std::vector<Eigen::Isometry3d> poses;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(37.5, 37.0, 0.8), Vec3(46.0, 44.5, 0.7), Vec3(22.0, 55.5, 2.5), Vec3(-30, 20, 1.5)}) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Vec3(p.x(), p.y(), 0.75);
    T.linear() = Eigen::AngleAxisd(p.z(), Vec3::UnitZ()).toRotationMatrix();
    poses.push_back(T);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::Isometry3d& T = poses[k++ % poses.size()];
    benchmark::DoNotOptimize(broadphase ? lidar.ScanWithBroadphase(T, 0.0) : lidar.Scan(T, 0.0));
  }
  const double rays = static_cast<double>(state.iterations()) * lidar.options().RaysPerScan();
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(physics.geometry().TriangleCount());
}
BENCHMARK_CAPTURE(BM_LidarScanAedeForest, culled, false)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarScanAedeForest, broadphase, true)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
