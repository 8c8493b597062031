#include "world_options.h"

#include "fpas/common/fields.h"

namespace fpas::app {

CLI::Option* AddSeedOption(CLI::App& cmd, const std::string& flag, std::uint64_t& seed, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          flag, [&seed, flag](const std::string& text) { seed = ParseFieldValue<std::uint64_t>(FieldInfo{"seed", ""}, flag, "seed", text); },
          help)
      ->type_name("INTEGER")
      ->default_str(std::to_string(seed));
}

void AddWorldFileOptions(CLI::App& cmd, worlds::WorldSource& source) {
  cmd.add_option("--wall-height", source.wall_height_m, "Wall height for ROS / MovingAI maps [m]")->capture_default_str();
  cmd.add_option("--map-cell", source.map_cell_m, "Cell size of a MovingAI map [m]")->capture_default_str();
  cmd.add_option("--mesh-dir", source.mesh_dirs, "Extra folder to search for SDF mesh URIs (repeatable)");
  cmd.add_option("--scen", source.scenario, "MovingAI scenario file (default: <map>.scen if present)");
}

}  // namespace fpas::app
