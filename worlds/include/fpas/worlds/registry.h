#pragma once
// Worlds by name: the built-in worlds, each generated from a seed.

#include <cstdint>
#include <string>
#include <vector>

#include "fpas/worlds/importers.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

struct BuiltinWorldInfo {
  std::string name;
  std::string description;  ///< one line
};

/// The built-in worlds, in a stable order.
std::vector<BuiltinWorldInfo> BuiltinWorlds();

/// Builds a world by built-in name. Throws InputError listing the valid names for an unknown one.
WorldSpec MakeBuiltinWorld(const std::string& name, std::uint64_t world_seed);

/// Options for the file importers LoadWorld routes to (ignored by the others).
struct WorldFileOptions {
  SdfImportOptions sdf;                  ///< .world / .sdf
  OccupancyExtrusionOptions extrusion;   ///< ROS map and MovingAI walls
  double map_cell_m = MovingAiOptions{}.cell_size_m;  ///< MovingAI cell size
  double ros_map_scale = RosMapOptions{}.scale;       ///< ROS map: multiplies resolution and origin
  /// The map's scenario file: a .scen for a .map (default: <map>.scen if present), an MRPB
  /// config.txt for a ROS map (default: config.txt beside its YAML if present).
  std::filesystem::path scenario_file;
  ScenarioSelection scenarios;           ///< which scenarios give the start and goals
};

/// The importer options of each map importer, from the file options.
RosMapOptions RosMapOptionsOf(const WorldFileOptions& options);
MovingAiOptions MovingAiOptionsOf(const WorldFileOptions& options);

/// A world file's scenario file and how many scenarios it holds (ROS maps: MRPB config.txt;
/// MovingAI maps: .scen), without loading the map. `file` is empty for a world with none (a
/// built-in, an fpas world file, SDF, a mesh, a map without a scenario file). Throws InputError
/// for a scenario file that does not parse.
struct ScenarioFileInfo {
  std::filesystem::path file;
  std::size_t count = 0;
};
ScenarioFileInfo FindScenarios(const std::string& name_or_path, const WorldFileOptions& options = {});

/// Whether a .yaml / .yml file is a ROS map_server map (top-level image, resolution, origin).
bool IsRosMapYaml(const std::filesystem::path& path);

/// A built-in name or the path of a world file, by extension: .yaml/.yml (fpas world file, or a
/// ROS map_server map when its keys are image/resolution/origin), .world/.sdf (Gazebo),
/// .dae/.obj/.ply/.stl (a mesh as a world), .map (MovingAI). The result is validated: the start
/// and every goal lie inside the bounds and outside obstacles (InputError naming which).
WorldSpec LoadWorld(const std::string& name_or_path, std::uint64_t world_seed, const WorldFileOptions& options = {});

/// Like LoadWorld but without the start / goal checks (a world file's `base:` may lack goals).
WorldSpec LoadWorldUnchecked(const std::string& name_or_path, std::uint64_t world_seed, const WorldFileOptions& options = {});

/// The empty flat world: 200 x 200 m centred on the origin, start at the origin facing +x.
WorldSpec MakeFlatWorld();

}  // namespace fpas::worlds
