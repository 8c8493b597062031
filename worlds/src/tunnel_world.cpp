// The tunnel family: a maze-like network of narrow corridors with ceilings (AEDE's Tunnel is a
// 252 x 327 m network, 2.8 m high), seeded.

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include "fpas/worlds/procedural.h"
#include "grid_extrusion.h"
#include "procedural_common.h"

namespace fpas::worlds {

namespace {

struct Edge {
  int a = 0, b = 0;  // node indices, a < b
  double width_m = 4.0;
};

}  // namespace

WorldSpec MakeTunnelWorld(std::uint64_t seed, const TunnelOptions& options) {
  Rng rng(seed);
  const int nx = options.nodes_x, ny = options.nodes_y;
  // Irregular but axis-aligned junction lattice: column x and row y positions.
  std::vector<double> xs = {0.0}, ys = {0.0};
  for (int i = 1; i < nx; ++i) xs.push_back(xs.back() + rng.Uniform(options.spacing_min_m, options.spacing_max_m));
  for (int j = 1; j < ny; ++j) ys.push_back(ys.back() + rng.Uniform(options.spacing_min_m, options.spacing_max_m));
  auto node_pos = [&](int n) { return Vec2(xs[n % nx], ys[n / nx]); };
  const int node_count = nx * ny;

  // Spanning tree by randomized depth-first search (long corridors, many dead ends)...
  std::vector<Edge> edges;
  std::vector<std::vector<int>> adjacent(node_count);
  auto width = [&] { return std::round(rng.Uniform(options.width_min_m, options.width_max_m) * 2.0) / 2.0; };
  auto link = [&](int a, int b) {
    edges.push_back({std::min(a, b), std::max(a, b), width()});
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
  };
  auto neighbours = [&](int n) {
    std::vector<int> out;
    const int i = n % nx, j = n / nx;
    if (i > 0) out.push_back(n - 1);
    if (i + 1 < nx) out.push_back(n + 1);
    if (j > 0) out.push_back(n - nx);
    if (j + 1 < ny) out.push_back(n + nx);
    return out;
  };
  std::vector<std::uint8_t> visited(node_count, 0);
  std::vector<int> stack = {0};
  visited[0] = 1;
  while (!stack.empty()) {
    std::vector<int> options_here;
    for (int m : neighbours(stack.back())) {
      if (!visited[m]) options_here.push_back(m);
    }
    if (options_here.empty()) {
      stack.pop_back();
      continue;
    }
    const int m = options_here[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(options_here.size()) - 1))];
    link(stack.back(), m);
    visited[m] = 1;
    stack.push_back(m);
  }
  // ... plus extra corridors that close loops.
  const int extra = static_cast<int>(std::round(options.loop_fraction * (node_count - 1)));
  for (int k = 0, attempts = 0; k < extra && attempts < 100 * (extra + 1); ++attempts) {
    const int a = static_cast<int>(rng.UniformInt(0, node_count - 1));
    const std::vector<int> nb = neighbours(a);
    const int b = nb[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(nb.size()) - 1))];
    // Loops join corridors, never dead ends: the dead ends are what the goals are chosen from.
    if (adjacent[a].size() < 2 || adjacent[b].size() < 2) continue;
    if (std::find(adjacent[a].begin(), adjacent[a].end(), b) != adjacent[a].end()) continue;
    link(a, b);
    ++k;
  }

  // Carve the corridors into a mask; rock = cells within `shell` of a corridor.
  const double cell = 0.5, shell = 1.0, margin = 0.5 * options.width_max_m + shell + 1.0;
  WorldSpec world;
  world.bounds = {Vec2(-margin, -margin), Vec2(xs.back() + margin, ys.back() + margin)};
  const int cols = static_cast<int>(std::ceil(world.bounds.Size().x() / cell));
  const int rows = static_cast<int>(std::ceil(world.bounds.Size().y() / cell));
  std::vector<std::uint8_t> open(static_cast<std::size_t>(cols) * rows, 0);
  auto carve = [&](const Vec2& lo, const Vec2& hi) {
    const int c0 = std::max(0, static_cast<int>(std::round((lo.x() - world.bounds.min_m.x()) / cell)));
    const int c1 = std::min(cols, static_cast<int>(std::round((hi.x() - world.bounds.min_m.x()) / cell)));
    const int r0 = std::max(0, static_cast<int>(std::round((lo.y() - world.bounds.min_m.y()) / cell)));
    const int r1 = std::min(rows, static_cast<int>(std::round((hi.y() - world.bounds.min_m.y()) / cell)));
    for (int r = r0; r < r1; ++r) {
      for (int c = c0; c < c1; ++c) open[static_cast<std::size_t>(r) * cols + c] = 1;
    }
  };
  std::vector<double> junction(node_count, 0.0);
  for (const Edge& e : edges) {
    junction[e.a] = std::max(junction[e.a], e.width_m);
    junction[e.b] = std::max(junction[e.b], e.width_m);
    const Vec2 pa = node_pos(e.a), pb = node_pos(e.b), h = Vec2::Constant(0.5 * e.width_m);
    carve(pa.cwiseMin(pb) - h, pa.cwiseMax(pb) + h);
  }
  for (int n = 0; n < node_count; ++n) carve(node_pos(n) - Vec2::Constant(0.5 * junction[n]), node_pos(n) + Vec2::Constant(0.5 * junction[n]));

  const int reach = static_cast<int>(std::round(shell / cell));
  std::vector<std::uint8_t> rock(open.size(), 0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (open[static_cast<std::size_t>(r) * cols + c]) continue;
      bool near = false;
      for (int dr = -reach; dr <= reach && !near; ++dr) {
        for (int dc = -reach; dc <= reach && !near; ++dc) {
          const int rr = r + dr, cc = c + dc;
          near = rr >= 0 && cc >= 0 && rr < rows && cc < cols && open[static_cast<std::size_t>(rr) * cols + cc];
        }
      }
      rock[static_cast<std::size_t>(r) * cols + c] = near ? 1 : 0;
    }
  }
  const double ceiling_thickness = 0.3;
  AddExtrudedBoxes(rock, cols, rows, world.bounds.min_m, cell, 0.0, -0.1, options.height_m + ceiling_thickness + 0.1, "wall ", world);
  AddExtrudedBoxes(open, cols, rows, world.bounds.min_m, cell, 0.0, options.height_m, ceiling_thickness, "ceiling ", world);
  world.terrain = HeightGrid::Flat(world.bounds, 5.0);

  // Goals: dead ends, each the farthest (in corridor hops) from the previous point, so every leg
  // runs past side branches and most end in a cul-de-sac the vehicle must back out of.
  auto hops_from = [&](int source) {
    std::vector<int> hops(node_count, -1);
    std::deque<int> queue = {source};
    hops[source] = 0;
    while (!queue.empty()) {
      const int n = queue.front();
      queue.pop_front();
      for (int m : adjacent[n]) {
        if (hops[m] < 0) hops[m] = hops[n] + 1, queue.push_back(m);
      }
    }
    return hops;
  };
  std::vector<std::uint8_t> used(node_count, 0);
  used[0] = 1;
  int current = 0;
  for (int g = 0; g < 4; ++g) {
    const std::vector<int> hops = hops_from(current);
    int best = -1;
    for (int n = 0; n < node_count; ++n) {
      if (!used[n] && adjacent[n].size() == 1 && (best < 0 || hops[n] > hops[best])) best = n;
    }
    if (best < 0) break;
    used[best] = 1;
    world.goals.push_back(node_pos(best));
    current = best;
  }
  world.start = Pose2{node_pos(0), std::atan2((node_pos(adjacent[0][0]) - node_pos(0)).y(), (node_pos(adjacent[0][0]) - node_pos(0)).x())};
  world.name = "tunnel";
  return world;
}

}  // namespace fpas::worlds
