// 2D occupancy maps (ROS map_server, MovingAI) extruded into wall boxes.

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fpas/common/error.h"
#include "fpas/common/input_file.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/importers.h"
#include "grid_extrusion.h"
#include "image.h"
#include "yaml_util.h"

namespace fpas::worlds {

namespace {

std::string Hex(char c) {
  static const char* digits = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  return {digits[u >> 4], digits[u & 15]};
}

}  // namespace

std::vector<CellRect> CoverWithRectangles(const std::vector<std::uint8_t>& mask, int cols, int rows) {
  std::vector<std::uint8_t> used(mask.size(), 0);
  auto open = [&](int c, int r) {
    const std::size_t i = static_cast<std::size_t>(r) * cols + c;
    return mask[i] != 0 && used[i] == 0;
  };
  std::vector<CellRect> rects;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      if (!open(col, row)) continue;
      CellRect rect{col, row, col, row};
      while (rect.col1 + 1 < cols && open(rect.col1 + 1, row)) ++rect.col1;
      for (bool grow = true; grow && rect.row1 + 1 < rows;) {
        for (int c = rect.col0; c <= rect.col1 && grow; ++c) grow = open(c, rect.row1 + 1);
        if (grow) ++rect.row1;
      }
      for (int r = rect.row0; r <= rect.row1; ++r) {
        for (int c = rect.col0; c <= rect.col1; ++c) used[static_cast<std::size_t>(r) * cols + c] = 1;
      }
      rects.push_back(rect);
    }
  }
  return rects;
}

void AddExtrudedBoxes(const std::vector<std::uint8_t>& mask, int cols, int rows, const Vec2& origin_m,
                      double cell_size_m, double yaw_rad, double z_bottom_m, double height_m,
                      const std::string& name_prefix, WorldSpec& world) {
  const Eigen::Rotation2Dd R(yaw_rad);
  for (const CellRect& r : CoverWithRectangles(mask, cols, rows)) {
    BoxObstacle box;
    const Vec2 center_map = cell_size_m * Vec2(0.5 * (r.col0 + r.col1 + 1), 0.5 * (r.row0 + r.row1 + 1));
    const Vec2 center = origin_m + R * center_map;
    box.T_world_box = Eigen::Translation3d(center.x(), center.y(), z_bottom_m + 0.5 * height_m) *
                      Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ());
    box.half_extents_m = 0.5 * Vec3((r.col1 - r.col0 + 1) * cell_size_m, (r.row1 - r.row0 + 1) * cell_size_m, height_m);
    box.name = name_prefix + std::to_string(world.boxes.size());
    world.boxes.push_back(box);
  }
}

namespace {

/// A world from an occupancy mask (row 0 at min y) with flat ground; start = nearest free point
/// to the map's centre (the file formats carry none unless a scenario gives it).
WorldSpec ExtrudedWorld(const std::string& name, const std::string& description, const std::vector<std::uint8_t>& mask,
                        int cols, int rows, const Vec2& origin_m, double cell_size_m, double yaw_rad,
                        const OccupancyExtrusionOptions& options) {
  if (!(options.wall_height_m >= kMinWallHeight_m && options.wall_height_m <= kMaxWallHeight_m)) {
    throw InputError(name + ": the wall height (--wall-height, base_options.wall_height) must be from " + Number(kMinWallHeight_m) +
                     " to " + Number(kMaxWallHeight_m) + " m (value: " + Number(options.wall_height_m) + ")");
  }
  WorldSpec world;
  world.name = name;
  world.description = description;
  const Eigen::Rotation2Dd R(yaw_rad);
  Eigen::AlignedBox2d box;
  for (const Vec2& corner : {Vec2(0, 0), Vec2(cols, 0), Vec2(0, rows), Vec2(cols, rows)}) {
    box.extend(origin_m + R * (cell_size_m * corner));
  }
  world.bounds = {box.min(), box.max()};
  world.terrain = HeightGrid::Flat(world.bounds, std::max(cell_size_m, 5.0));
  AddExtrudedBoxes(mask, cols, rows, origin_m, cell_size_m, yaw_rad, 0.0, options.wall_height_m, "wall ", world);
  return world;
}

}  // namespace

std::filesystem::path RosMapScenarioFile(const std::filesystem::path& yaml_path, const std::filesystem::path& scenario_file) {
  if (!scenario_file.empty()) return scenario_file;
  const std::filesystem::path beside = yaml_path.parent_path() / "config.txt";
  std::error_code error;
  return std::filesystem::is_regular_file(beside, error) ? beside : std::filesystem::path();
}

WorldSpec LoadRosMap(const std::filesystem::path& yaml_path, const OccupancyExtrusionOptions& extrusion) {
  RosMapOptions options;
  options.extrusion = extrusion;
  return LoadRosMap(yaml_path, options);
}

WorldSpec LoadRosMap(const std::filesystem::path& yaml_path, const RosMapOptions& options) {
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    throw InputError("ROS map '" + yaml_path.string() + "': scale must be a positive number");
  }
  const YamlFile file(yaml_path);
  const YAML::Node& root = file.root();
  const std::string ctx = "ROS map";
  file.CheckKeys(root, {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"}, ctx);
  const std::filesystem::path image_path = file.PathField(root, "image", ctx);
  const double resolution_m = file.Require<double>(root, "resolution", ctx);
  const double cell_m = resolution_m * options.scale;
  if (!(cell_m >= kMinMapCell_m && cell_m <= kMaxMapCell_m)) {
    file.Fail(root["resolution"], "field 'resolution' (times the scale " + Number(options.scale) + ") must give a cell from " +
                                      Number(kMinMapCell_m) + " to " + Number(kMaxMapCell_m) + " m (value: " +
                                      YamlFile::Dump(root["resolution"]) + ")");
  }
  const std::vector<double> origin = file.Require<std::vector<double>>(root, "origin", ctx);
  if (origin.size() != 3) file.Fail(root["origin"], "field 'origin' must be [x, y, yaw]");
  for (const double v : origin) {
    if (!std::isfinite(v) || std::abs(v) > 1e6) {
      file.Fail(root["origin"], "field 'origin' must be finite, within 1e6 m (value: " + YamlFile::Dump(root["origin"]) + ")");
    }
  }
  const bool negate = file.Get<int>(root, "negate", 0, ctx) != 0;
  const double occupied_thresh = file.Get<double>(root, "occupied_thresh", 0.65, ctx);
  const double free_thresh = file.Get<double>(root, "free_thresh", 0.196, ctx);
  const std::string mode = file.Get<std::string>(root, "mode", "trinary", ctx);
  if (mode != "trinary" && mode != "scale" && mode != "raw") file.Fail(root["mode"], "field 'mode' must be trinary, scale or raw");
  // Only free vs not free matters (unknown blocks like occupied), but nonsense thresholds are
  // a sign of a broken file.
  if (!(free_thresh >= 0.0 && free_thresh <= occupied_thresh && occupied_thresh <= 1.0)) {
    file.Fail(root, "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1 (free_thresh: " + Number(free_thresh) +
                        ", occupied_thresh: " + Number(occupied_thresh) + ")");
  }

  const GrayImage image = LoadGrayImage(image_path, yaml_path.string() + ": image", kMaxOccupancyMapCells);
  if (std::max(image.width, image.height) * cell_m > kMaxWorldSide_m) {
    file.Fail(root["resolution"], "the map's " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                                      " pixels at resolution x scale = " + Number(cell_m) + " m are " +
                                      Number(std::max(image.width, image.height) * cell_m) + " m a side, more than the limit of " +
                                      Number(kMaxWorldSide_m) + " m");
  }
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(image.width) * image.height, 0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double v = image.At(x, y);
      // map_server: occupancy probability from the pixel; unknown (between thresholds) blocks.
      const double p = mode == "raw" ? v / 100.0 : (negate ? v / 255.0 : (255.0 - v) / 255.0);
      const bool free = mode == "raw" ? v < free_thresh * 100.0 : p < free_thresh;
      const int row = image.height - 1 - y;  // image row 0 is the top of the map
      mask[static_cast<std::size_t>(row) * image.width + x] = free ? 0 : 1;
    }
  }
  // Scaling resolution and origin scales every map coordinate about the map frame's origin.
  const double s = options.scale;
  WorldSpec world = ExtrudedWorld(yaml_path.stem().string(), "ROS map " + yaml_path.filename().string(), mask,
                                  image.width, image.height, s * Vec2(origin[0], origin[1]), s * resolution_m, origin[2],
                                  options.extrusion);
  world.start.position_m = NearestFreePoint(world, 0.5 * (world.bounds.min_m + world.bounds.max_m));
  const std::filesystem::path scenario_file = RosMapScenarioFile(yaml_path, options.scenario_file);
  if (scenario_file.empty()) {
    if (options.scenarios.index) {
      throw InputError("ROS map '" + yaml_path.string() + "': scenario index " + std::to_string(*options.scenarios.index) +
                       " given, but the map has no scenario file (no config.txt beside it)");
    }
    return world;
  }
  std::vector<Scenario> scenarios = ReadMrpbConfig(scenario_file);
  for (Scenario& sc : scenarios) {
    sc.start.position_m *= s;
    sc.goal *= s;
  }
  ApplyScenarios(scenarios, scenario_file.string(), options.scenarios, world);
  return world;
}

WorldSpec LoadMovingAiMap(const std::filesystem::path& map_path, const MovingAiOptions& options,
                          const std::filesystem::path& scen_path) {
  if (!(options.cell_size_m >= kMinMapCell_m && options.cell_size_m <= kMaxMapCell_m)) {
    throw InputError("MovingAI map '" + map_path.string() + "': the cell size must be from " + Number(kMinMapCell_m) + " to " +
                     Number(kMaxMapCell_m) + " m (value: " + Number(options.cell_size_m) + ")");
  }
  CheckInputFile(map_path, "MovingAI map");
  std::ifstream in(map_path);
  if (!in) throw InputError("MovingAI map '" + map_path.string() + "' does not exist or cannot be read");
  int width = -1, height = -1, line_no = 0;
  std::string line, type;
  auto fail = [&](const std::string& what) -> void {
    throw InputError(map_path.string() + ":" + std::to_string(line_no) + ": " + what);
  };
  // Header: "type octile", "height H", "width W", "map", in any order before "map".
  auto header_count = [&](std::istringstream& ls, const char* key) {
    std::string text, rest;
    ls >> text;
    std::size_t used = 0;
    long long value = -1;
    try {
      value = std::stoll(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (text.empty() || used != text.size() || (ls >> rest) || value <= 0 || value > kMaxMovingAiSide) {
      fail(std::string("'") + key + "' must be a whole number of cells from 1 to " + std::to_string(kMaxMovingAiSide) +
           " (value: '" + text + "')");
    }
    return static_cast<int>(value);
  };
  bool map_line = false;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key)) continue;
    if (key == "map") {
      map_line = true;
      break;
    }
    if (key == "type") ls >> type;
    else if (key == "height") height = header_count(ls, "height");
    else if (key == "width") width = header_count(ls, "width");
    else fail("unknown header line '" + line + "' (expected type, height, width, map)");
  }
  if (width <= 0 || height <= 0 || !map_line) fail("header needs 'height' and 'width' before a 'map' line");
  // The limit is checked before anything is allocated: a 100 KB file whose header claims
  // 100000 x 100000 cells is refused at once instead of taking gigabytes.
  if (static_cast<long long>(width) * height > static_cast<long long>(kMaxOccupancyMapCells)) {
    fail("a map of " + std::to_string(width) + " x " + std::to_string(height) + " cells is more than the limit of " +
         std::to_string(kMaxOccupancyMapCells) + " cells");
  }
  const double side_m = std::max(width, height) * options.cell_size_m;
  if (side_m > kMaxWorldSide_m) {
    fail("a map of " + std::to_string(width) + " x " + std::to_string(height) + " cells of " + Number(options.cell_size_m) +
         " m (--map-cell, base_options.cell_size) is " + Number(side_m) + " m a side, more than the limit of " +
         Number(kMaxWorldSide_m) + " m");
  }
  // Every cell is a byte of the file: a header claiming more cells than the file holds is refused
  // before the grid is allocated.
  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(map_path, size_error);
  if (!size_error && static_cast<std::uintmax_t>(width) * static_cast<std::uintmax_t>(height) > file_bytes) {
    fail("header claims " + std::to_string(width) + " x " + std::to_string(height) + " cells, more than the file's " +
         std::to_string(file_bytes) + " bytes hold");
  }
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(width) * height, 0);
  for (int y = 0; y < height; ++y) {
    ++line_no;
    if (!std::getline(in, line)) {
      fail("the header says " + std::to_string(height) + " map rows, the file has " + std::to_string(y));
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<int>(line.size()) != width) {
      fail("map row has " + std::to_string(line.size()) + " cells, the header's width is " + std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      const char c = line[static_cast<std::size_t>(x)];
      const bool passable = c == '.' || c == 'G' || c == 'S';
      const bool blocked = c == '@' || c == 'O' || c == 'T' || c == 'W';
      if (!passable && !blocked) {
        const std::string shown = std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : "\\x" + Hex(c);
        fail("unknown cell character '" + shown + "' in column " + std::to_string(x + 1) +
             " (MovingAI maps use . G S for free, @ O T W for blocked)");
      }
      mask[static_cast<std::size_t>(height - 1 - y) * width + x] = passable ? 0 : 1;
    }
  }
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") != std::string::npos) {
      fail("a row beyond the header's height of " + std::to_string(height) + " rows");
    }
  }
  const double s = options.cell_size_m;
  WorldSpec world = ExtrudedWorld(map_path.stem().string(), "MovingAI map " + map_path.filename().string(), mask, width,
                                  height, Vec2::Zero(), s, 0.0, options.extrusion);
  auto cell_center = [&](double x, double y) { return Vec2((x + 0.5) * s, (height - y - 0.5) * s); };
  world.start.position_m = NearestFreePoint(world, 0.5 * (world.bounds.min_m + world.bounds.max_m));

  const std::filesystem::path scen = scen_path.empty() ? std::filesystem::path(map_path.string() + ".scen") : scen_path;
  std::error_code error;
  if (!std::filesystem::is_regular_file(scen, error)) {
    if (!scen_path.empty()) CheckInputFile(scen, "MovingAI scenario");  // names what it is instead
    if (options.scenarios.index) {
      throw InputError("MovingAI map '" + map_path.string() + "': scenario index " +
                       std::to_string(*options.scenarios.index) + " given, but there is no scenario file '" +
                       scen.string() + "'");
    }
    return world;
  }
  std::vector<Scenario> scenarios = ReadMovingAiScenarios(scen, width, height);
  for (Scenario& sc : scenarios) {
    sc.start.position_m = cell_center(sc.start.position_m.x(), sc.start.position_m.y());
    sc.goal = cell_center(sc.goal.x(), sc.goal.y());
  }
  ApplyScenarios(scenarios, scen.string(), options.scenarios, world);
  return world;
}

}  // namespace fpas::worlds
