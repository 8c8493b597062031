// Fuzz target: a Gazebo SDF world through worlds::LoadSdfWorld (missing meshes become stand-in
// boxes, so mesh URIs need no files).

#include <cstdint>
#include <string>
#include <vector>

#include "fpas/common/error.h"
#include "fpas/worlds/importers.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fpas::fuzz::WriteScratch("world.sdf", fpas::fuzz::Bytes(data, size));
  try {
    std::vector<std::string> missing;
    fpas::worlds::LoadSdfWorld(path, {}, &missing);
  } catch (const fpas::InputError&) {
  }
  return 0;
}
