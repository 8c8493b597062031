// Fuzz target: a ROS map_server map through worlds::LoadRosMap. The input is the YAML, then the
// line "%%FILE%%" and the image, written as both map.pgm and map.png (the YAML names either).
// No config.txt lies beside it (mrpb_config fuzzes that reader).

#include <cstdint>

#include "fpas/common/error.h"
#include "fpas/worlds/importers.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [yaml, image] = fpas::fuzz::Split(fpas::fuzz::Bytes(data, size), fpas::fuzz::kFileMarker);
  const auto yaml_path = fpas::fuzz::WriteScratch("map.yaml", yaml);
  fpas::fuzz::WriteScratch("map.pgm", image);
  fpas::fuzz::WriteScratch("map.png", image);
  try {
    fpas::worlds::LoadRosMap(yaml_path);
  } catch (const fpas::InputError&) {
  }
  return 0;
}
