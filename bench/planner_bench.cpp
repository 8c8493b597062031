// Planner kernels on synthetic data: scan insertion, frontier update, gain, RRT expansion,
// Dijkstra. Medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.

#include <benchmark/benchmark.h>

#include "fpas/common/rng.h"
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

// Scans along a straight drive at 2 m/s and 10 Hz (0.2 m apart), sensor 0.75 m up.
std::vector<PointScan> Drive(int azimuth_samples, int count) {
  const SyntheticWorld world = Forest();
  LidarLayout layout;
  layout.azimuth_samples = azimuth_samples;
  std::vector<PointScan> scans;
  for (int i = 0; i < count; ++i) scans.push_back(SimulateScan(world, Vec3(0.2 * i, 0.5, 0.75), layout));
  return scans;
}

// Steady-state insertion: the map already holds the previous scans of the drive.
void BM_InsertScan(benchmark::State& state) {
  const auto scans = Drive(static_cast<int>(state.range(0)), 200);
  MapOptions options;
  options.free_range_m = static_cast<double>(state.range(1));
  options.key_threads = static_cast<int>(state.range(2));
  options.band_slope_deg = static_cast<double>(state.range(3));
  options.free_space_decimation = static_cast<int>(state.range(4));
  OccupancyMap map(options);
  for (int i = 0; i < 20; ++i) map.InsertScan(scans[static_cast<std::size_t>(i)]);
  std::size_t next = 20;
  InsertStats stats;
  for (auto _ : state) {
    stats = map.InsertScan(scans[next]);
    next = next + 1 < scans.size() ? next + 1 : 20;
  }
  state.counters["free_keys"] = static_cast<double>(stats.free_keys);
  state.counters["changed_cols"] = static_cast<double>(stats.changed_columns);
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

// The naive reference: the same scans through OctoMap's own insertPointCloud would be the
// baseline; here the closest equivalent with our options: no band crop (a huge window).
void BM_InsertScanNoBand(benchmark::State& state) {
  const auto scans = Drive(static_cast<int>(state.range(0)), 200);
  MapOptions options;
  options.free_range_m = 30.0;
  options.ground_window_m = 15.0;
  OccupancyMap map(options);
  for (int i = 0; i < 5; ++i) map.InsertScan(scans[static_cast<std::size_t>(i)]);
  std::size_t next = 5;
  for (auto _ : state) {
    map.InsertScan(scans[next]);
    next = next + 1 < scans.size() ? next + 1 : 5;
  }
}
BENCHMARK(BM_InsertScanNoBand)->ArgNames({"azimuth"})->Arg(360)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fpas::planner

BENCHMARK_MAIN();
