#include "world_options.h"

#include <sstream>

#include "fpas/common/fields.h"
#include "fpas/worlds/importers.h"

namespace fpas::app {

CLI::Option* AddSeedOption(CLI::App& cmd, const std::string& flag, std::uint64_t& seed, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          flag, [&seed, flag](const std::string& text) { seed = ParseFieldValue<std::uint64_t>(FieldInfo{"seed", ""}, flag, "seed", text); },
          help)
      ->type_name("INTEGER")
      ->default_str(std::to_string(seed));
}

std::string RangeText(const FieldInfo& info) {
  std::ostringstream os;
  os << info.min << " to " << info.max;
  return os.str();
}

void AddWorldFileOptions(CLI::App& cmd, worlds::WorldSource& source) {
  AddRangedOption(cmd, "--wall-height", FieldInfo{"wall_height_m", "", worlds::kMinWallHeight_m, worlds::kMaxWallHeight_m}, source.wall_height_m,
                  "Wall height for ROS / MovingAI maps [m]");
  AddRangedOption(cmd, "--map-cell", FieldInfo{"map_cell_m", "", worlds::kMinMapCell_m, worlds::kMaxMapCell_m}, source.map_cell_m,
                  "Cell size of a MovingAI map [m]");
  cmd.add_option("--mesh-dir", source.mesh_dirs, "Extra folder to search for SDF mesh URIs (repeatable)");
  cmd.add_option("--scen", source.scenario,
                 "Scenario file of a map: MovingAI .scen (default: <map>.scen if present), MRPB config.txt for a ROS map "
                 "(default: config.txt beside its YAML if present)");
  cmd.add_option_function<std::string>(
         "--scenario-index",
         [&source](const std::string& text) {
           source.scenario_index = static_cast<std::int64_t>(
               ParseFieldValue<std::uint64_t>(FieldInfo{"scenario index", ""}, "--scenario-index", "scenario_index", text));
         },
         "Take scenario N (0-based) of the map's scenario file alone, its start and goal as a one-goal task "
         "(default: the first scenario's start, then the goals of the first 4)")
      ->type_name("INTEGER");
}

}  // namespace fpas::app
