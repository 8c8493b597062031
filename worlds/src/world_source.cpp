#include "fpas/worlds/world_source.h"

#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"

namespace fpas::worlds {

WorldSpec LoadWorld(const WorldSource& source) {
  if (!(source.wall_height_m > 0.0)) throw InputError("--wall-height must be positive");
  if (!(source.map_cell_m > 0.0)) throw InputError("--map-cell must be positive");
  WorldFileOptions options;
  options.extrusion.wall_height_m = source.wall_height_m;
  options.map_cell_m = source.map_cell_m;
  options.scenario_file = source.scenario;
  if (source.scenario_index >= 0) options.scenarios.index = static_cast<std::size_t>(source.scenario_index);
  for (const std::string& d : source.mesh_dirs) options.sdf.mesh_dirs.emplace_back(d);
  return LoadWorld(source.world, source.world_seed, options);
}

}  // namespace fpas::worlds
