// Fuzz target: a bench suite file through app::sweep::LoadSuite (`fpas bench --suite FILE`). The
// scratch folder holds a small MovingAI map with a .scen and a ROS map with an MRPB config.txt
// (tiny.map, room/map.yaml) for entries to name, so options and scenario indices are checked.

#include <cstdint>
#include <string>
#include <vector>

#include "fpas/app/sweep/suite.h"
#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"
#include "fuzz_support.h"

namespace {

std::vector<std::string> Setup() {
  using fpas::fuzz::WriteScratch;
  WriteScratch("tiny.map", "type octile\nheight 5\nwidth 7\nmap\n@@@@@@@\n@.....@\n@.@@@.@\n@...T.@\n@@@@@@@\n");
  WriteScratch("tiny.map.scen", "version 1\n0\ttiny.map\t7\t5\t1\t1\t5\t1\t4\n0\ttiny.map\t7\t5\t5\t1\t1\t3\t6.8\n");
  std::filesystem::create_directories(fpas::fuzz::ScratchDir() / "room");
  WriteScratch("room/map.pgm", std::string_view("P5\n3 2\n255\n\xfe\xfe\xfe\xfe\x00\xfe", 17));
  WriteScratch("room/map.yaml", "image: map.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  WriteScratch("room/config.txt",
               "<arg name=\"initial_pose_x\" default=\"0.25\"/>\n<arg name=\"initial_pose_y\" default=\"0.25\"/>\n"
               "<arg name=\"initial_pose_a\" default=\"0\"/>\n<arg name=\"goal_pose_x\" default=\"1.25\"/>\n"
               "<arg name=\"goal_pose_y\" default=\"0.75\"/>\n<arg name=\"goal_pose_a\" default=\"0\"/>\n");
  std::vector<std::string> builtin;
  for (const auto& info : fpas::worlds::BuiltinWorlds()) builtin.push_back(info.name);
  return builtin;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> builtin = Setup();
  const auto path = fpas::fuzz::WriteScratch("suite.yaml", fpas::fuzz::Bytes(data, size));
  try {
    fpas::app::sweep::LoadSuite(path, builtin);
  } catch (const fpas::InputError&) {
  }
  return 0;
}
