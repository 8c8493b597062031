// Planner kernels on synthetic data: scan insertion, frontier update, gain, RRT expansion,
// Dijkstra. Medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.

#include <benchmark/benchmark.h>

#include "fpas/common/rng.h"
#include <map>

#include "fpas/planner/fpas_planner.h"
#include "fpas/planner/occupancy_map.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

using testing::Cylinder;
using testing::LidarLayout;
using testing::SimulateScan;
using testing::SyntheticWorld;

// A forest-like world: flat ground and ~1 trunk per 40 m^2 around the drive line.
SyntheticWorld Forest() {
  SyntheticWorld world;
  Rng rng(7);
  for (int i = 0; i < 300; ++i) {
    world.cylinders.push_back({Vec2(rng.Uniform(-40.0, 120.0), rng.Uniform(-40.0, 40.0)), 0.3, 6.0});
  }
  return world;
}

// Scans along a straight drive at 2 m/s and 10 Hz (0.2 m apart), sensor 0.75 m up. Simulated
// once per azimuth count (the ray casting is setup, not what is measured).
const std::vector<PointScan>& Drive(int azimuth_samples) {
  static std::map<int, std::vector<PointScan>> cache;
  auto& scans = cache[azimuth_samples];
  if (scans.empty()) {
    const SyntheticWorld world = Forest();
    LidarLayout layout;
    layout.azimuth_samples = azimuth_samples;
    for (int i = 0; i < 120; ++i) scans.push_back(SimulateScan(world, Vec3(0.2 * i, 0.5, 0.75), layout));
  }
  return scans;
}

// A planner that has driven 60 scans (12 m) into the forest, for the planning kernels.
FpasPlanner& DrivenPlanner() {
  static FpasPlanner* planner = [] {
    auto* p = new FpasPlanner();
    const auto& scans = Drive(360);
    for (int i = 0; i < 60; ++i) {
      const Pose2 pose{Vec2(0.2 * i, 0.5), 0.0};
      p->UpdateMap(scans[static_cast<std::size_t>(i)], pose);
      p->Plan(pose, Vec2(100.0, 0.0));
    }
    return p;
  }();
  return *planner;
}
const Pose2 kDrivenPose{Vec2(0.2 * 59, 0.5), 0.0};

// Steady-state insertion while driving into new territory: the map holds the previous scans of
// the drive. At the end of the drive the map is rebuilt (untimed), so no scan is inserted twice
// into the same map (a repeated scan finds everything saturated and would flatter the numbers).
void BM_InsertScan(benchmark::State& state) {
  const auto& scans = Drive(static_cast<int>(state.range(0)));
  MapOptions options;
  options.free_range_m = static_cast<double>(state.range(1));
  options.key_threads = static_cast<int>(state.range(2));
  options.band_slope_deg = static_cast<double>(state.range(3));
  options.free_space_decimation = static_cast<int>(state.range(4));
  constexpr std::size_t kWarmup = 20;
  auto fresh_map = [&] {
    auto map = std::make_unique<OccupancyMap>(options);
    for (std::size_t i = 0; i < kWarmup; ++i) map->InsertScan(scans[i]);
    return map;
  };
  auto map = fresh_map();
  std::size_t next = kWarmup;
  double free_keys = 0.0;
  double changed_columns = 0.0;
  double inserted = 0.0;
  for (auto _ : state) {
    if (next == scans.size()) {
      state.PauseTiming();
      map = fresh_map();
      next = kWarmup;
      state.ResumeTiming();
    }
    const InsertStats stats = map->InsertScan(scans[next++]);
    free_keys += static_cast<double>(stats.free_keys);
    changed_columns += static_cast<double>(stats.changed_columns);
    inserted += 1.0;
  }
  state.counters["free_keys"] = free_keys / inserted;
  state.counters["changed_cols"] = changed_columns / inserted;
}
BENCHMARK(BM_InsertScan)
    ->ArgNames({"azimuth", "free_range_m", "threads", "band_slope_deg", "decimation"})
    ->Args({360, 15, 1, 5, 2})  // the defaults
    ->Args({900, 15, 1, 5, 2})
    ->Args({360, 15, 1, 5, 1})
    ->Args({900, 15, 1, 5, 1})
    ->Args({360, 15, 1, 0, 2})
    ->Args({360, 15, 1, 10, 2})
    ->Args({360, 30, 1, 5, 2})
    ->Args({900, 30, 1, 5, 2})
    ->Args({900, 15, 2, 5, 2})
    ->Unit(benchmark::kMillisecond);

// The reference without the band crop: a +-15 m band and free space cleared to 30 m.
void BM_InsertScanNoBand(benchmark::State& state) {
  const auto& scans = Drive(static_cast<int>(state.range(0)));
  MapOptions options;
  options.free_range_m = 30.0;
  options.ground_window_m = 15.0;
  auto map = std::make_unique<OccupancyMap>(options);
  std::size_t next = 0;
  for (auto _ : state) {
    if (next == scans.size()) {
      state.PauseTiming();
      map = std::make_unique<OccupancyMap>(options);
      next = 0;
      state.ResumeTiming();
    }
    map->InsertScan(scans[next++]);
  }
}
BENCHMARK(BM_InsertScanNoBand)->ArgNames({"azimuth"})->Arg(360)->Unit(benchmark::kMillisecond);

// Frontier detection over the 16 m window around the vehicle (+ global upkeep).
void BM_FrontierUpdate(benchmark::State& state) {
  FpasPlanner& planner = DrivenPlanner();
  FrontierDetector detector;
  for (auto _ : state) {
    detector.Update(planner.Map().Grid(), kDrivenPose.position_m);
    benchmark::DoNotOptimize(detector.Local().data());
  }
  state.counters["local"] = static_cast<double>(detector.Local().size());
}
BENCHMARK(BM_FrontierUpdate)->Unit(benchmark::kMicrosecond);

// Gain of one node (Eq. 1's summand), at nodes spread over the sensor range.
void BM_Gain(benchmark::State& state) {
  FpasPlanner& planner = DrivenPlanner();
  GainEvaluator gain;
  Rng rng(3);
  std::vector<Vec2> points;
  for (int i = 0; i < 64; ++i) points.push_back(kDrivenPose.position_m + Vec2(rng.Uniform(-12, 12), rng.Uniform(-12, 12)));
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(gain.Gain(planner.Map().Grid(), points[k++ % points.size()]));
}
BENCHMARK(BM_Gain)->Unit(benchmark::kMicrosecond);

// One cycle of the dynamic RRT: re-root the kept tree 0.2 m ahead and expand it.
void BM_RrtCycle(benchmark::State& state) {
  FpasPlanner& planner = DrivenPlanner();
  const TraversabilityGrid& grid = planner.Map().Grid();
  DynamicRrt base;
  Rng rng(1);
  base.Reroot(grid, kDrivenPose.position_m);
  for (int i = 0; i < 5; ++i) base.Expand(grid, kDrivenPose.position_m + Vec2(14.0, 0.0), rng);
  for (auto _ : state) {
    DynamicRrt tree = base;
    tree.Reroot(grid, kDrivenPose.position_m + Vec2(0.2, 0.0));
    benchmark::DoNotOptimize(tree.Expand(grid, kDrivenPose.position_m + Vec2(14.0, 0.0), rng));
  }
  state.counters["nodes"] = static_cast<double>(base.Nodes().size());
}
BENCHMARK(BM_RrtCycle)->Unit(benchmark::kMicrosecond);

// Dijkstra across a 2000-node graph (a jittered 40 x 50 lattice, 8-connected, ~2 m spacing).
void BM_Dijkstra(benchmark::State& state) {
  Graph graph;
  Rng rng(2);
  const int w = 40;
  const int h = 50;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) graph.AddNode(Vec3(2.0 * x + rng.Uniform(-0.5, 0.5), 2.0 * y + rng.Uniform(-0.5, 0.5), 0));
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (const auto& [dx, dy] : {std::pair{1, 0}, {0, 1}, {1, 1}, {-1, 1}}) {
        if (x + dx < 0 || x + dx >= w || y + dy >= h) continue;
        const int a = y * w + x;
        const int b = (y + dy) * w + x + dx;
        graph.AddEdge(a, b, (graph.Node(a) - graph.Node(b)).norm());
      }
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(DijkstraPath(graph, 0, w * h - 1));
  state.counters["nodes"] = static_cast<double>(graph.NodeCount());
}
BENCHMARK(BM_Dijkstra)->Unit(benchmark::kMicrosecond);

// A whole FPAS planning cycle (frontiers, stage, tree, gains, graph, path) on the driven map.
void BM_PlanCycle(benchmark::State& state) {
  FpasPlanner& planner = DrivenPlanner();
  for (auto _ : state) benchmark::DoNotOptimize(planner.Plan(kDrivenPose, Vec2(100.0, 0.0)));
  state.counters["graph_nodes"] = static_cast<double>(planner.Diagnostics().graph_node_count);
  state.counters["tree_nodes"] = static_cast<double>(planner.Diagnostics().tree_node_count);
}
BENCHMARK(BM_PlanCycle)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fpas::planner

BENCHMARK_MAIN();
