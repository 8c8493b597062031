#include "plot_command.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "fpas/app/io.h"
#include "fpas/common/error.h"
#include "fpas/render/top_down_plot.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {

namespace {

struct PlotArguments {
  std::string run_dir;
  int width_px = 1200;
};

nlohmann::json ReadJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read '" + file.string() + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + file.string() + "' is not valid JSON: " + e.what());
  }
}

/// The world's ground-truth obstacles, start and goals under everything else.
void DrawWorld(render::TopDownPlot& plot, const worlds::WorldSpec& world, const worlds::OccupancyGrid2& obstacles) {
  plot.DrawOccupancy(obstacles.occupied, obstacles.cols, obstacles.rows, obstacles.origin_m, obstacles.cell_size_m);
  plot.DrawDisc(world.start.position_m, 7.0, {0.1f, 0.75f, 0.2f, 1.0f}, "start");
  for (std::size_t g = 0; g < world.goals.size(); ++g) {
    plot.DrawDisc(world.goals[g], 7.0, {0.9f, 0.1f, 0.1f, 1.0f}, "goal " + std::to_string(g + 1));
  }
}

int Plot(const PlotArguments& args) {
  const std::filesystem::path dir(args.run_dir);
  if (!std::filesystem::is_directory(dir)) throw InputError("run folder '" + dir.string() + "' does not exist");
  const nlohmann::json metrics = ReadJson(dir / "metrics.json");
  if (!metrics.contains("world_source") || !metrics.contains("world_seed")) {
    throw InputError("'" + (dir / "metrics.json").string() + "' lacks world_source / world_seed (written by an older fpas?)");
  }
  const std::vector<TrajectorySample> trajectory = ReadTrajectoryCsv(dir / "trajectory.csv");
  worlds::WorldSpec world = worlds::LoadWorldUnchecked(metrics["world_source"].get<std::string>(), metrics["world_seed"].get<std::uint64_t>());
  if (metrics.contains("goals")) {
    world.goals.clear();
    for (const auto& g : metrics["goals"]) world.goals.emplace_back(g["goal"][0].get<double>(), g["goal"][1].get<double>());
  }
  const worlds::OccupancyGrid2 obstacles = worlds::RasterizeObstacles(world, worlds::GroundTruthOptions{});

  std::vector<Vec2> points;
  std::vector<double> times;
  for (const TrajectorySample& s : trajectory) {
    points.push_back(s.position_m.head<2>());
    times.push_back(s.time_s);
  }
  const std::string title = metrics.value("planner", std::string("?")) + " in " + world.name + " (seed " +
                            std::to_string(metrics.value("seed", 0)) + "): " +
                            std::to_string(static_cast<int>(metrics.value("travel_distance_m", 0.0))) + " m driven";

  render::TopDownPlot trajectory_plot(world.bounds.min_m, world.bounds.max_m, args.width_px);
  DrawWorld(trajectory_plot, world, obstacles);
  trajectory_plot.DrawTimedPolyline(points, times, 3.0);
  trajectory_plot.DrawTimeColorBar(times.empty() ? 0.0 : times.front(), times.empty() ? 0.0 : times.back(), "time (s)");
  trajectory_plot.DrawTitle(title);
  trajectory_plot.WritePng(dir / "trajectory.png");
  std::printf("wrote %s\n", (dir / "trajectory.png").c_str());

  if (std::filesystem::exists(dir / "graph.json")) {
    const nlohmann::json graph = ReadJson(dir / "graph.json");
    std::vector<Vec2> nodes;
    for (const auto& n : graph["nodes"]) nodes.emplace_back(n[0].get<double>(), n[1].get<double>());
    std::vector<std::pair<Vec2, Vec2>> edges;
    for (const auto& e : graph["edges"]) {
      const std::size_t a = e[0].get<std::size_t>(), b = e[1].get<std::size_t>();
      if (a < nodes.size() && b < nodes.size()) edges.emplace_back(nodes[a], nodes[b]);
    }
    render::TopDownPlot graph_plot(world.bounds.min_m, world.bounds.max_m, args.width_px);
    DrawWorld(graph_plot, world, obstacles);
    graph_plot.DrawPolyline(points, {0.6f, 0.6f, 0.6f, 1.0f}, 1.5);
    graph_plot.DrawSegments(edges, {0.1f, 0.7f, 0.3f, 0.8f}, 1.2);
    for (const Vec2& n : nodes) graph_plot.DrawDisc(n, 2.0, {0.05f, 0.45f, 0.15f, 1.0f});
    graph_plot.DrawTitle("global graph: " + std::to_string(nodes.size()) + " nodes, " + std::to_string(edges.size()) + " edges");
    graph_plot.WritePng(dir / "graph.png");
    std::printf("wrote %s\n", (dir / "graph.png").c_str());
  }
  return 0;
}

}  // namespace

Command AddPlotCommand(CLI::App& app) {
  auto args = std::make_shared<PlotArguments>();
  CLI::App* cmd = app.add_subcommand("plot", "PNG figures of a finished run folder (fpas run --out DIR)");
  cmd->add_option("run_dir", args->run_dir, "Folder with metrics.json and trajectory.csv")->required();
  cmd->add_option("--width", args->width_px, "Width of the map in pixels")->capture_default_str();
  return {cmd, [args]() { return Plot(*args); }};
}

}  // namespace fpas::app
