// Fuzz target: an MRPB config.txt of start/goal tests through worlds::ReadMrpbConfig.

#include <cstdint>

#include "fpas/common/error.h"
#include "fpas/worlds/importers.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fpas::fuzz::WriteScratch("config.txt", fpas::fuzz::Bytes(data, size));
  try {
    fpas::worlds::ReadMrpbConfig(path);
  } catch (const fpas::InputError&) {
  }
  return 0;
}
