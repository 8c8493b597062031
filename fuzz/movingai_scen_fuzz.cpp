// Fuzz target: a MovingAI .scen file through worlds::ReadMovingAiScenarios, without a map size
// and with the size of tests/worlds/data/tiny.map (7 x 5).

#include <cstdint>

#include "fpas/common/error.h"
#include "fpas/worlds/importers.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fpas::fuzz::WriteScratch("m.map.scen", fpas::fuzz::Bytes(data, size));
  try {
    fpas::worlds::ReadMovingAiScenarios(path);
  } catch (const fpas::InputError&) {
  }
  try {
    fpas::worlds::ReadMovingAiScenarios(path, 7, 5);
  } catch (const fpas::InputError&) {
  }
  return 0;
}
