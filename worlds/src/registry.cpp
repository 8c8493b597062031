#include "fpas/worlds/registry.h"

#include <functional>

#include "fpas/common/error.h"

namespace fpas::worlds {

namespace {

struct BuiltinWorld {
  BuiltinWorldInfo info;
  std::function<WorldSpec(std::uint64_t)> make;
};

const std::vector<BuiltinWorld>& Registry() {
  static const std::vector<BuiltinWorld> registry = {
      {{"flat", "empty flat ground, 200 x 200 m, start at the origin facing +x"},
       [](std::uint64_t) { return MakeFlatWorld(); }},
  };
  return registry;
}

}  // namespace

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
      ValidateWorldSpec(world);
      return world;
    }
    valid += (valid.empty() ? "" : ", ") + w.info.name;
  }
  throw InputError("unknown world '" + name + "'; built-in worlds: " + valid);
}

WorldSpec LoadWorld(const std::string& name_or_path, std::uint64_t world_seed) {
  // World files arrive with the worlds issue; until then only built-in names are accepted.
  return MakeBuiltinWorld(name_or_path, world_seed);
}

}  // namespace fpas::worlds
