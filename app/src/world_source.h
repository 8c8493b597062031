#pragma once
// How a command names and reads a world: a built-in name or a file, its seed, and the importer
// options (map wall height and cell, SDF mesh folders, MovingAI scenario). Every command that
// takes a world (world show / export, drive) uses these, so all accept every world alike.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "fpas/worlds/importers.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::app {

struct WorldSource {
  std::string world;                ///< built-in name or world file
  std::uint64_t world_seed = 1;     ///< seed of a procedural world
  double wall_height_m = worlds::OccupancyExtrusionOptions{}.wall_height_m;  ///< ROS / MovingAI wall height
  double map_cell_m = worlds::MovingAiOptions{}.cell_size_m;                 ///< MovingAI cell size
  std::vector<std::string> mesh_dirs;  ///< extra folders for SDF mesh URIs
  std::string scenario;             ///< MovingAI .scen (default <map>.scen)
};

/// Adds --wall-height, --map-cell, --mesh-dir and --scen. The world itself and --world-seed stay
/// with the command (its positional / option may already exist).
void AddWorldFileOptions(CLI::App& cmd, WorldSource& source);

/// worlds::LoadWorld with the source's options; throws InputError for bad input.
worlds::WorldSpec LoadWorld(const WorldSource& source);

}  // namespace fpas::app
