#pragma once
// Small hand-made worlds for the simulation tests.

#include "fpas/worlds/registry.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::testing {

/// The flat world plus an axis-aligned box given by its x-y-z minimum and maximum corners.
inline void AddBox(worlds::WorldSpec& world, const Vec3& min_m, const Vec3& max_m, const std::string& name) {
  worlds::BoxObstacle box;
  box.T_world_box.translation() = 0.5 * (min_m + max_m);
  box.half_extents_m = 0.5 * (max_m - min_m);
  box.name = name;
  world.boxes.push_back(box);
}

inline void AddCylinder(worlds::WorldSpec& world, const Vec2& center_m, double radius_m, double height_m,
                        const std::string& name) {
  world.cylinders.push_back({Vec3(center_m.x(), center_m.y(), 0.5 * height_m), radius_m, height_m, name});
}

/// Flat ground with a 10 m wall across the straight line from the start (the origin) to the goal
/// at (20, 0): the omniscient optimum is ~22 m.
inline worlds::WorldSpec WallWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.name = "wall";
  AddBox(world, Vec3(10, -5, 0), Vec3(10.4, 5, 2.5), "wall");
  world.goals = {Vec2(20, 0)};
  return world;
}

}  // namespace fpas::testing

namespace fpas::testing {

/// Walls 2.5 m high, 0.3 m thick, closing x in [-3, 21], y in [-4, 12] on flat ground. A wall
/// at y = 2 splits it into a south corridor (the start) and a north hall (the goal), open only
/// at its west end (x < 0: 3 m, room for the car's U-turn at its 1.04 m turning radius). The corridor runs east toward the goal and bends north into a
/// pocket (x 16.3..21, y 2..5) that is closed: the frontier nearest the goal leads into it, and
/// only there is it seen to be a dead end. The way out is back west, through the gap.
inline worlds::WorldSpec MazeWithDeadEndWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.name = "maze-dead-end";
  const double h = 2.5;
  AddBox(world, Vec3(-3.3, -4.3, 0), Vec3(21.3, -4.0, h), "south wall");
  AddBox(world, Vec3(-3.3, 12.0, 0), Vec3(21.3, 12.3, h), "north wall");
  AddBox(world, Vec3(-3.3, -4.0, 0), Vec3(-3.0, 12.0, h), "west wall");
  AddBox(world, Vec3(21.0, -4.0, 0), Vec3(21.3, 12.0, h), "east wall");
  AddBox(world, Vec3(0.0, 2.0, 0), Vec3(16.3, 2.3, h), "corridor wall (open at its west end)");
  AddBox(world, Vec3(16.0, 2.3, 0), Vec3(16.3, 5.3, h), "pocket west wall");
  AddBox(world, Vec3(16.3, 5.0, 0), Vec3(21.0, 5.3, h), "pocket end (the dead end)");
  world.start.position_m = Vec2(3, -2);
  world.start.yaw_rad = 0.0;
  world.goals = {Vec2(18, 7.5)};
  return world;
}

/// A parking-hall stand-in: 0.6 m square pillars every 5 m under a ceiling slab at 2.4-2.7 m
/// (above the vehicle: not an obstacle), and a wall at x = 14 with a 1.8 m door into the room
/// where the goal is.
inline worlds::WorldSpec GarageLikeWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.name = "garage-like";
  AddBox(world, Vec3(-4, -8, 2.4), Vec3(24, 10, 2.7), "ceiling");
  for (double x = 2.5; x < 13.0; x += 5.0) {
    for (double y = -5.0; y <= 7.5; y += 5.0) {
      AddBox(world, Vec3(x - 0.3, y - 0.3, 0), Vec3(x + 0.3, y + 0.3, 2.4), "pillar");
    }
  }
  AddBox(world, Vec3(14.0, -8.0, 0), Vec3(14.3, 1.0, 2.4), "wall south of the door");
  AddBox(world, Vec3(14.0, 2.8, 0), Vec3(14.3, 10.0, 2.4), "wall north of the door");
  world.start.position_m = Vec2(0, 0);
  world.start.yaw_rad = 0.0;
  world.goals = {Vec2(20, 6), Vec2(1, 6)};
  return world;
}

/// Two dead ends and a loop (issue "FPAS reaches every reachable goal"): a walled 37 x 22 m area
/// with a solid island in the middle. The straight line from the start to the goal runs into a
/// 12 m pocket cut into the island (dead end 1); the south channel round the island is the
/// shorter way and is closed near its east end (dead end 2); the north channel is longer, open,
/// and splits round a pillar block (the loop). The goal lies east of the island.
inline worlds::WorldSpec TwoDeadEndsAndALoopWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.name = "two-dead-ends-and-a-loop";
  const double h = 2.5;
  AddBox(world, Vec3(-3.3, -7.3, 0), Vec3(34.3, -7.0, h), "south wall");
  AddBox(world, Vec3(-3.3, 13.0, 0), Vec3(34.3, 13.3, h), "north wall");
  AddBox(world, Vec3(-3.3, -7.0, 0), Vec3(-3.0, 13.0, h), "west wall");
  AddBox(world, Vec3(34.0, -7.0, 0), Vec3(34.3, 13.0, h), "east wall");
  AddBox(world, Vec3(6.0, -3.0, 0), Vec3(24.0, 0.6, h), "island, south of the pocket");
  AddBox(world, Vec3(6.0, 3.4, 0), Vec3(24.0, 7.0, h), "island, north of the pocket");
  AddBox(world, Vec3(18.0, 0.6, 0), Vec3(24.0, 3.4, h), "island, the pocket's end (dead end 1)");
  AddBox(world, Vec3(20.0, -7.0, 0), Vec3(20.3, -3.0, h), "south channel's end (dead end 2)");
  AddBox(world, Vec3(12.0, 9.0, 0), Vec3(16.0, 11.0, h), "pillar block in the north channel (the loop)");
  world.start.position_m = Vec2(0, 2);
  world.start.yaw_rad = 0.0;
  world.goals = {Vec2(29, 2)};
  return world;
}

}  // namespace fpas::testing
