#include "fpas/worlds/registry.h"

#include <algorithm>
#include <functional>

#include <yaml-cpp/yaml.h>

#include "fpas/common/error.h"
#include "fpas/common/input_file.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/procedural.h"

namespace fpas::worlds {

namespace {

struct BuiltinWorld {
  BuiltinWorldInfo info;
  std::function<WorldSpec(std::uint64_t)> make;
};

const std::vector<BuiltinWorld>& Registry() {
  static const std::vector<BuiltinWorld> registry = {
      {{"forest", "150 x 150 m seeded forest: ~340 trees with canopies, walls, 3 buildings, gentle hills; 3 goals"},
       [](std::uint64_t seed) { return MakeForestWorld(seed); }},
      {{"forest-small", "40 x 40 m seeded forest for quick runs (the README's main job); 3 goals"},
       [](std::uint64_t seed) {
         WorldSpec w = MakeForestWorld(seed, SmallForestOptions());
         w.name = "forest-small";
         return w;
       }},
      {{"forest-large", "300 x 300 m seeded forest at the forest's density (~1360 trees, 96 walls, 12 buildings); 3 goals"},
       [](std::uint64_t seed) {
         WorldSpec w = MakeForestWorld(seed, LargeForestOptions());
         w.name = "forest-large";
         return w;
       }},
      {{"tunnel", "~200 x 270 m seeded maze of 3-6 m wide, 2.8 m high corridors with loops and dead ends; 4 goals"},
       [](std::uint64_t seed) { return MakeTunnelWorld(seed); }},
      {{"garage", "120 x 80 m seeded garage: pillared hall, ramp to a deck, rooms, a narrow-passage shortcut; 2 goals"},
       [](std::uint64_t seed) { return MakeGarageWorld(seed); }},
      {{"flat", "empty flat ground, 200 x 200 m, start at the origin facing +x"},
       [](std::uint64_t) { return MakeFlatWorld(); }},
  };
  return registry;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Runs a check of a loaded world; for a world file its message starts with the file's path (the
/// checks know the world only by its name, the file's stem).
template <class Check>
void InFile(const std::string& name_or_path, Check check) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(name_or_path, error)) return check();
  try {
    check();
  } catch (const InputError& e) {
    throw InputError(name_or_path + ": " + e.what());
  }
}

}  // namespace

bool IsRosMapYaml(const std::filesystem::path& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path.string());
    // map_server's required keys; any one of them marks the file as a map (world files have
    // none), so a map that lacks another is told so by the map reader, not as an unknown key.
    return root.IsMap() && (root["image"] || root["resolution"] || root["origin"]);
  } catch (const YAML::Exception&) {
    return false;  // the world-file loader reports the syntax error with its line
  }
}

RosMapOptions RosMapOptionsOf(const WorldFileOptions& options) {
  RosMapOptions ros;
  ros.extrusion = options.extrusion;
  ros.scale = options.ros_map_scale;
  ros.scenario_file = options.scenario_file;
  ros.scenarios = options.scenarios;
  return ros;
}

MovingAiOptions MovingAiOptionsOf(const WorldFileOptions& options) {
  MovingAiOptions movingai;
  movingai.cell_size_m = options.map_cell_m;
  movingai.extrusion = options.extrusion;
  movingai.scenarios = options.scenarios;
  return movingai;
}

ScenarioFileInfo FindScenarios(const std::string& name_or_path, const WorldFileOptions& options) {
  const std::filesystem::path path(name_or_path);
  const std::string ext = Lower(path.extension().string());
  std::error_code error;
  ScenarioFileInfo info;
  if (!std::filesystem::is_regular_file(path, error)) return info;
  if (ext == ".map") {
    const std::filesystem::path scen =
        options.scenario_file.empty() ? std::filesystem::path(name_or_path + ".scen") : options.scenario_file;
    if (!std::filesystem::is_regular_file(scen, error)) return info;
    info.file = scen;
    info.count = ReadMovingAiScenarios(scen).size();
  } else if ((ext == ".yaml" || ext == ".yml") && IsRosMapYaml(path)) {
    info.file = RosMapScenarioFile(path, options.scenario_file);
    if (!info.file.empty()) info.count = ReadMrpbConfig(info.file).size();
  }
  return info;
}

std::vector<BuiltinWorldInfo> BuiltinWorlds() {
  std::vector<BuiltinWorldInfo> infos;
  for (const BuiltinWorld& w : Registry()) infos.push_back(w.info);
  return infos;
}

WorldSpec MakeBuiltinWorld(const std::string& name, std::uint64_t world_seed) {
  std::string valid;
  for (const BuiltinWorld& w : Registry()) {
    if (w.info.name == name) {
      WorldSpec world = w.make(world_seed);
      if (world.description.empty()) world.description = w.info.description;
      ValidateWorldSpec(world);
      return world;
    }
    valid += (valid.empty() ? "" : ", ") + w.info.name;
  }
  throw InputError("unknown world '" + name + "'; built-in worlds: " + valid +
                   " (or give a file: .yaml, .world, .sdf, .dae, .obj, .ply, .stl, .map)");
}

WorldSpec LoadWorldUnchecked(const std::string& name_or_path, std::uint64_t world_seed, const WorldFileOptions& options) {
  const std::filesystem::path path(name_or_path);
  const std::string ext = Lower(path.extension().string());
  WorldSpec world;
  // No extension and no such file: a built-in name (even if a folder of that name exists, as
  // AEDE's models/forest does).
  std::error_code error;
  const bool builtin_name = ext.empty() && !std::filesystem::is_regular_file(path, error);
  if (!builtin_name) CheckInputFile(path, "world file");  // names a loop, a device, a folder
  if (builtin_name) {
    world = MakeBuiltinWorld(name_or_path, world_seed);
  } else if (ext == ".yaml" || ext == ".yml") {
    world = IsRosMapYaml(path) ? LoadRosMap(path, RosMapOptionsOf(options)) : LoadYamlWorld(path, world_seed);
  } else if (ext == ".world" || ext == ".sdf") {
    world = LoadSdfWorld(path, options.sdf);
  } else if (ext == ".dae" || ext == ".obj" || ext == ".ply" || ext == ".stl") {
    world = LoadMeshWorld(path);
  } else if (ext == ".map") {
    world = LoadMovingAiMap(path, MovingAiOptionsOf(options), options.scenario_file);
  } else {
    throw InputError("world file '" + name_or_path + "': unknown extension '" + ext +
                     "' (expected .yaml, .yml, .world, .sdf, .dae, .obj, .ply, .stl or .map)");
  }
  InFile(name_or_path, [&] { ValidateWorldSpec(world); });
  return world;
}

WorldSpec LoadWorld(const std::string& name_or_path, std::uint64_t world_seed, const WorldFileOptions& options) {
  WorldSpec world = LoadWorldUnchecked(name_or_path, world_seed, options);
  InFile(name_or_path, [&] { CheckStartAndGoalsFree(world); });
  return world;
}

}  // namespace fpas::worlds
