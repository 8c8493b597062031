#include "plot_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <limits>
#include <set>
#include <type_traits>

#include "fpas/app/io.h"
#include "fpas/common/error.h"
#include "fpas/common/stats.h"
#include "fpas/render/bar_chart.h"
#include "fpas/render/top_down_plot.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {

namespace {

namespace fs = std::filesystem;

struct PlotArguments {
  std::string run_dir;
  int width_px = 1200;
};

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read '" + file.string() + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + file.string() + "' is not valid JSON: " + e.what());
  }
}

/// A field of a JSON file, with an InputError naming the file and field when it is missing or of
/// the wrong type.
template <class T>
T Field(const nlohmann::json& json, const char* key, const fs::path& file) {
  try {
    return json.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError("'" + file.string() + "': field '" + key + "' is missing or not a " +
                     (std::is_same_v<T, std::string> ? "string" : "number"));
  }
}

/// The world a run drove in (metrics.json names it), with the goals it was given.
worlds::WorldSpec WorldOfRun(const nlohmann::json& metrics, const fs::path& metrics_file) {
  if (!metrics.contains("world_source") || !metrics.contains("world_seed")) {
    throw InputError("'" + metrics_file.string() + "' lacks world_source / world_seed (written by an older fpas?)");
  }
  worlds::WorldSpec world = worlds::LoadWorldUnchecked(Field<std::string>(metrics, "world_source", metrics_file),
                                                       Field<std::uint64_t>(metrics, "world_seed", metrics_file));
  if (metrics.contains("goals")) {
    world.goals.clear();
    try {
      for (const auto& g : metrics["goals"]) world.goals.emplace_back(g.at("goal").at(0).get<double>(), g.at("goal").at(1).get<double>());
    } catch (const nlohmann::json::exception&) {
      throw InputError("'" + metrics_file.string() + "': goals[].goal must be [x, y]");
    }
  }
  return world;
}

/// The world's ground-truth obstacles, start and goals under everything else.
void DrawWorld(render::TopDownPlot& plot, const worlds::WorldSpec& world, const worlds::OccupancyGrid2& obstacles) {
  plot.DrawOccupancy(obstacles.occupied, obstacles.cols, obstacles.rows, obstacles.origin_m, obstacles.cell_size_m);
  plot.DrawDisc(world.start.position_m, 7.0, {0.1f, 0.75f, 0.2f, 1.0f}, "start");
  for (std::size_t g = 0; g < world.goals.size(); ++g) {
    plot.DrawDisc(world.goals[g], 7.0, {0.9f, 0.1f, 0.1f, 1.0f}, "goal " + std::to_string(g + 1));
  }
}

std::vector<Vec2> TrailOf(const std::vector<TrajectorySample>& trajectory) {
  std::vector<Vec2> points;
  points.reserve(trajectory.size());
  for (const TrajectorySample& s : trajectory) points.push_back(s.position_m.head<2>());
  return points;
}

/// Draws graph.json (nodes and edges) over the plot; returns the node count.
std::size_t DrawGraph(render::TopDownPlot& plot, const fs::path& graph_file) {
  const nlohmann::json graph = ReadJson(graph_file);
  std::vector<Vec2> nodes;
  std::vector<std::pair<Vec2, Vec2>> edges;
  try {
    for (const auto& n : graph.at("nodes")) nodes.emplace_back(n.at(0).get<double>(), n.at(1).get<double>());
    for (const auto& e : graph.at("edges")) {
      const std::size_t a = e.at(0).get<std::size_t>(), b = e.at(1).get<std::size_t>();
      if (a < nodes.size() && b < nodes.size()) edges.emplace_back(nodes[a], nodes[b]);
    }
  } catch (const nlohmann::json::exception&) {
    throw InputError("'" + graph_file.string() + "': expected {\"nodes\": [[x, y, z], ...], \"edges\": [[i, j], ...]}");
  }
  plot.DrawSegments(edges, {0.1f, 0.7f, 0.3f, 0.8f}, 1.2);
  for (const Vec2& n : nodes) plot.DrawDisc(n, 2.0, {0.05f, 0.45f, 0.15f, 1.0f});
  return nodes.size();
}

// ---- One run -----------------------------------------------------------------------------------

int PlotRun(const fs::path& dir, int width_px) {
  const nlohmann::json metrics = ReadJson(dir / "metrics.json");
  const std::vector<TrajectorySample> trajectory = ReadTrajectoryCsv(dir / "trajectory.csv");
  const worlds::WorldSpec world = WorldOfRun(metrics, dir / "metrics.json");
  const worlds::OccupancyGrid2 obstacles = worlds::RasterizeObstacles(world, worlds::GroundTruthOptions{});

  const std::vector<Vec2> points = TrailOf(trajectory);
  std::vector<double> times;
  for (const TrajectorySample& s : trajectory) times.push_back(s.time_s);
  const std::string title = metrics.value("planner", std::string("?")) + " in " + world.name + " (seed " +
                            std::to_string(metrics.value("seed", 0)) + "): " +
                            std::to_string(static_cast<int>(metrics.value("travel_distance_m", 0.0))) + " m driven";

  render::TopDownPlot trajectory_plot(world.bounds.min_m, world.bounds.max_m, width_px);
  DrawWorld(trajectory_plot, world, obstacles);
  trajectory_plot.DrawTimedPolyline(points, times, 3.0);
  trajectory_plot.DrawTimeColorBar(times.empty() ? 0.0 : times.front(), times.empty() ? 0.0 : times.back(), "time (s)");
  trajectory_plot.DrawTitle(title);
  trajectory_plot.WritePng(dir / "trajectory.png");
  std::printf("wrote %s\n", (dir / "trajectory.png").c_str());

  if (fs::exists(dir / "graph.json")) {
    render::TopDownPlot graph_plot(world.bounds.min_m, world.bounds.max_m, width_px);
    DrawWorld(graph_plot, world, obstacles);
    graph_plot.DrawPolyline(points, {0.6f, 0.6f, 0.6f, 1.0f}, 1.5);
    const std::size_t nodes = DrawGraph(graph_plot, dir / "graph.json");
    graph_plot.DrawTitle("global graph: " + std::to_string(nodes) + " nodes");
    graph_plot.WritePng(dir / "graph.png");
    std::printf("wrote %s\n", (dir / "graph.png").c_str());
  }
  return 0;
}

// ---- A bench folder: DIR/<world>/<planner>/seed-<S>/metrics.json ------------------------------

struct BenchRun {
  std::string world;    ///< the world's folder name
  std::string planner;  ///< the planner's folder name
  std::uint64_t seed = 0;
  fs::path dir;
  nlohmann::json metrics;
  double planner_ms = 0.0;  ///< mean planner time per cycle over the whole run
  double travel_m = 0.0;
  bool success = false;
};

/// "seed-<digits>" -> the number.
bool ParseSeedFolder(const std::string& name, std::uint64_t* seed) {
  if (name.rfind("seed-", 0) != 0 || name.size() == 5) return false;
  for (std::size_t i = 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  *seed = std::stoull(name.substr(5));
  return true;
}

std::vector<fs::path> SortedSubfolders(const fs::path& dir) {
  std::vector<fs::path> folders;
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
    if (e.is_directory()) folders.push_back(e.path());
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

std::vector<BenchRun> FindBenchRuns(const fs::path& dir) {
  std::vector<BenchRun> runs;
  for (const fs::path& world_dir : SortedSubfolders(dir)) {
    for (const fs::path& planner_dir : SortedSubfolders(world_dir)) {
      for (const fs::path& seed_dir : SortedSubfolders(planner_dir)) {
        BenchRun run;
        if (!ParseSeedFolder(seed_dir.filename().string(), &run.seed) || !fs::exists(seed_dir / "metrics.json")) continue;
        run.world = world_dir.filename().string();
        run.planner = planner_dir.filename().string();
        run.dir = seed_dir;
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

void ReadBenchMetrics(BenchRun& run) {
  const fs::path file = run.dir / "metrics.json";
  run.metrics = ReadJson(file);
  run.success = run.metrics.value("success", false);
  run.travel_m = Field<double>(run.metrics, "travel_distance_m", file);
  // Per-goal means weighted by their cycles: the mean over every cycle of the run.
  double total_ms = 0.0, cycles = 0.0;
  if (run.metrics.contains("goals")) {
    for (const auto& g : run.metrics["goals"]) {
      const double n = g.value("planner_cycles", 0.0);
      total_ms += n * g.value("planner_time_ms_mean", 0.0);
      cycles += n;
    }
  }
  run.planner_ms = cycles > 0.0 ? total_ms / cycles : 0.0;
}

/// fpas and fpas-fixed first (the paper's comparison), then the others by name.
std::vector<std::string> PlannerOrder(const std::vector<BenchRun>& runs) {
  std::set<std::string> names;
  for (const BenchRun& r : runs) names.insert(r.planner);
  std::vector<std::string> order;
  for (const char* first : {"fpas", "fpas-fixed"}) {
    if (names.erase(first) != 0) order.emplace_back(first);
  }
  order.insert(order.end(), names.begin(), names.end());
  return order;
}

/// Sample standard deviation (0 for fewer than two values): the spread over seeds.
double Spread(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double mean = Mean(values);
  double sum = 0.0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

/// The paper's Fig. 7 for one world and seed: the global graph of fpas and of fpas-fixed side by
/// side over the ground-truth map, node counts in the titles.
void PlotGraphComparison(const BenchRun& adaptive, const BenchRun& fixed, int width_px, const fs::path& file) {
  const worlds::WorldSpec world = WorldOfRun(adaptive.metrics, adaptive.dir / "metrics.json");
  const worlds::OccupancyGrid2 obstacles = worlds::RasterizeObstacles(world, worlds::GroundTruthOptions{});
  const int panel_px = std::max(64, width_px / 2);
  std::vector<std::unique_ptr<render::TopDownPlot>> panels;
  for (const BenchRun* run : {&adaptive, &fixed}) {
    auto plot = std::make_unique<render::TopDownPlot>(world.bounds.min_m, world.bounds.max_m, panel_px, false);
    DrawWorld(*plot, world, obstacles);
    plot->DrawPolyline(TrailOf(ReadTrajectoryCsv(run->dir / "trajectory.csv")), {0.6f, 0.6f, 0.6f, 1.0f}, 1.5);
    const std::size_t nodes = DrawGraph(*plot, run->dir / "graph.json");
    plot->DrawTitle(std::string(run == &adaptive ? "adaptive sampling" : "fixed sampling") + " (" + run->planner + "): " +
                    std::to_string(nodes) + " nodes");
    panels.push_back(std::move(plot));
  }
  render::TopDownPlot::WritePngSideBySide({panels[0].get(), panels[1].get()}, file);
  std::printf("wrote %s\n", file.c_str());
}

int PlotBench(const fs::path& dir, std::vector<BenchRun> runs, int width_px) {
  if (width_px < 200) throw InputError("--width " + std::to_string(width_px) + ": a bench folder's charts need at least 200 px");
  for (BenchRun& run : runs) ReadBenchMetrics(run);
  std::vector<std::string> worlds_in_order;
  for (const BenchRun& r : runs) {
    if (std::find(worlds_in_order.begin(), worlds_in_order.end(), r.world) == worlds_in_order.end()) worlds_in_order.push_back(r.world);
  }
  const std::vector<std::string> planners = PlannerOrder(runs);

  // Fig. 7: every world and seed with both an fpas and an fpas-fixed run that wrote its graph.
  int comparisons = 0;
  for (const BenchRun& a : runs) {
    if (a.planner != "fpas" || !fs::exists(a.dir / "graph.json")) continue;
    for (const BenchRun& b : runs) {
      if (b.planner != "fpas-fixed" || b.world != a.world || b.seed != a.seed || !fs::exists(b.dir / "graph.json")) continue;
      PlotGraphComparison(a, b, width_px, dir / ("graphs-" + a.world + "-seed-" + std::to_string(a.seed) + ".png"));
      ++comparisons;
    }
  }
  if (comparisons == 0) std::printf("no world and seed has both an fpas and an fpas-fixed run with graph.json: no graph comparison\n");

  // The paper's tables as bar charts: mean over seeds, error bars = standard deviation over seeds.
  render::BarChart time_chart{"Planner time per planning cycle (mean over seeds, bars: standard deviation)", "planner time per cycle (ms)",
                              worlds_in_order, {}};
  render::BarChart distance_chart{"Travel distance over the goal sequence (successful runs; bars: standard deviation)",
                                  "travel distance (m)", worlds_in_order, {}};
  std::printf("%-16s %-12s %5s %8s %18s %20s\n", "world", "planner", "runs", "success", "planner ms/cycle", "travel m (success)");
  for (std::size_t p = 0; p < planners.size(); ++p) {
    render::BarSeries time_series{planners[p], render::SeriesColor(p), {}, {}, {}};
    render::BarSeries distance_series{planners[p], render::SeriesColor(p), {}, {}, {}};
    for (const std::string& world : worlds_in_order) {
      std::vector<double> times, distances;
      int count = 0;
      for (const BenchRun& r : runs) {
        if (r.world != world || r.planner != planners[p]) continue;
        ++count;
        times.push_back(r.planner_ms);
        if (r.success) distances.push_back(r.travel_m);
      }
      const double nan = std::numeric_limits<double>::quiet_NaN();
      time_series.values.push_back(times.empty() ? nan : Mean(times));
      time_series.errors.push_back(Spread(times));
      time_series.notes.push_back(times.empty() ? "" : "n=" + std::to_string(times.size()));
      distance_series.values.push_back(distances.empty() ? nan : Mean(distances));
      distance_series.errors.push_back(Spread(distances));
      distance_series.notes.push_back(count == 0 ? "" : std::to_string(distances.size()) + "/" + std::to_string(count) + " ok");
      if (count > 0) {
        std::printf("%-16s %-12s %5d %8zu %10.2f +- %5.2f %12.2f +- %5.2f\n", world.c_str(), planners[p].c_str(), count, distances.size(),
                    Mean(times), Spread(times), distances.empty() ? 0.0 : Mean(distances), Spread(distances));
      }
    }
    time_chart.series.push_back(std::move(time_series));
    distance_chart.series.push_back(std::move(distance_series));
  }
  const int height_px = std::max(200, 2 * static_cast<int>(std::lround(0.3 * width_px)));
  render::WriteBarChartPng(time_chart, width_px, height_px, dir / "planner-time.png");
  std::printf("wrote %s\n", (dir / "planner-time.png").c_str());
  render::WriteBarChartPng(distance_chart, width_px, height_px, dir / "travel-distance.png");
  std::printf("wrote %s\n", (dir / "travel-distance.png").c_str());
  return 0;
}

int Plot(const PlotArguments& args) {
  const fs::path dir(args.run_dir);
  if (!fs::is_directory(dir)) throw InputError("run folder '" + dir.string() + "' does not exist");
  if (args.width_px < 64 || args.width_px > 16384) throw InputError("--width " + std::to_string(args.width_px) + ": must be from 64 to 16384");
  PrepareOutputDirectory(dir);  // the figures go beside the data: fail now, not after the work
  if (fs::exists(dir / "metrics.json")) return PlotRun(dir, args.width_px);
  std::vector<BenchRun> runs = FindBenchRuns(dir);
  if (runs.empty()) {
    throw InputError("'" + dir.string() + "' is neither a run folder (metrics.json) nor a bench folder (WORLD/PLANNER/seed-N/metrics.json)");
  }
  return PlotBench(dir, std::move(runs), args.width_px);
}

}  // namespace

Command AddPlotCommand(CLI::App& app) {
  auto args = std::make_shared<PlotArguments>();
  CLI::App* cmd = app.add_subcommand("plot", "PNG figures of a finished run folder (fpas run --out DIR) or of a bench folder");
  cmd->add_option("run_dir", args->run_dir, "Run folder (metrics.json, trajectory.csv) or bench folder (WORLD/PLANNER/seed-N/)")->required();
  cmd->add_option("--width", args->width_px, "Width of a run's map, of a bench folder's charts and graph comparison, in pixels")
      ->capture_default_str();
  return {cmd, [args]() { return Plot(*args); }};
}

}  // namespace fpas::app
