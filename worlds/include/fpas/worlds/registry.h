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
  OccupancyExtrusionOptions extrusion;   ///< ROS map YAML
  MovingAiOptions movingai;              ///< .map
  std::filesystem::path movingai_scen;   ///< .scen for a .map (default: <map>.scen if present)
};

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
