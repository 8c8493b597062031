// Fuzz target: an fpas YAML world file through worlds::LoadWorld (the path `fpas run --world
// FILE.yaml` takes: the world-file reader, or the ROS map reader when the keys say so, then the
// start / goal checks). The scratch folder also holds small files a world may name (cube.obj,
// ramp.pgm, tiny.map) so that meshes, heightmaps and `base:` are reached.

#include <cstdint>

#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"
#include "fuzz_support.h"

namespace {

void WriteNeighbours() {
  using fpas::fuzz::WriteScratch;
  WriteScratch("cube.obj",
               "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
               "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
               "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  WriteScratch("ramp.pgm", std::string_view("P5\n3 2\n255\n\x00\x80\xff\x00\x00\xff", 17));
  WriteScratch("tiny.map", "type octile\nheight 5\nwidth 7\nmap\n@@@@@@@\n@.....@\n@.@@@.@\n@...T.@\n@@@@@@@\n");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = (WriteNeighbours(), true);
  (void)ready;
  const auto path = fpas::fuzz::WriteScratch("world.yaml", fpas::fuzz::Bytes(data, size));
  try {
    fpas::worlds::LoadWorld(path.string(), 1);
  } catch (const fpas::InputError&) {
  }
  return 0;
}
