#pragma once
// How a run names its world: a built-in name or a file, its seed, and the importer options (map
// wall height and cell, SDF mesh folders, MovingAI scenario). Plain data, so a run's episode log
// can store it and `fpas render` can load the same world again.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fpas/worlds/importers.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

struct WorldSource {
  std::string world;                ///< built-in name or world file
  std::uint64_t world_seed = 1;     ///< seed of a procedural world
  double wall_height_m = OccupancyExtrusionOptions{}.wall_height_m;  ///< ROS / MovingAI wall height
  double map_cell_m = MovingAiOptions{}.cell_size_m;                 ///< MovingAI cell size
  std::vector<std::string> mesh_dirs;  ///< extra folders for SDF mesh URIs
  std::string scenario;             ///< scenario file: MovingAI .scen (default <map>.scen), MRPB config.txt
  /// Scenario (0-based) of the map's scenario file taken alone as a one-goal task; -1: the
  /// default (the first scenario's start, the goals of the first few in sequence).
  std::int64_t scenario_index = -1;

  /// A source naming this world with every other field at its default.
  static WorldSource Named(std::string world_name) {
    WorldSource source;
    source.world = std::move(world_name);
    return source;
  }
};

/// LoadWorld with the source's options; throws InputError for bad input.
WorldSpec LoadWorld(const WorldSource& source);

}  // namespace fpas::worlds
