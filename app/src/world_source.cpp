#include "world_source.h"

#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {

void AddWorldFileOptions(CLI::App& cmd, WorldSource& source) {
  cmd.add_option("--wall-height", source.wall_height_m, "Wall height for ROS / MovingAI maps [m]")->capture_default_str();
  cmd.add_option("--map-cell", source.map_cell_m, "Cell size of a MovingAI map [m]")->capture_default_str();
  cmd.add_option("--mesh-dir", source.mesh_dirs, "Extra folder to search for SDF mesh URIs (repeatable)");
  cmd.add_option("--scen", source.scenario, "MovingAI scenario file (default: <map>.scen if present)");
}

worlds::WorldSpec LoadWorld(const WorldSource& source) {
  if (!(source.wall_height_m > 0.0)) throw InputError("--wall-height must be positive");
  if (!(source.map_cell_m > 0.0)) throw InputError("--map-cell must be positive");
  worlds::WorldFileOptions options;
  options.extrusion.wall_height_m = source.wall_height_m;
  options.movingai.extrusion = options.extrusion;
  options.movingai.cell_size_m = source.map_cell_m;
  options.movingai_scen = source.scenario;
  for (const std::string& d : source.mesh_dirs) options.sdf.mesh_dirs.emplace_back(d);
  return worlds::LoadWorld(source.world, source.world_seed, options);
}

}  // namespace fpas::app
