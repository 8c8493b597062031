// The garage family: pillared open hall, a ramp to a deck, rooms off a corridor, and a room whose
// shortest approach is a narrow passage (the case the paper's Garage tests), seeded.

#include <algorithm>
#include <cmath>

#include "fpas/worlds/procedural.h"
#include "procedural_common.h"

namespace fpas::worlds {

namespace {

constexpr double kWallHeight_m = 3.6;  // walls reach the ceiling
constexpr double kWallThickness_m = 0.3;

/// An axis-aligned wall from a to b (a.x == b.x or a.y == b.y) with gaps given as
/// [begin, end] distances from a.
void AddWall(WorldSpec& world, const Vec2& a, const Vec2& b, std::vector<std::pair<double, double>> gaps,
             const std::string& name, double z_bottom_m = 0.0, double height_m = kWallHeight_m,
             double thickness_m = kWallThickness_m) {
  const double length = (b - a).norm();
  const Vec2 dir = (b - a) / length;
  const double yaw = std::atan2(dir.y(), dir.x());
  std::sort(gaps.begin(), gaps.end());
  double s = 0.0;
  gaps.emplace_back(length, length);
  for (const auto& [g0, g1] : gaps) {
    if (g0 > s + 1e-6) {
      AddStandingBox(world, a + 0.5 * (s + g0) * dir, z_bottom_m, Vec3(g0 - s, thickness_m, height_m), yaw,
                     name + " " + std::to_string(world.boxes.size()));
    }
    s = std::max(s, g1);
  }
}

/// Room boundaries along y: cuts from y0 to y1, rooms 12-18 m deep (the last takes the rest).
std::vector<double> RoomCuts(Rng& rng, double y0, double y1) {
  std::vector<double> cuts = {y0};
  while (y1 - cuts.back() > 26.0) cuts.push_back(cuts.back() + rng.Uniform(12.0, 18.0));
  cuts.push_back(y1);
  return cuts;
}

}  // namespace

WorldSpec MakeGarageWorld(std::uint64_t seed, const GarageOptions& options) {
  Rng rng(seed);
  WorldSpec world;
  world.bounds = {Vec2(-40, -40), Vec2(80, 40)};
  const double ceiling_z = kWallHeight_m;

  // Terrain: flat floor, a deck 1.5 m up in the north-west corner and a 6 m wide ramp to it
  // (1.5 m over 8 m: 10.6 deg). 1 m cells keep the ground mesh near 20k triangles.
  world.terrain = HeightGrid::Flat(world.bounds, 1.0);
  const double deck_h = 1.5, deck_x1 = -22.0, deck_y0 = 30.0, ramp_x0 = -32.0, ramp_x1 = -26.0, ramp_y0 = 22.0;
  for (int row = 0; row < world.terrain.rows; ++row) {
    for (int col = 0; col < world.terrain.cols; ++col) {
      const double x = world.terrain.origin_m.x() + col, y = world.terrain.origin_m.y() + row;
      double h = 0.0;
      if (x <= deck_x1 && y >= deck_y0) h = deck_h;
      else if (x >= ramp_x0 && x <= ramp_x1 && y >= ramp_y0 && y < deck_y0) h = deck_h * (y - ramp_y0) / (deck_y0 - ramp_y0);
      world.terrain.heights_m[static_cast<std::size_t>(row) * world.terrain.cols + col] = static_cast<float>(h);
    }
  }
  // Solid parapets over every drop of the deck and ramp edges (the 1 m terrain cells there are cliffs).
  const double parapet = deck_h + 1.1;
  AddStandingBox(world, Vec2(-36.5, 29.5), 0.0, Vec3(7.0, 1.0, parapet), 0.0, "deck parapet west");
  AddStandingBox(world, Vec2(-23.5, 29.5), 0.0, Vec3(5.0, 1.0, parapet), 0.0, "deck parapet south");
  AddStandingBox(world, Vec2(-21.5, 35.0), 0.0, Vec3(1.0, 10.0, parapet), 0.0, "deck parapet east");
  AddStandingBox(world, Vec2(ramp_x0 - 0.5, 25.5), 0.0, Vec3(1.0, 8.0, parapet), 0.0, "ramp wall west");
  AddStandingBox(world, Vec2(ramp_x1 + 0.5, 25.5), 0.0, Vec3(1.0, 8.0, parapet), 0.0, "ramp wall east");

  // Shell: outer walls and one ceiling slab.
  const Vec2 mn = world.bounds.min_m, mx = world.bounds.max_m, t = Vec2::Constant(0.5 * kWallThickness_m);
  AddWall(world, Vec2(mn.x(), mn.y() + t.y()), Vec2(mx.x(), mn.y() + t.y()), {}, "outer wall");
  AddWall(world, Vec2(mn.x(), mx.y() - t.y()), Vec2(mx.x(), mx.y() - t.y()), {}, "outer wall");
  AddWall(world, Vec2(mn.x() + t.x(), mn.y()), Vec2(mn.x() + t.x(), mx.y()), {}, "outer wall");
  AddWall(world, Vec2(mx.x() - t.x(), mn.y()), Vec2(mx.x() - t.x(), mx.y()), {}, "outer wall");
  AddStandingBox(world, 0.5 * (mn + mx), ceiling_z, Vec3(mx.x() - mn.x(), mx.y() - mn.y(), 0.3), 0.0, "ceiling");

  // East block: rooms west and east of a corridor x in [44, 48]; a south aisle y < -32 links
  // the corridor to the hall through a wide opening.
  const double block_x = 20.0, corridor_x0 = 44.0, corridor_x1 = 48.0, aisle_y = -32.0;
  const std::vector<double> west_cuts = RoomCuts(rng, aisle_y, mx.y());
  const std::vector<double> east_cuts = RoomCuts(rng, aisle_y, mx.y());
  // The target room: the west room nearest a seeded height, away from the ends.
  const double target_y = rng.Uniform(-6.0, 12.0);
  std::size_t target = 0;
  for (std::size_t k = 0; k + 1 < west_cuts.size(); ++k) {
    const double c = 0.5 * (west_cuts[k] + west_cuts[k + 1]);
    if (std::abs(c - target_y) < std::abs(0.5 * (west_cuts[target] + west_cuts[target + 1]) - target_y)) target = k;
  }
  const double passage_y = 0.5 * (west_cuts[target] + west_cuts[target + 1]) + rng.Uniform(-2.0, 2.0);
  const double w = options.narrow_passage_m;
  AddWall(world, Vec2(block_x, mn.y()), Vec2(block_x, mx.y()),
          {{1.5, 7.5}, {passage_y - 0.5 * w - mn.y(), passage_y + 0.5 * w - mn.y()}}, "hall wall");

  DiscSet keep_clear;
  keep_clear.Add(Vec2(block_x - 4.0, passage_y), 4.0);
  keep_clear.Add(Vec2(block_x - 2.0, -35.5), 5.0);
  keep_clear.Add(Vec2(block_x + 4.0, -35.5), 5.0);
  keep_clear.Add(Vec2(-29.0, 19.0), 5.0);
  auto rooms = [&](const std::vector<double>& cuts, double x0, double x1, double door_x, const std::string& side) {
    std::vector<std::pair<double, double>> doors;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double y0 = cuts[k], y1 = cuts[k + 1];
      AddWall(world, Vec2(x0, y0), Vec2(x1, y0), {}, side + " room wall");
      const double d0 = rng.Uniform(y0 + 1.5, y1 - 1.5 - options.door_width_m);
      doors.emplace_back(d0 - aisle_y, d0 + options.door_width_m - aisle_y);
      keep_clear.Add(Vec2(door_x, d0 + 0.5 * options.door_width_m), 3.5);
    }
    AddWall(world, Vec2(door_x, aisle_y), Vec2(door_x, mx.y()), doors, side + " corridor wall");
  };
  rooms(west_cuts, block_x, corridor_x0, corridor_x0, "west");
  rooms(east_cuts, corridor_x1, mx.x(), corridor_x1, "east");

  // Start in the hall, goal 1 in the target room, goal 2 on the deck.
  world.start = Pose2{Vec2(-30.0 + rng.Uniform(-3, 3), -20.0 + rng.Uniform(-3, 3)), 0.0};
  world.goals = {Vec2(block_x + rng.Uniform(7.0, 14.0), passage_y + rng.Uniform(-2.0, 2.0)),
                 Vec2(-34.0 + rng.Uniform(-2, 2), 36.0 + rng.Uniform(-1.5, 1.5))};
  keep_clear.Add(world.start.position_m, 4.0);
  for (const Vec2& g : world.goals) keep_clear.Add(g, 3.5);

  // Square pillars on a grid over the hall, a few missing; none on the deck or ramp.
  for (double x = mn.x() + 4.0; x < block_x - 2.0; x += options.pillar_spacing_m) {
    for (double y = mn.y() + 4.0; y < mx.y() - 2.0; y += options.pillar_spacing_m) {
      const Vec2 p(x + rng.Uniform(-0.3, 0.3), y + rng.Uniform(-0.3, 0.3));
      const bool on_deck = p.x() < deck_x1 + 2.0 && p.y() > ramp_y0 - 2.0;
      if (on_deck || rng.Bernoulli(0.1) || keep_clear.Overlaps(p, 0.5)) continue;
      AddStandingBox(world, p, 0.0, Vec3(0.6, 0.6, ceiling_z), 0.0, "pillar " + std::to_string(world.boxes.size()));
      keep_clear.Add(p, 1.0);
    }
  }
  // Parked cars in the hall and the east rooms (rows of 4.5 x 1.8 m boxes, aligned to the grid).
  for (int c = 0, attempts = 0; c < options.car_count && attempts < 100 * options.car_count; ++attempts) {
    const bool hall = rng.Bernoulli(0.6);
    const Vec2 p = hall ? Vec2(rng.Uniform(mn.x() + 4, block_x - 4), rng.Uniform(mn.y() + 4, ramp_y0 - 4))
                        : Vec2(rng.Uniform(corridor_x1 + 4, mx.x() - 4), rng.Uniform(aisle_y + 4, mx.y() - 4));
    if (keep_clear.Overlaps(p, 2.6)) continue;
    keep_clear.Add(p, 2.4);
    const double yaw = rng.Bernoulli(0.5) ? 0.0 : kPi / 2;
    AddStandingBox(world, p, 0.0, Vec3(4.5, 1.8, 1.5), yaw, "car " + std::to_string(c++));
  }
  world.name = "garage";
  return world;
}

}  // namespace fpas::worlds
