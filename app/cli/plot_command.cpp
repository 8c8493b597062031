#include "plot_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <limits>
#include <type_traits>

#include "fpas/app/sweep/report.h"
#include "fpas/app/records/files.h"
#include "fpas/app/records/json_file.h"
#include "fpas/app/records/run_folder.h"
#include "fpas/common/error.h"
#include "fpas/common/input_file.h"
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
  std::string problem;
  std::optional<nlohmann::json> json = records::ParseJsonFile(file, &problem);  // the one JSON reader
  if (!json) throw InputError("'" + file.string() + "' " + problem);
  return *json;
}

/// The world a run drove in, with its goals (run.json; a folder from before run.json by the
/// world's name, with a note).
worlds::WorldSpec WorldOfRun(const fs::path& dir) {
  std::string note;
  worlds::WorldSpec world = records::LoadWorldOfRun(records::RunFolder(dir), &note);
  if (!note.empty()) std::fprintf(stderr, "fpas: note: %s\n", note.c_str());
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
  const records::RunFolder folder(dir);
  const records::MetricsRecord metrics = folder.ReadMetrics();
  const std::vector<TrajectorySample> trajectory = folder.ReadTrajectory();
  const worlds::WorldSpec world = WorldOfRun(dir);
  const worlds::OccupancyGrid2 obstacles = worlds::RasterizeObstacles(world, worlds::GroundTruthOptions{});

  const std::vector<Vec2> points = TrailOf(trajectory);
  std::vector<double> times;
  for (const TrajectorySample& s : trajectory) times.push_back(s.time_s);
  const std::string title = metrics.planner + " in " + world.name + " (seed " + std::to_string(metrics.seed) +
                            "): " + std::to_string(static_cast<int>(metrics.travel_distance_m)) + " m driven";

  render::TopDownPlot trajectory_plot(world.bounds.min_m, world.bounds.max_m, width_px);
  DrawWorld(trajectory_plot, world, obstacles);
  trajectory_plot.DrawTimedPolyline(points, times, 3.0);
  trajectory_plot.DrawTimeColorBar(times.empty() ? 0.0 : times.front(), times.empty() ? 0.0 : times.back(), "time (s)");
  trajectory_plot.DrawTitle(title);
  trajectory_plot.WritePng(dir / "trajectory.png");
  std::printf("wrote %s\n", (dir / "trajectory.png").c_str());

  if (fs::exists(folder.File(records::RunFiles::kGraph))) {
    render::TopDownPlot graph_plot(world.bounds.min_m, world.bounds.max_m, width_px);
    DrawWorld(graph_plot, world, obstacles);
    graph_plot.DrawPolyline(points, {0.6f, 0.6f, 0.6f, 1.0f}, 1.5);
    const std::size_t nodes = DrawGraph(graph_plot, folder.File(records::RunFiles::kGraph));
    graph_plot.DrawTitle("global graph: " + std::to_string(nodes) + " nodes");
    graph_plot.WritePng(dir / "graph.png");
    std::printf("wrote %s\n", (dir / "graph.png").c_str());
  }
  return 0;
}

// ---- A bench folder: DIR/<world>/<planner>/seed-<S>/ (read as `fpas report` reads it) ---------

/// A folder is a bench folder when it has some WORLD/PLANNER/seed-N/ below it.
bool HasEpisodeFolder(const fs::path& dir) {
  std::error_code error;
  for (const fs::directory_entry& world : fs::directory_iterator(dir, error)) {
    if (!world.is_directory(error)) continue;
    for (const fs::directory_entry& planner : fs::directory_iterator(world.path(), error)) {
      if (!planner.is_directory(error)) continue;
      for (const fs::directory_entry& seed : fs::directory_iterator(planner.path(), error)) {
        const std::string name = seed.path().filename().string();
        if (seed.is_directory(error) && name.size() > 5 && name.rfind("seed-", 0) == 0 &&
            name.find_first_not_of("0123456789", 5) == std::string::npos) {
          return true;
        }
      }
    }
  }
  return false;
}

fs::path EpisodeFolder(const fs::path& dir, const sweep::EpisodeEntry& e) {
  return dir / e.world / e.planner / ("seed-" + std::to_string(e.seed));
}

/// The paper's Fig. 7 for one world and seed: the global graph of fpas and of fpas-fixed side by
/// side over the ground-truth map, node counts in the titles.
void PlotGraphComparison(const fs::path& adaptive_dir, const fs::path& fixed_dir, int width_px, const fs::path& file) {
  const worlds::WorldSpec world = WorldOfRun(adaptive_dir);
  const worlds::OccupancyGrid2 obstacles = worlds::RasterizeObstacles(world, worlds::GroundTruthOptions{});
  const int panel_px = std::max(64, width_px / 2);
  std::vector<std::unique_ptr<render::TopDownPlot>> panels;
  for (const auto& [run_dir, label] : {std::pair{adaptive_dir, "adaptive sampling (fpas)"}, std::pair{fixed_dir, "fixed sampling (fpas-fixed)"}}) {
    auto plot = std::make_unique<render::TopDownPlot>(world.bounds.min_m, world.bounds.max_m, panel_px, false);
    DrawWorld(*plot, world, obstacles);
    const records::RunFolder run(run_dir);
    plot->DrawPolyline(TrailOf(run.ReadTrajectory()), {0.6f, 0.6f, 0.6f, 1.0f}, 1.5);
    const std::size_t nodes = DrawGraph(*plot, run.File(records::RunFiles::kGraph));
    plot->DrawTitle(std::string(label) + ": " + std::to_string(nodes) + " nodes");
    panels.push_back(std::move(plot));
  }
  render::TopDownPlot::WritePngSideBySide({panels[0].get(), panels[1].get()}, file);
  std::printf("wrote %s\n", file.c_str());
}

int PlotBench(const fs::path& dir, int width_px) {
  if (width_px < 200) throw InputError("--width " + std::to_string(width_px) + ": a bench folder's charts need at least 200 px");
  const sweep::BenchFolder folder = sweep::LoadBenchFolder(dir);
  for (const sweep::FolderProblem& p : folder.problems) {
    std::fprintf(stderr, "fpas: warning: %s: %s (left out)\n", (dir / p.path).c_str(), p.why.c_str());
  }

  // Fig. 7: every world and seed with both an fpas and an fpas-fixed run that wrote its graph.
  int comparisons = 0;
  for (const sweep::EpisodeEntry& a : folder.episodes) {
    if (a.planner != "fpas" || !a.metrics || !fs::exists(EpisodeFolder(dir, a) / records::RunFiles::kGraph)) continue;
    for (const sweep::EpisodeEntry& b : folder.episodes) {
      if (b.planner != "fpas-fixed" || b.world != a.world || b.seed != a.seed || !b.metrics ||
          !fs::exists(EpisodeFolder(dir, b) / records::RunFiles::kGraph)) {
        continue;
      }
      PlotGraphComparison(EpisodeFolder(dir, a), EpisodeFolder(dir, b), width_px,
                          dir / ("graphs-" + a.world + "-seed-" + std::to_string(a.seed) + ".png"));
      ++comparisons;
    }
  }
  if (comparisons == 0) std::printf("no world and seed has both an fpas and an fpas-fixed run with graph.json: no graph comparison\n");

  // The paper's tables (the report's whole-episode rows) as bar charts: one group per world, one
  // bar per planner, error bars = standard deviation over seeds, the paper's value as a mark.
  const sweep::Report report = sweep::BuildReport(folder);
  std::vector<std::string> worlds_in_order, planners;
  for (const sweep::PaperTableRow& row : report.paper_rows) {
    if (row.goal != 0) continue;
    if (std::find(worlds_in_order.begin(), worlds_in_order.end(), row.world) == worlds_in_order.end()) worlds_in_order.push_back(row.world);
    if (std::find(planners.begin(), planners.end(), row.planner) == planners.end()) planners.push_back(row.planner);
  }
  render::BarChart time_chart{"Planner time per step (successful runs: mean over goals; bars: sd over seeds)", "planner time per step (ms)",
                              worlds_in_order, {}};
  render::BarChart distance_chart{"Total travel distance (successful runs; bars: sd over seeds)", "travel distance (m)", worlds_in_order, {}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t p = 0; p < planners.size(); ++p) {
    render::BarSeries time_series{planners[p], render::SeriesColor(p), {}, {}, {}, {}};
    render::BarSeries distance_series = time_series;
    for (const std::string& world : worlds_in_order) {
      const auto row = std::find_if(report.paper_rows.begin(), report.paper_rows.end(), [&](const sweep::PaperTableRow& r) {
        return r.goal == 0 && r.world == world && r.planner == planners[p];
      });
      const auto outcome = std::find_if(report.outcome_rows.begin(), report.outcome_rows.end(),
                                        [&](const sweep::OutcomeRow& r) { return r.world == world && r.planner == planners[p]; });
      const bool have = row != report.paper_rows.end() && row->planner_time_ms.n > 0;
      const std::string note = outcome == report.outcome_rows.end()
                                   ? ""
                                   : std::to_string(outcome->successes) + "/" + std::to_string(outcome->episodes) + " ok";
      time_series.values.push_back(have ? row->planner_time_ms.mean : nan);
      time_series.errors.push_back(have ? row->planner_time_ms.sd : 0.0);
      time_series.references.push_back(row != report.paper_rows.end() ? row->paper_planner_time_ms.value_or(nan) : nan);
      time_series.notes.push_back(note);
      distance_series.values.push_back(have ? row->travel_distance_m.mean : nan);
      distance_series.errors.push_back(have ? row->travel_distance_m.sd : 0.0);
      distance_series.references.push_back(row != report.paper_rows.end() ? row->paper_travel_distance_m.value_or(nan) : nan);
      distance_series.notes.push_back(note);
    }
    time_chart.series.push_back(std::move(time_series));
    distance_chart.series.push_back(std::move(distance_series));
  }
  const int height_px = std::max(200, 2 * static_cast<int>(std::lround(0.3 * width_px)));
  render::WriteBarChartPng(time_chart, width_px, height_px, dir / "planner-time.png");
  std::printf("wrote %s\n", (dir / "planner-time.png").c_str());
  render::WriteBarChartPng(distance_chart, width_px, height_px, dir / "travel-distance.png");
  std::printf("wrote %s (the numbers: fpas report %s)\n", (dir / "travel-distance.png").c_str(), dir.c_str());
  return 0;
}

int Plot(const PlotArguments& args) {
  const fs::path dir(args.run_dir);
  if (!fs::is_directory(dir)) throw InputError("run folder '" + dir.string() + "' does not exist");
  if (args.width_px < 64 || args.width_px > 16384) throw InputError("--width " + std::to_string(args.width_px) + ": must be from 64 to 16384");
  PrepareOutputDirectory(dir);  // the figures go beside the data: fail now, not after the work
  if (fs::exists(dir / records::RunFiles::kMetrics)) return PlotRun(dir, args.width_px);
  if (!HasEpisodeFolder(dir)) {
    throw InputError("'" + dir.string() + "' is neither a run folder (metrics.json) nor a bench folder (WORLD/PLANNER/seed-N/)");
  }
  return PlotBench(dir, args.width_px);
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
