#pragma once
// Loaders that turn files into a WorldSpec: triangle meshes (assimp), Gazebo SDF worlds (tinyxml2),
// 2D occupancy maps (ROS map_server, MovingAI) extruded to walls, and the fpas YAML world file.
// Every loader throws InputError naming the file (and line / field where there is one).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

/// Reads every triangle of every mesh in the file, node transforms applied. COLLADA comes out
/// Z-up as Gazebo reads it (assimp's Y-up conversion undone, <unit> honoured); other formats as
/// stored. Vertices are not welded. Throws InputError for a missing or unreadable file and for a
/// file with no triangles.
std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::filesystem::path& path);

/// A mesh file as a whole world: the mesh at identity, flat terrain at the mesh's lowest z,
/// bounds = the mesh's x-y extent + 1 m, start at the free point nearest the origin (or the mesh's
/// centre when the origin is outside), inside the largest region the mesh encloses if it
/// encloses any (a tunnel or building mesh), no goals.
WorldSpec LoadMeshWorld(const std::filesystem::path& path);

struct SdfImportOptions {
  /// Folders searched for mesh URIs (model://a/b/c.dae and relative paths), after the world
  /// file's own folder. A URI resolves to <dir>/<path after model://>, then <dir>/<file name>.
  std::vector<std::filesystem::path> mesh_dirs;
  /// Size of the stand-in box for a mesh that cannot be found (before the SDF scale), e.g. the
  /// AEDE houses whose meshes are not published.
  Vec3 stand_in_size_m = Vec3(8.0, 6.0, 4.0);
};

/// A Gazebo SDF world (subset: models with link/collision geometry box, cylinder, sphere, mesh,
/// plane; model, link and collision poses; the saved <state> poses override the model poses;
/// <include> of model://NAME read from NAME/model.sdf in the search folders).
/// Missing meshes become stand-in boxes; `missing_meshes` (if given) receives their URIs.
WorldSpec LoadSdfWorld(const std::filesystem::path& path, const SdfImportOptions& options = {},
                       std::vector<std::string>* missing_meshes = nullptr);

/// An occupancy map's walls are from 1 cm to 100 m high (every source: --wall-height, a world
/// file's base_options.wall_height, a suite's wall_height).
inline constexpr double kMinWallHeight_m = 0.01;
inline constexpr double kMaxWallHeight_m = 100.0;

struct OccupancyExtrusionOptions {
  double wall_height_m = 2.0;  ///< height of the boxes occupied cells become
};

/// One start/goal pair of a map's scenario file: a MovingAI .scen row, an MRPB config.txt test.
struct Scenario {
  Pose2 start;
  Vec2 goal = Vec2::Zero();
  int line = 0;  ///< 1-based line of the file where the pair is complete (for messages)
};

/// What a map's scenario file gives the world.
struct ScenarioSelection {
  /// Default (no index): the start of the first scenario, then the goal of each of the first
  /// `max_goals` scenarios, reached in sequence.
  std::size_t max_goals = 4;
  /// Set: scenario `index` (0-based) alone, its start and its goal: a one-goal task. An index
  /// the file does not have throws InputError naming the file and its count of scenarios.
  std::optional<std::size_t> index;
};

/// Applies the selection to the world (start and goals); `file` names the scenario file in
/// messages. Throws InputError for an index out of range or for an empty file.
void ApplyScenarios(const std::vector<Scenario>& scenarios, const std::string& file, const ScenarioSelection& selection,
                    WorldSpec& world);

/// MRPB's config.txt: `<arg name="initial_pose_x" default="8.671"/>` lines, six per test
/// (initial_pose_x/y/a, goal_pose_x/y/a, metres and radians in the map frame), in file order.
/// Other lines (comments, blank) are skipped. Throws InputError naming file:line for a number that
/// does not parse, an unknown pose key, a key repeated before its test is complete, or a test
/// left incomplete at the end.
std::vector<Scenario> ReadMrpbConfig(const std::filesystem::path& path);

/// A MovingAI .scen file (`version 1`, then `bucket map width height start_x start_y goal_x
/// goal_y optimal_length` rows) in map cells; positions are cell indices (x right, y down),
/// start yaw 0. When width > 0, every row must be for a width x height map.
std::vector<Scenario> ReadMovingAiScenarios(const std::filesystem::path& path, int width = 0, int height = 0);

struct RosMapOptions {
  OccupancyExtrusionOptions extrusion;
  /// Multiplies the map's resolution and origin (and so every map coordinate, scenarios
  /// included): a map drawn for a small robot made wide enough for a car. Must be positive.
  double scale = 1.0;
  /// The MRPB-style config.txt of start/goal pairs; default: config.txt beside the map's YAML,
  /// if present (none: start at the free point nearest the map's centre, no goals).
  std::filesystem::path scenario_file;
  ScenarioSelection scenarios;
};

/// A ROS map_server map: the YAML (image, resolution, origin, negate, occupied_thresh,
/// free_thresh, mode) and its PGM/PNG image. Occupied cells become boxes; unknown cells are
/// treated as occupied (the vehicle must not drive into them).
WorldSpec LoadRosMap(const std::filesystem::path& yaml_path, const RosMapOptions& options = {});
WorldSpec LoadRosMap(const std::filesystem::path& yaml_path, const OccupancyExtrusionOptions& extrusion);

/// The scenario file LoadRosMap reads for a map (options.scenario_file, or config.txt beside it
/// when that exists); empty when there is none.
std::filesystem::path RosMapScenarioFile(const std::filesystem::path& yaml_path, const std::filesystem::path& scenario_file);

/// Occupancy maps (ROS images, MovingAI grids) may have at most this many cells (4096 x 4096;
/// the largest MovingAI benchmark maps have about 1.6 M), checked from the header before anything
/// is allocated.
inline constexpr std::size_t kMaxOccupancyMapCells = 16'777'216;
/// An occupancy map's cell (a ROS map's resolution times its scale, a MovingAI cell) must lie in
/// [kMinMapCell_m, kMaxMapCell_m]: 1 mm to 100 m.
inline constexpr double kMinMapCell_m = 1e-3;
inline constexpr double kMaxMapCell_m = 100.0;
/// A MovingAI header's height or width may be at most this.
inline constexpr int kMaxMovingAiSide = 1 << 16;

struct MovingAiOptions {
  double cell_size_m = 1.0;  ///< edge of one map cell
  OccupancyExtrusionOptions extrusion;
  ScenarioSelection scenarios;  ///< which .scen rows give the start and the goals
};

/// A MovingAI benchmark map (.map: type octile, height, width, map). '.', 'G', 'S' are free,
/// '@', 'O', 'T', 'W' blocked; any other character, a row of another width, fewer or more rows
/// than the header's height, or more than kMaxOccupancyMapCells cells are errors naming file:line. If `scen_path` names an existing .scen file
/// (default: the .map path + ".scen"), its rows give the start and goals (options.scenarios).
/// Map row 0 is the top (largest y) row; cell (x, y) of the file has its centre at
/// ((x + 0.5) * cell, (height - y - 0.5) * cell).
WorldSpec LoadMovingAiMap(const std::filesystem::path& map_path, const MovingAiOptions& options = {},
                          const std::filesystem::path& scen_path = {});

/// The fpas YAML world file (docs/worlds.md). Relative paths inside resolve against the file's
/// folder. `world_seed` seeds `terrain: {type: noise}` and `base:` procedural worlds.
WorldSpec LoadYamlWorld(const std::filesystem::path& path, std::uint64_t world_seed);

}  // namespace fpas::worlds
