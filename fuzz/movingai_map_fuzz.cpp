// Fuzz target: a MovingAI map and its scenario file through worlds::LoadMovingAiMap. The input is
// the .map, optionally followed by the line "%%FILE%%" and the .scen.

#include <cstdint>

#include "fpas/common/error.h"
#include "fpas/worlds/importers.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [map, scen] = fpas::fuzz::Split(fpas::fuzz::Bytes(data, size), fpas::fuzz::kFileMarker);
  const auto map_path = fpas::fuzz::WriteScratch("m.map", map);
  const auto scen_path = fpas::fuzz::WriteScratch("m.map.scen", scen);
  try {
    fpas::worlds::LoadMovingAiMap(map_path, {}, scen_path);
  } catch (const fpas::InputError&) {
  }
  return 0;
}
