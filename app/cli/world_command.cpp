// fpas world list | show | export

#include "world_command.h"

#include <cairo.h>

#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "fpas/common/error.h"
#include "fpas/common/output_file.h"
#include "fpas/common/stopwatch.h"
#include "fpas/render/png_file.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"
#include "world_options.h"

namespace fpas::app {

namespace {

struct WorldArgs {
  worlds::WorldSource source;
  double vehicle_radius_m = worlds::kDefaultVehicleRadius_m;
  double grid_cell_m = worlds::GroundTruthOptions{}.cell_size_m;
  std::string png;
  int png_size_px = 1600;
};

/// The options `show` and `export` share: which world, and how to judge it.
void AddWorldOptions(CLI::App& cmd, WorldArgs& args) {
  cmd.add_option("world", args.source.world, "Built-in world name or world file (.yaml .world .sdf .dae .obj .ply .stl .map)")->required();
  AddSeedOption(cmd, "--world-seed", args.source.world_seed, "Seed of a procedural world");
  // Ranges: a radius beyond a few metres inflates every obstacle over the map (1e6 m took minutes),
  // and the grid cell is bounded by the ground truth's 1e8-cell limit and by meaning.
  AddRangedOption(cmd, "--vehicle-radius", FieldInfo{"vehicle_radius_m", "", 0.0, 5.0}, args.vehicle_radius_m,
                  "Obstacle inflation for the optimal paths [m]");
  AddRangedOption(cmd, "--grid-cell", FieldInfo{"grid_cell_m", "", 0.01, 10.0}, args.grid_cell_m, "Ground-truth grid cell [m]");
  AddWorldFileOptions(cmd, args.source);
}

worlds::GroundTruthOptions Truth(const WorldArgs& args) {
  worlds::GroundTruthOptions options;
  options.inflation_radius_m = args.vehicle_radius_m;
  options.cell_size_m = args.grid_cell_m;
  return options;
}

std::string Point(const Vec2& p) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

/// Warns about unreachable goals on stderr; returns the exit code (2 if any).
int ReportUnreachable(const worlds::GroundTruth& truth) {
  for (const worlds::GoalLeg& leg : truth.legs) {
    if (!leg.problem.empty()) std::cerr << "fpas: warning: " << leg.problem << "\n";
  }
  return truth.all_reachable ? 0 : 2;
}

int Show(const WorldArgs& args) {
  const worlds::GroundTruthOptions options = Truth(args);
  Stopwatch load_clock;
  const worlds::WorldSpec world = worlds::LoadWorld(args.source);
  const double load_s = load_clock.ElapsedSeconds();
  std::set<const worlds::TriangleMesh*> distinct;
  std::size_t triangles = 0;
  for (const auto& m : world.meshes) {
    distinct.insert(m.mesh.get());
    triangles += m.mesh->triangles.size();
  }
  const auto [hmin, hmax] = std::minmax_element(world.terrain.heights_m.begin(), world.terrain.heights_m.end());
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "world: " << world.name << " (seed " << args.source.world_seed << ") - " << world.description << "\n"
            << "  size: " << world.bounds.Size().x() << " x " << world.bounds.Size().y() << " m, bounds "
            << Point(world.bounds.min_m) << " .. " << Point(world.bounds.max_m) << "\n"
            << "  terrain: " << world.terrain.cols << " x " << world.terrain.rows << " samples, "
            << world.terrain.cell_size_m << " m cells, height " << *hmin << " .. " << *hmax << " m\n"
            << "  obstacles: " << world.boxes.size() << " boxes, " << world.cylinders.size() << " cylinders, "
            << world.meshes.size() << " mesh instances of " << distinct.size() << " meshes (" << triangles
            << " triangles placed)\n"
            << "  start: " << Point(world.start.position_m) << ", yaw " << RadToDeg(world.start.yaw_rad) << " deg\n"
            << "  goals: " << world.goals.size() << "\n";
  for (std::size_t k = 0; k < world.goals.size(); ++k) std::cout << "    " << k + 1 << ": " << Point(world.goals[k]) << "\n";
  Stopwatch truth_clock;
  const worlds::GroundTruth truth = worlds::ComputeGroundTruth(world, options);
  std::cout << "  omniscient optimum (any-angle on a " << options.cell_size_m << " m grid, band "
            << options.clearance_m << " .. " << options.band_top_m << " m, vehicle radius " << options.inflation_radius_m
            << " m):\n";
  for (const worlds::GoalLeg& leg : truth.legs) {
    std::cout << "    leg " << leg.goal_index << " " << (leg.goal_index == 1 ? "start" : "goal " + std::to_string(leg.goal_index - 1))
              << " -> goal " << leg.goal_index << ": ";
    if (leg.optimum.reachable) {
      std::cout << leg.optimum.length_m << " m (straight line " << (leg.to - leg.from).norm() << " m)\n";
    } else {
      std::cout << "unreachable\n";
    }
  }
  std::cout << "    total: " << truth.total_length_m << " m" << (truth.all_reachable ? "" : " (reachable legs only)") << "\n"
            << "  timing: load " << load_s << " s, ground truth " << truth_clock.ElapsedSeconds() << " s\n";
  return ReportUnreachable(truth);
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)>;

/// The ground-truth grid, drawn in the world frame. Free space the vehicle cannot reach from the
/// start (e.g. inside tunnel rock) is tinted, so the picture reads like a map: dark = obstacle,
/// grey = inflation, tan = unreachable.
void DrawGrid(cairo_t* c, const worlds::GroundTruth& truth, const Vec2& start_m) {
  const worlds::OccupancyGrid2& raw = truth.obstacles;
  const worlds::OccupancyGrid2& inflated = truth.inflated;
  const std::vector<std::uint8_t> reachable = worlds::ReachableCells(inflated, start_m);
  // One pixel per grid cell, scaled up with nearest filtering: crisp cells, no seams.
  SurfacePtr cells(cairo_image_surface_create(CAIRO_FORMAT_RGB24, raw.cols, raw.rows), cairo_surface_destroy);
  cairo_surface_flush(cells.get());
  unsigned char* data = cairo_image_surface_get_data(cells.get());
  const int stride = cairo_image_surface_get_stride(cells.get());
  for (int row = 0; row < raw.rows; ++row) {
    auto* line = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(raw.rows - 1 - row) * stride);
    for (int col = 0; col < raw.cols; ++col) {
      const std::size_t i = raw.Index(col, row);
      line[col] = reachable[i] ? 0xffffffu : raw.occupied[i] ? 0x262626u : inflated.occupied[i] ? 0xb3b3b3u : 0xede0c7u;
    }
  }
  cairo_surface_mark_dirty(cells.get());
  cairo_save(c);
  cairo_translate(c, raw.origin_m.x(), raw.origin_m.y() + raw.rows * raw.cell_size_m);
  cairo_scale(c, raw.cell_size_m, -raw.cell_size_m);
  cairo_set_source_surface(c, cells.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(c), CAIRO_FILTER_NEAREST);
  cairo_paint(c);
  cairo_restore(c);
}

/// The optimal path of each reachable leg, in the world frame.
void DrawOptimalPaths(cairo_t* c, const worlds::GroundTruth& truth, double scale) {
  const double line_m = 2.0 / scale;
  cairo_set_line_width(c, std::max(line_m, 0.05));
  cairo_set_source_rgb(c, 0.1, 0.4, 0.9);
  for (const worlds::GoalLeg& leg : truth.legs) {
    if (!leg.optimum.reachable) continue;
    cairo_move_to(c, leg.optimum.path.front().x(), leg.optimum.path.front().y());
    for (const Vec2& p : leg.optimum.path) cairo_line_to(c, p.x(), p.y());
    cairo_stroke(c);
  }
}

/// The start (a green dot with a heading tick) and the numbered goals, in the world frame; the
/// markers keep a readable size in pixels whatever the world's size.
void DrawStartAndGoals(cairo_t* c, const worlds::WorldSpec& world, double scale) {
  const double marker_m = std::max(6.0 / scale, 0.3);
  cairo_set_source_rgb(c, 0.1, 0.7, 0.2);
  cairo_arc(c, world.start.position_m.x(), world.start.position_m.y(), marker_m, 0, 2 * kPi);
  cairo_fill(c);
  const Vec2 tip = world.start.position_m + 2.5 * marker_m * HeadingVector(world.start.yaw_rad);
  cairo_move_to(c, world.start.position_m.x(), world.start.position_m.y());
  cairo_line_to(c, tip.x(), tip.y());
  cairo_stroke(c);
  for (std::size_t k = 0; k < world.goals.size(); ++k) {
    const Vec2& g = world.goals[k];
    cairo_set_source_rgb(c, 0.85, 0.1, 0.1);
    cairo_arc(c, g.x(), g.y(), marker_m, 0, 2 * kPi);
    cairo_fill(c);
    // Goal numbers, drawn in a y-down frame so the text is upright.
    cairo_save(c);
    cairo_translate(c, g.x() + marker_m, g.y() + marker_m);
    cairo_scale(c, 1.0 / scale, -1.0 / scale);
    cairo_set_font_size(c, 18);
    cairo_move_to(c, 0, 0);
    cairo_show_text(c, std::to_string(k + 1).c_str());
    cairo_restore(c);
  }
}

/// The caption, top left, in pixels (identity transform).
void DrawCaption(cairo_t* c, const WorldArgs& args, const worlds::WorldSpec& world, const worlds::GroundTruth& truth) {
  std::ostringstream caption;
  caption << world.name << " (seed " << args.source.world_seed << "), " << std::fixed << std::setprecision(0) << world.bounds.Size().x()
          << " x " << world.bounds.Size().y() << " m, optimum " << std::setprecision(1) << truth.total_length_m << " m";
  cairo_set_font_size(c, 14);
  cairo_text_extents_t text;
  cairo_text_extents(c, caption.str().c_str(), &text);
  cairo_set_source_rgba(c, 1, 1, 1, 0.8);
  cairo_rectangle(c, 4, 4, text.x_advance + 8, 20);
  cairo_fill(c);
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_move_to(c, 8, 19);
  cairo_show_text(c, caption.str().c_str());
}

/// A scale bar, bottom left, in pixels (identity transform; the caption's font size).
void DrawScaleBar(cairo_t* c, double scale, int width, int height) {
  // The largest 1-2-5 length that fits a fifth of the picture.
  double bar_m = 1.0;
  for (double step : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
    if (step * scale <= 0.2 * width) bar_m = step;
  }
  const double bar_px = bar_m * scale;
  cairo_set_source_rgba(c, 1, 1, 1, 0.8);
  cairo_rectangle(c, 4, height - 26, bar_px + 60, 22);
  cairo_fill(c);
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_set_line_width(c, 3);
  cairo_move_to(c, 8, height - 10);
  cairo_line_to(c, 8 + bar_px, height - 10);
  cairo_stroke(c);
  cairo_move_to(c, 14 + bar_px, height - 8);
  cairo_show_text(c, (std::to_string(static_cast<int>(bar_m)) + " m").c_str());
}

int Export(const WorldArgs& args) {
  if (args.png.empty()) throw InputError("world export: --png FILE is required");
  if (args.png_size_px < 16 || args.png_size_px > 16384) throw InputError("--size must be within 16 .. 16384 pixels");
  CheckOutputFile(std::filesystem::absolute(args.png), "--png");  // before the work, not after
  const worlds::GroundTruthOptions options = Truth(args);
  const worlds::WorldSpec world = worlds::LoadWorld(args.source);
  const worlds::GroundTruth truth = worlds::ComputeGroundTruth(world, options);

  const double scale = args.png_size_px / std::max(world.bounds.Size().x(), world.bounds.Size().y());
  const int width = std::max(1, static_cast<int>(std::ceil(world.bounds.Size().x() * scale)));
  const int height = std::max(1, static_cast<int>(std::ceil(world.bounds.Size().y() * scale)));
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_t* c = cr.get();
  // World frame: x right, y up.
  cairo_translate(c, 0, height);
  cairo_scale(c, scale, -scale);
  cairo_translate(c, -world.bounds.min_m.x(), -world.bounds.min_m.y());
  cairo_set_source_rgb(c, 1, 1, 1);
  cairo_paint(c);
  DrawGrid(c, truth, world.start.position_m);
  DrawOptimalPaths(c, truth, scale);
  DrawStartAndGoals(c, world, scale);
  // Caption and a scale bar, in pixels (identity transform).
  cairo_identity_matrix(c);
  DrawCaption(c, args, world, truth);
  DrawScaleBar(c, scale, width, height);
  render::WriteSurfacePng(surface.get(), args.png);
  std::cout << "wrote " << args.png << " (" << width << " x " << height << " px, " << world.goals.size() << " goals, optimum "
            << std::fixed << std::setprecision(2) << truth.total_length_m << " m)\n";
  return ReportUnreachable(truth);
}

}  // namespace

Command AddWorldCommand(CLI::App& app) {
  CLI::App* world = app.add_subcommand("world", "Built-in worlds, world summaries and ground-truth pictures");
  world->require_subcommand(1);
  CLI::App* list = world->add_subcommand("list", "List the built-in worlds");
  auto show_args = std::make_shared<WorldArgs>();
  CLI::App* show = world->add_subcommand("show", "Size, obstacles, start, goals and the optimal length of each goal leg");
  AddWorldOptions(*show, *show_args);
  auto export_args = std::make_shared<WorldArgs>();
  CLI::App* exp = world->add_subcommand("export", "Top-down ground-truth picture with start, goals and optimal paths");
  AddWorldOptions(*exp, *export_args);
  exp->add_option("--png", export_args->png, "Output PNG file")->required();
  exp->add_option("--size", export_args->png_size_px, "Longer side of the picture [px]")->capture_default_str();

  return Command{world, [=]() {
                   if (list->parsed()) {
                     for (const worlds::BuiltinWorldInfo& info : worlds::BuiltinWorlds()) {
                       std::cout << std::left << std::setw(14) << info.name << info.description << "\n";
                     }
                     return 0;
                   }
                   if (show->parsed()) return Show(*show_args);
                   return Export(*export_args);
                 }};
}

}  // namespace fpas::app
