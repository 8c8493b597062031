// Planner kernels on synthetic data: scan insertion, frontier update, gain, RRT expansion,
// global-graph update, Dijkstra, and the baselines' kernels (FAR's graph update, D* Lite's
// replanning, whole cycles). Each reports a throughput (items/s; what an item is, in the comment).
// Medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.

#include <benchmark/benchmark.h>

#include "fpas/common/rng.h"
#include <map>

#include <limits>

#include "fpas/planner/cost_to_go.h"
#include "fpas/planner/d_star_lite.h"
#include "fpas/planner/dsvp_graph.h"
#include "fpas/planner/far_planner.h"
#include "fpas/planner/registry.h"
#include "fpas/planner/grid_planner.h"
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

// A planner (by MakePlanner name) that has driven 60 scans (12 m) into the forest, for the
// planning kernels.
Planner& Driven(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Planner>> planners;
  auto& planner = planners[name];
  if (!planner) {
    planner = MakePlanner(name, PlannerConfig{});
    const auto& scans = Drive(360);
    for (int i = 0; i < 60; ++i) {
      const Pose2 pose{Vec2(0.2 * i, 0.5), 0.0};
      planner->UpdateMap(scans[static_cast<std::size_t>(i)], pose);
      planner->Plan(pose, Vec2(100.0, 0.0));
    }
  }
  return *planner;
}
FpasPlanner& DrivenPlanner() { return dynamic_cast<FpasPlanner&>(Driven("fpas")); }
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
  options.low_obstacle_height_m = 0.01 * static_cast<double>(state.range(5));  // cm; 0 = off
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
  std::int64_t rays = 0;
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
    rays += static_cast<std::int64_t>(stats.rays);
    inserted += 1.0;
  }
  state.SetItemsProcessed(rays);  // LiDAR rays inserted
  state.counters["free_keys"] = free_keys / inserted;
  state.counters["changed_cols"] = changed_columns / inserted;
}
BENCHMARK(BM_InsertScan)
    ->ArgNames({"azimuth", "free_range_m", "threads", "band_slope_deg", "decimation", "low_obstacle_cm"})
    ->Args({360, 15, 1, 5, 2, 10})  // the defaults (the rover's low-obstacle height)
    ->Args({360, 15, 1, 5, 2, 0})   // without the low-obstacle record
    ->Args({900, 15, 1, 5, 2, 10})
    ->Args({360, 15, 1, 5, 1, 10})
    ->Args({900, 15, 1, 5, 1, 10})
    ->Args({360, 15, 1, 0, 2, 10})
    ->Args({360, 15, 1, 10, 2, 10})
    ->Args({360, 30, 1, 5, 2, 10})
    ->Args({900, 30, 1, 5, 2, 10})
    ->Args({900, 15, 2, 5, 2, 10})
    ->Unit(benchmark::kMillisecond);

// The reference without the band crop: a +-15 m band and free space cleared to 30 m.
void BM_InsertScanNoBand(benchmark::State& state) {
  const auto& scans = Drive(static_cast<int>(state.range(0)));
  MapOptions options;
  options.free_range_m = 30.0;
  options.ground_window_m = 15.0;
  auto map = std::make_unique<OccupancyMap>(options);
  std::size_t next = 0;
  std::int64_t rays = 0;
  for (auto _ : state) {
    if (next == scans.size()) {
      state.PauseTiming();
      map = std::make_unique<OccupancyMap>(options);
      next = 0;
      state.ResumeTiming();
    }
    rays += static_cast<std::int64_t>(map->InsertScan(scans[next++]).rays);
  }
  state.SetItemsProcessed(rays);  // LiDAR rays inserted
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
  // Grid cells of the local disc examined per update.
  const double r_cells = detector.options().local_radius_m / planner.Map().Grid().resolution_m();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kPi * r_cells * r_cells));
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
  state.SetItemsProcessed(state.iterations());  // nodes evaluated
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
  std::int64_t added = 0;
  for (auto _ : state) {
    DynamicRrt tree = base;
    tree.Reroot(grid, kDrivenPose.position_m + Vec2(0.2, 0.0));
    added += tree.Expand(grid, kDrivenPose.position_m + Vec2(14.0, 0.0), rng);
  }
  state.counters["nodes"] = static_cast<double>(base.Nodes().size());
  state.SetItemsProcessed(added);  // tree nodes added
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
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(graph.NodeCount()));  // graph nodes searched
}
BENCHMARK(BM_Dijkstra)->Unit(benchmark::kMicrosecond);

// A whole planning cycle on the driven map: FPAS (frontiers, stage, tree, gains, graph, path),
// its dsvp-rrt and fpas-fixed variants, and the far and grid baselines. Items: cycles.
void BM_PlanCycle(benchmark::State& state, const std::string& name) {
  Planner& planner = Driven(name);
  for (auto _ : state) benchmark::DoNotOptimize(planner.Plan(kDrivenPose, Vec2(100.0, 0.0)));
  state.counters["graph_nodes"] = static_cast<double>(planner.Diagnostics().graph_node_count);
  state.counters["tree_nodes"] = static_cast<double>(planner.Diagnostics().tree_node_count);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_PlanCycle, fpas, std::string("fpas"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanCycle, fpas_fixed, std::string("fpas-fixed"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanCycle, dsvp_rrt, std::string("dsvp-rrt"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanCycle, far, std::string("far"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanCycle, grid, std::string("grid"))->Unit(benchmark::kMillisecond);

// The global-graph stage of a cycle (graph update + the stages' Dijkstra: diagnostics graph_ms),
// FPAS's Eq. 8 against DSVP's rules, timed by the planner itself. Items: cycles.
void BM_GlobalGraphUpdate(benchmark::State& state, const std::string& name) {
  Planner& planner = Driven(name);
  for (auto _ : state) {
    planner.Plan(kDrivenPose, Vec2(100.0, 0.0));
    state.SetIterationTime(planner.Diagnostics().phase_ms.graph * 1e-3);
  }
  state.counters["graph_nodes"] = static_cast<double>(planner.Diagnostics().graph_node_count);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_GlobalGraphUpdate, fpas, std::string("fpas"))->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_GlobalGraphUpdate, dsvp_rrt, std::string("dsvp-rrt"))->UseManualTime()->Unit(benchmark::kMicrosecond);

// DSVP's vertex rule alone: candidates along the driven line (1 m spacing, 3 m connections,
// 1.4 path ratio, each edge checked on the map) into a growing graph. Items: candidates.
void BM_DsvpVertexInsert(benchmark::State& state) {
  const TraversabilityGrid& grid = DrivenPlanner().Map().Grid();
  Rng rng(5);
  std::vector<Vec3> candidates;
  for (int i = 0; i < 4000; ++i) candidates.emplace_back(rng.Uniform(0.0, 14.0), rng.Uniform(-6.0, 6.0), 0.0);
  DsvpGraphBuilder builder;
  Graph graph;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == candidates.size()) {
      state.PauseTiming();
      graph = Graph();
      k = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(builder.AddPathVertex(graph, grid, candidates[k++]));
  }
  state.counters["graph_nodes"] = static_cast<double>(graph.NodeCount());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DsvpVertexInsert)->Unit(benchmark::kMicrosecond);

// FAR's graph update while driving into the forest (one scan and one cycle per iteration, the
// graph update timed by the planner: diagnostics graph_ms): contours (OpenCV) -> corner nodes
// matched to the graph -> visibility edges re-checked where obstacles changed. Items: graph nodes.
void BM_FarGraphUpdate(benchmark::State& state) {
  const auto& scans = Drive(360);
  constexpr std::size_t kWarmup = 20;
  auto fresh = [&] {
    auto far = std::make_unique<FarPlanner>();
    for (std::size_t i = 0; i < kWarmup; ++i) {
      far->UpdateMap(scans[i], {Vec2(0.2 * static_cast<double>(i), 0.5), 0.0});
      far->Plan({Vec2(0.2 * static_cast<double>(i), 0.5), 0.0}, Vec2(100.0, 0.0));
    }
    return far;
  };
  auto far = fresh();
  std::size_t next = kWarmup;
  std::int64_t nodes = 0;
  for (auto _ : state) {
    if (next == scans.size()) {
      far = fresh();
      next = kWarmup;
    }
    const Pose2 pose{Vec2(0.2 * static_cast<double>(next), 0.5), 0.0};
    far->UpdateMap(scans[next++], pose);
    far->Plan(pose, Vec2(100.0, 0.0));
    state.SetIterationTime(far->Diagnostics().phase_ms.graph * 1e-3);
    nodes += static_cast<std::int64_t>(far->NodeCount());
  }
  state.counters["graph_nodes"] = static_cast<double>(far->NodeCount());
  state.counters["graph_edges"] = static_cast<double>(far->VisibilityGraph().EdgeCount());
  state.SetItemsProcessed(nodes);
}
BENCHMARK(BM_FarGraphUpdate)->UseManualTime()->Unit(benchmark::kMillisecond);

// D* Lite's repair after a new obstacle appears on the path ahead (a 0.9 m blob 5-15 m out, seen
// from close by), on a 60 x 60 m window, against the same search from scratch. Items: expansions.
void BM_DStarLiteReplan(benchmark::State& state) {
  const bool from_scratch = state.range(0) != 0;
  auto grid = std::make_unique<TraversabilityGrid>(0.3);
  auto layer = std::make_unique<ObstacleLayer>(*grid, 3.0);  // each blob is "seen" from 3 m
  const CellIndex lo{-100, -100}, start{-80, 0}, goal{80, 0};
  DStarLite search;
  search.Reset(*layer, lo, 200, 200, goal);
  search.Plan(start);
  Rng rng(9);
  std::int64_t expansions = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::vector<CellIndex> path = search.Path(start);
    if (path.size() < 60) {  // walled in: start over on an empty map
      layer.reset();
      grid = std::make_unique<TraversabilityGrid>(0.3);
      layer = std::make_unique<ObstacleLayer>(*grid, 3.0);
      search.Reset(*layer, lo, 200, 200, goal);
      search.Plan(start);
      state.ResumeTiming();
      continue;
    }
    const CellIndex c = path[static_cast<std::size_t>(rng.Uniform(17, 50))];
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) grid->SetCell({c.x + dx, c.y + dy}, CellState::kObstacle, 0.0, true);
    }
    layer->Update(grid->CenterOf(c));
    state.ResumeTiming();
    if (from_scratch) {
      DStarLite scratch;
      scratch.Reset(*layer, lo, 200, 200, goal);
      benchmark::DoNotOptimize(scratch.Plan(start));
      expansions += static_cast<std::int64_t>(scratch.last_expansions());
      state.PauseTiming();
      search.Sync(*layer, {c.x - 5, c.y - 5}, {c.x + 5, c.y + 5});  // keep the incremental one in step
      search.Plan(start);
      state.ResumeTiming();
    } else {
      search.Sync(*layer, {c.x - 5, c.y - 5}, {c.x + 5, c.y + 5});
      benchmark::DoNotOptimize(search.Plan(start));
      expansions += static_cast<std::int64_t>(search.last_expansions());
    }
  }
  state.SetItemsProcessed(expansions);
}
BENCHMARK(BM_DStarLiteReplan)->ArgNames({"from_scratch"})->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// FPAS's cost-to-go field (cost_to_go.h) on a 60 x 60 m window (40 000 cells) or a 300 x 300 m one: the exhaustive
// search for a new goal (full = 1), and the unbudgeted repair after a 0.9 m blob appears 5-15 m
// from the vehicle between it and the goal (full = 0), the work a cycle's budget spreads out.
// Items: expansions.
void BM_CostToGoField(benchmark::State& state) {
  const bool full = state.range(0) != 0;
  // The region (and so the window, which covers it): 60 m fits the caches; 300 m (1 million
  // cells, a tunnel-sized world) does not.
  const double half_region_m = 0.5 * static_cast<double>(state.range(1));
  TraversabilityOptions options;
  options.region_min_m = Vec2(-half_region_m, -half_region_m);
  options.region_max_m = Vec2(half_region_m, half_region_m);
  auto grid = std::make_unique<TraversabilityGrid>(0.3, options);
  auto layer = std::make_unique<ObstacleLayer>(*grid, 3.0);  // each blob is "seen" from 3 m
  const Vec2 vehicle(-24.0, 0.0), goal(24.0, 0.0);
  auto field = std::make_unique<CostToGoField>(40.0, 4'000'000, std::numeric_limits<std::size_t>::max());
  field->Update(*layer, vehicle, goal, 0.5, 10.0);
  Rng rng(9);
  std::int64_t expansions = 0;
  int blobs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    if (++blobs > 60) {  // start over on an empty map before the blobs wall the goal in
      blobs = 0;
      field.reset();
      layer.reset();
      grid = std::make_unique<TraversabilityGrid>(0.3, options);
      layer = std::make_unique<ObstacleLayer>(*grid, 3.0);
      field = std::make_unique<CostToGoField>(40.0, 4'000'000, std::numeric_limits<std::size_t>::max());
      field->Update(*layer, vehicle, goal, 0.5, 10.0);
    }
    const Vec2 c = vehicle + Vec2(rng.Uniform(5.0, 15.0), rng.Uniform(-3.0, 3.0));
    testing::FillRect(*grid, c - Vec2(0.45, 0.45), c + Vec2(0.45, 0.45), CellState::kObstacle);
    layer->Update(c);
    state.ResumeTiming();
    if (full) {
      CostToGoField fresh(40.0, 4'000'000, std::numeric_limits<std::size_t>::max());
      fresh.Update(*layer, vehicle, goal, 0.5, 10.0);
      expansions += static_cast<std::int64_t>(fresh.last_expansions());
    } else {
      field->Update(*layer, vehicle, goal, 0.5, 20.0);
      expansions += static_cast<std::int64_t>(field->last_expansions());
    }
  }
  state.SetItemsProcessed(expansions);
}
BENCHMARK(BM_CostToGoField)
    ->ArgNames({"full", "region_m"})
    ->Args({0, 60})
    ->Args({1, 60})
    ->Args({0, 300})
    ->Args({1, 300})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fpas::planner

BENCHMARK_MAIN();
