// The forest family: AEDE's Forest (150 x 150 m, ~340 trees, walls, houses), seeded.

#include <algorithm>
#include <cmath>

#include "fpas/worlds/procedural.h"
#include "procedural_common.h"

namespace fpas::worlds {

ForestOptions SmallForestOptions() {
  ForestOptions o;
  o.size_m = 40.0;
  o.tree_count = 45;
  o.wall_count = 3;
  o.building_count = 1;
  return o;
}

ForestOptions LargeForestOptions() {
  ForestOptions o;
  o.size_m = 300.0;
  o.tree_count = 4 * 340;
  o.wall_count = 4 * 24;
  o.building_count = 4 * 3;
  return o;
}

WorldSpec MakeForestWorld(std::uint64_t seed, const ForestOptions& options) {
  WorldSpec world;
  const double half = 0.5 * options.size_m;
  world.bounds = {Vec2(-half, -half), Vec2(half, half)};
  Rng rng(seed);
  world.terrain = MakeNoiseTerrain(world.bounds, options.terrain, seed ^ 0x7e11a1full);

  // Start in the south-west, goals around the forest: every leg crosses most of it.
  auto jitter = [&](double x, double y) -> Vec2 {
    return Vec2(x + rng.Uniform(-0.05, 0.05), y + rng.Uniform(-0.05, 0.05)) * options.size_m;
  };
  world.start = Pose2{jitter(-0.4, -0.4), kPi / 4};
  world.goals = {jitter(0.37, -0.3), jitter(0.3, 0.37), jitter(-0.37, 0.3)};
  DiscSet taken;
  taken.Add(world.start.position_m, 4.0);
  for (const Vec2& g : world.goals) taken.Add(g, 4.0);

  const double margin = 2.0;
  auto random_point = [&](double keep_in_m) -> Vec2 {
    const double h = half - margin - keep_in_m;
    return Vec2(rng.Uniform(-h, h), rng.Uniform(-h, h));
  };
  // Lowest terrain under a footprint: obstacles reach down to it so no gap opens on a slope.
  auto ground_below = [&](const Vec2& c, double radius) {
    double z = world.terrain.HeightAt(c);
    for (int k = 0; k < 8; ++k) z = std::min(z, world.terrain.HeightAt(c + radius * HeadingVector(k * kPi / 4)));
    return z - 0.1;
  };

  for (int b = 0, attempts = 0; b < options.building_count && attempts < 1000; ++attempts) {
    const Vec3 size(rng.Uniform(8, 14), rng.Uniform(6, 10), rng.Uniform(4, 6));
    const double yaw = rng.Uniform(-kPi, kPi);
    const Vec2 c = random_point(8.0);
    const double r = 0.5 * std::hypot(size.x(), size.y());
    if (taken.Overlaps(c, r + 3.0)) continue;
    taken.Add(c, r + 1.0);
    AddStandingBox(world, c, ground_below(c, r), size + Vec3(0, 0, 0.3), yaw, "building " + std::to_string(b++));
  }
  // Walls as AEDE has them (7.5 x 0.2 x 2.8 m), in straight or bent chains of 1-3 segments.
  const double wall_length = 7.5;
  for (int w = 0, attempts = 0; w < options.wall_count && attempts < 5000; ++attempts) {
    Vec2 p = random_point(wall_length);
    double yaw = rng.UniformInt(0, 3) * kPi / 2 + rng.Uniform(-0.2, 0.2);
    const int chain = static_cast<int>(rng.UniformInt(1, 3));
    const DiscSet before_chain = taken;  // a chain's own segments touch; only others must not
    for (int k = 0; k < chain && w < options.wall_count; ++k) {
      const Vec2 c = p + 0.5 * wall_length * HeadingVector(yaw);
      if (before_chain.Overlaps(c, 0.5 * wall_length + 1.0) || !world.bounds.Contains(c + 4.0 * HeadingVector(yaw))) break;
      AddStandingBox(world, c, ground_below(c, 0.5 * wall_length), Vec3(wall_length, 0.2, 2.9), yaw, "wall " + std::to_string(w++));
      for (double t : {-0.33, 0.0, 0.33}) taken.Add(c + t * wall_length * HeadingVector(yaw), 1.5);
      p = c + 0.5 * wall_length * HeadingVector(yaw);
      if (rng.Bernoulli(0.4)) yaw += rng.Bernoulli(0.5) ? kPi / 2 : -kPi / 2;
    }
  }
  // Trees: trunks the vehicle must avoid, canopies from >= 2.2 m that only the LiDAR sees.
  for (int t = 0, attempts = 0; t < options.tree_count && attempts < 50 * options.tree_count; ++attempts) {
    const Vec2 c = random_point(0.0);
    const double trunk_r = rng.Uniform(0.15, 0.35);
    if (taken.Overlaps(c, std::max(trunk_r, 0.5 * options.min_tree_spacing_m))) continue;
    taken.Add(c, 0.5 * options.min_tree_spacing_m);
    const bool pine = rng.Bernoulli(0.32);
    const double ground = world.terrain.HeightAt(c);
    const double bottom = ground_below(c, trunk_r);
    const double top = ground + rng.Uniform(pine ? 7.0 : 5.0, pine ? 12.0 : 9.0);
    const std::string name = (pine ? "pine " : "oak ") + std::to_string(t++);
    world.cylinders.push_back({Vec3(c.x(), c.y(), 0.5 * (bottom + top)), trunk_r, top - bottom, name + " trunk"});
    const double canopy_bottom = ground + rng.Uniform(2.2, 3.5);
    const double canopy_r = pine ? rng.Uniform(1.0, 1.8) : rng.Uniform(1.6, 3.0);
    const double canopy_top = top + 0.5;
    world.cylinders.push_back({Vec3(c.x(), c.y(), 0.5 * (canopy_bottom + canopy_top)), canopy_r,
                               canopy_top - canopy_bottom, name + " canopy"});
  }
  world.name = "forest";
  return world;
}

}  // namespace fpas::worlds
