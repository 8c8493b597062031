#pragma once
// Worlds by name: the built-in worlds, each generated from a seed.

#include <cstdint>
#include <string>
#include <vector>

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

/// A built-in name or the path of a world file.
WorldSpec LoadWorld(const std::string& name_or_path, std::uint64_t world_seed);

/// The empty flat world: 200 x 200 m centred on the origin, start at the origin facing +x.
WorldSpec MakeFlatWorld();

}  // namespace fpas::worlds
