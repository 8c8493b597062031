#include "fpas/worlds/registry.h"

namespace fpas::worlds {

WorldSpec MakeFlatWorld() {
  WorldSpec world;
  world.name = "flat";
  world.description = "empty flat ground, 200 x 200 m, start at the origin facing +x";
  world.bounds = {Vec2(-100.0, -100.0), Vec2(100.0, 100.0)};
  // Flat ground needs no resolution; 5 m cells keep the triangle count (and ray cost) small.
  world.terrain = HeightGrid::Flat(world.bounds, 5.0);
  world.start = Pose2{Vec2::Zero(), 0.0};
  return world;
}

}  // namespace fpas::worlds
