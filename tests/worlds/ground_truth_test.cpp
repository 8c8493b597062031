// Ground truth on tiny hand-made worlds: what is an obstacle at the vehicle's height band, and
// optimal lengths computed by hand.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "fpas/common/path.h"
#include "fpas/common/rng.h"

#include "fpas/common/error.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"

namespace fpas::worlds {
namespace {

WorldSpec Empty(double x, double y) {
  WorldSpec w;
  w.name = "test";
  w.bounds = {Vec2(0, 0), Vec2(x, y)};
  w.terrain = HeightGrid::Flat(w.bounds, 1.0);
  w.start = Pose2{Vec2(1, y / 2), 0.0};
  return w;
}

BoxObstacle Box(const Vec3& center, const Vec3& size) {
  BoxObstacle b;
  b.T_world_box.translation() = center;
  b.half_extents_m = 0.5 * size;
  return b;
}

TEST(Rasterize, HeightBandDecidesWhatBlocks) {
  WorldSpec w = Empty(10, 10);
  w.boxes.push_back(Box(Vec3(2, 2, 0.05), Vec3(1, 1, 0.1)));  // a 10 cm step: below the band
  w.boxes.push_back(Box(Vec3(5, 5, 2.9), Vec3(3, 3, 0.2)));   // a ceiling at 2.8 m: above it
  w.boxes.push_back(Box(Vec3(8, 8, 1.5), Vec3(1, 1, 3)));     // a wall through it
  w.cylinders.push_back({Vec3(8, 2, 0.5), 0.3, 1.0, "trunk"});
  w.cylinders.push_back({Vec3(2, 8, 4.0), 2.0, 3.0, "canopy"});  // 2.5 .. 5.5 m
  const OccupancyGrid2 grid = RasterizeObstacles(w, GroundTruthOptions{});
  EXPECT_FALSE(grid.BlockedAt(Vec2(2, 2)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(5, 5)));
  EXPECT_TRUE(grid.BlockedAt(Vec2(8, 8)));
  EXPECT_TRUE(grid.BlockedAt(Vec2(8, 2)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(2, 8)));
  // The wall covers exactly its 1 x 1 m (25 cells of 0.2 m), plus the cells its faces touch.
  EXPECT_TRUE(grid.BlockedAt(Vec2(7.55, 8)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(7.3, 8)));
}

TEST(Rasterize, BandFollowsTheTerrain) {
  WorldSpec w = Empty(10, 10);
  for (float& h : w.terrain.heights_m) h = 5.0f;  // ground at 5 m
  w.boxes.push_back(Box(Vec3(5, 5, 0.5), Vec3(1, 1, 1)));   // buried: below the ground
  w.boxes.push_back(Box(Vec3(2, 2, 5.5), Vec3(1, 1, 1)));   // on the ground
  const OccupancyGrid2 grid = RasterizeObstacles(w, GroundTruthOptions{});
  EXPECT_FALSE(grid.BlockedAt(Vec2(5, 5)));
  EXPECT_TRUE(grid.BlockedAt(Vec2(2, 2)));
}

TEST(Rasterize, SteepTerrainBlocks) {
  WorldSpec w = Empty(10, 4);
  // A 1 m step over one 1 m cell between x = 5 and x = 6 (45 deg); flat elsewhere.
  for (int row = 0; row < w.terrain.rows; ++row) {
    for (int col = 6; col < w.terrain.cols; ++col) w.terrain.heights_m[static_cast<std::size_t>(row) * w.terrain.cols + col] = 1.0f;
  }
  const OccupancyGrid2 grid = RasterizeObstacles(w, GroundTruthOptions{});
  EXPECT_TRUE(grid.BlockedAt(Vec2(5.5, 2)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(4.5, 2)));
  EXPECT_FALSE(grid.BlockedAt(Vec2(7.5, 2)));
}

TEST(Inflate, GrowsByTheRadius) {
  OccupancyGrid2 grid;
  grid.cell_size_m = 0.1;
  grid.cols = grid.rows = 21;
  grid.occupied.assign(21 * 21, 0);
  grid.occupied[grid.Index(10, 10)] = 1;
  const OccupancyGrid2 out = Inflate(grid, 0.35);
  // Centre-to-centre distance <= 0.35 m: (3, 0), (2, 2) (0.283) in; (3, 2) (0.36), (4, 0) out.
  EXPECT_TRUE(out.Occupied(13, 10));
  EXPECT_TRUE(out.Occupied(12, 12));
  EXPECT_FALSE(out.Occupied(13, 12));
  EXPECT_FALSE(out.Occupied(14, 10));
  EXPECT_EQ(out.OccupiedCount(), 37u);  // lattice points within radius 3.5 cells
}

TEST(ShortestPath, OpenGroundIsTheStraightLine) {
  WorldSpec w = Empty(20, 10);
  const OccupancyGrid2 grid = Inflate(RasterizeObstacles(w, GroundTruthOptions{}), 0.35);
  const ShortestPathResult r = ShortestPath(grid, Vec2(1.03, 1.1), Vec2(18.7, 8.25));
  ASSERT_TRUE(r.reachable);
  EXPECT_DOUBLE_EQ(r.length_m, (Vec2(18.7, 8.25) - Vec2(1.03, 1.1)).norm());
  EXPECT_EQ(r.path.size(), 2u);
}

TEST(ShortestPath, AroundAWallMatchesTheHandComputedLength) {
  // A wall x in [4, 6], y in [0, 7] in a 10 x 10 m world, from (1, 5) to (9, 5), no inflation:
  // the taut string touches the corners (4, 7) and (6, 7): 2 * sqrt(3^2 + 2^2) + 2 = 9.2111 m.
  WorldSpec w = Empty(10, 10);
  w.boxes.push_back(Box(Vec3(5, 3.5, 1), Vec3(2, 7, 2)));
  GroundTruthOptions options;
  options.cell_size_m = 0.1;
  const OccupancyGrid2 grid = RasterizeObstacles(w, options);
  const ShortestPathResult r = ShortestPath(grid, Vec2(1, 5), Vec2(9, 5));
  ASSERT_TRUE(r.reachable);
  const double exact = 2 * std::sqrt(13.0) + 2;
  // Paths run through free cell centres, so they pass up to half a cell (plus the touching
  // cells the conservative raster adds) from each corner: at most 3 cells longer. An
  // 8-connected grid path would be ~9.8 m.
  EXPECT_GE(r.length_m, exact);
  EXPECT_LE(r.length_m, exact + 3 * options.cell_size_m);
  for (std::size_t k = 1; k < r.path.size(); ++k) EXPECT_GE(std::max(r.path[k].y(), r.path[k - 1].y()), 7.0);

  // Inflated by 0.5 m the corners move to (3.5, 7.5) and (6.5, 7.5) (rounded, so a little less):
  // 2 * sqrt(2.5^2 + 2.5^2) + 3 = 10.071 m is an upper bound of the exact any-angle length.
  const ShortestPathResult inflated = ShortestPath(Inflate(grid, 0.5), Vec2(1, 5), Vec2(9, 5));
  ASSERT_TRUE(inflated.reachable);
  EXPECT_GT(inflated.length_m, r.length_m + 0.5);
  EXPECT_LE(inflated.length_m, 2 * std::sqrt(12.5) + 3 + 3 * options.cell_size_m);
}

TEST(ShortestPath, ClosedWallIsUnreachable) {
  WorldSpec w = Empty(10, 10);
  w.boxes.push_back(Box(Vec3(5, 5, 1), Vec3(0.2, 10, 2)));
  const OccupancyGrid2 grid = Inflate(RasterizeObstacles(w, GroundTruthOptions{}), 0.35);
  EXPECT_FALSE(ShortestPath(grid, Vec2(1, 5), Vec2(9, 5)).reachable);
}

TEST(ShortestPath, NarrowGapPassesOnlyAThinVehicle) {
  // A wall across the world with a 1.0 m gap: a 0.35 m radius fits (0.7 m), a 0.55 m one does not.
  WorldSpec w = Empty(10, 10);
  w.boxes.push_back(Box(Vec3(5, 2.25, 1), Vec3(0.2, 4.5, 2)));
  w.boxes.push_back(Box(Vec3(5, 7.75, 1), Vec3(0.2, 4.5, 2)));
  GroundTruthOptions options;
  options.cell_size_m = 0.1;
  const OccupancyGrid2 grid = RasterizeObstacles(w, options);
  const ShortestPathResult thin = ShortestPath(Inflate(grid, 0.35), Vec2(1, 5), Vec2(9, 5));
  ASSERT_TRUE(thin.reachable);
  EXPECT_NEAR(thin.length_m, 8.0, 1e-9);  // straight through the middle of the gap
  EXPECT_FALSE(ShortestPath(Inflate(grid, 0.55), Vec2(1, 5), Vec2(9, 5)).reachable);
}

TEST(ReachableCells, StopsAtWalls) {
  WorldSpec w = Empty(10, 10);
  w.boxes.push_back(Box(Vec3(5, 5, 1), Vec3(0.2, 10, 2)));
  const OccupancyGrid2 grid = RasterizeObstacles(w, GroundTruthOptions{});
  const std::vector<std::uint8_t> reach = ReachableCells(grid, Vec2(1, 1));
  EXPECT_EQ(reach[grid.Index(0, 0)], 1);
  EXPECT_EQ(reach[grid.Index(49, 49)], 0);  // beyond the wall
  // The wall covers x in [4.9, 5.1] plus the cells its faces touch: columns 24 and 25 are blocked.
  EXPECT_EQ(std::count(reach.begin(), reach.end(), std::uint8_t{1}), 24 * 50);
  const std::vector<std::uint8_t> from_inside = ReachableCells(grid, Vec2(5, 5));  // a blocked cell
  EXPECT_EQ(std::count(from_inside.begin(), from_inside.end(), std::uint8_t{1}), 0);
}

TEST(GroundTruth, LegsAndTheirProblems) {
  WorldSpec w = Empty(10, 10);
  w.boxes.push_back(Box(Vec3(5, 5, 1), Vec3(0.2, 10, 2)));  // splits the world
  w.goals = {Vec2(3, 8), Vec2(7, 5), Vec2(4.7, 2)};
  const GroundTruth t = ComputeGroundTruth(w);
  ASSERT_EQ(t.legs.size(), 3u);
  EXPECT_TRUE(t.legs[0].optimum.reachable);
  EXPECT_NEAR(t.legs[0].optimum.length_m, std::hypot(2.0, 3.0), 1e-9);
  EXPECT_FALSE(t.legs[1].optimum.reachable);
  EXPECT_EQ(t.legs[1].problem, "goal 2 (7, 5) cannot be reached from goal 1 even with full knowledge of the world");
  EXPECT_EQ(t.legs[2].problem, "goal 3 (4.7, 2) is closer than the vehicle radius (0.35 m) to an obstacle");
  EXPECT_FALSE(t.all_reachable);
  EXPECT_NEAR(t.total_length_m, std::hypot(2.0, 3.0), 1e-9);
}

TEST(CheckStartAndGoals, NamesThePointInsideAnObstacle) {
  WorldSpec w = Empty(10, 10);
  w.boxes.push_back(Box(Vec3(5, 5, 1), Vec3(2, 2, 2)));
  w.goals = {Vec2(8, 8), Vec2(5.5, 4.5)};
  try {
    CheckStartAndGoalsFree(w);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "world 'test': goal 2 (5.5, 4.5) lies inside an obstacle");
  }
  w.goals = {};
  w.start.position_m = Vec2(4.5, 5);
  EXPECT_THROW(CheckStartAndGoalsFree(w), InputError);
}

}  // namespace
}  // namespace fpas::worlds

namespace fpas::worlds {
namespace {

/// Reference: Dijkstra on the 8-connected grid (no corner cutting), cell centres only.
double EightConnectedLength(const OccupancyGrid2& g, const Vec2& from, const Vec2& to) {
  const auto s = *g.CellOf(from), t = *g.CellOf(to);
  std::vector<double> dist(g.occupied.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[g.Index(s.first, s.second)] = 0;
  open.emplace(0.0, g.Index(s.first, s.second));
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int c = static_cast<int>(i % g.cols), r = static_cast<int>(i / g.cols);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if ((dc == 0 && dr == 0) || !g.InGrid(nc, nr) || g.Occupied(nc, nr)) continue;
        if (dc != 0 && dr != 0 && (g.Occupied(c + dc, r) || g.Occupied(c, r + dr))) continue;
        const double nd = d + g.cell_size_m * std::hypot(dc, dr);
        if (nd < dist[g.Index(nc, nr)]) dist[g.Index(nc, nr)] = nd, open.emplace(nd, g.Index(nc, nr));
      }
    }
  }
  const double centres = dist[g.Index(t.first, t.second)];
  return centres + (from - g.CellCenter(s.first, s.second)).norm() + (to - g.CellCenter(t.first, t.second)).norm();
}

TEST(ShortestPath, RandomWorldsPathsAreFreeAndNoLongerThanGridPaths) {
  Rng rng(42);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    WorldSpec w = Empty(20, 20);
    for (int k = 0; k < 25; ++k) {
      w.boxes.push_back(Box(Vec3(rng.Uniform(2, 18), rng.Uniform(2, 18), 1), Vec3(rng.Uniform(0.2, 3), rng.Uniform(0.2, 3), 2)));
    }
    const OccupancyGrid2 grid = Inflate(RasterizeObstacles(w, GroundTruthOptions{}), 0.35);
    const Vec2 from(0.5, rng.Uniform(0.5, 19.5)), to(19.5, rng.Uniform(0.5, 19.5));
    if (grid.BlockedAt(from) || grid.BlockedAt(to)) continue;
    const ShortestPathResult r = ShortestPath(grid, from, to);
    const double reference = EightConnectedLength(grid, from, to);
    EXPECT_EQ(r.reachable, std::isfinite(reference)) << "trial " << trial;
    if (!r.reachable) continue;
    ++compared;
    EXPECT_NEAR(r.length_m, PathLength(r.path), 1e-9);
    EXPECT_GE(r.length_m, (to - from).norm() - 1e-9);
    EXPECT_LE(r.length_m, reference + 1e-9) << "trial " << trial;
    // Every segment stays on free cells (sampled every centimetre).
    for (std::size_t k = 1; k < r.path.size(); ++k) {
      const double n = std::ceil((r.path[k] - r.path[k - 1]).norm() / 0.01);
      for (int j = 0; j <= n; ++j) EXPECT_FALSE(grid.BlockedAt(r.path[k - 1] + (r.path[k] - r.path[k - 1]) * (j / n))) << trial;
    }
  }
  EXPECT_GE(compared, 10);
}

TEST(BodyFits, TheRealFootprintRefusesAStartInsideAnObstacleAndAGoalNoHeadingFits) {
  const BodyRectangle rover{0.4, 0.3};
  WorldSpec w = Empty(20, 10);
  w.start = Pose2{Vec2(5, 5), 0.0};
  // A wall whose face is 0.30 m ahead of the start: inside the 0.35 m disc's warning, and the
  // body's nose (0.40 m) overlaps it by 0.10 m.
  w.boxes.push_back(Box(Vec3(5.4, 5, 1), Vec3(0.2, 4, 2)));
  EXPECT_NEAR(BodyClearance(w, w.start.position_m, 0.0, rover), -0.10, 0.02);
  // Turned 90 degrees and 0.15 m back, the body's side (0.30 m from its centre) is 0.15 m from
  // the face (less the raster's half cell diagonal, 0.014 m).
  EXPECT_NEAR(BodyClearance(w, Vec2(4.85, 5), kPi / 2, rover), 0.15, 0.02);
  try {
    CheckBodyFits(w, rover);
    ADD_FAILURE() << "a start whose body overlaps a wall was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at the start (5, 5)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overlaps an obstacle by 0.1"), std::string::npos) << e.what();
  }
  w.start = Pose2{Vec2(2, 5), 0.0};
  EXPECT_NO_THROW(CheckBodyFits(w, rover));
  // A goal in a 0.55 m gap between two walls: narrower than the 0.60 m body at any heading.
  w.boxes.push_back(Box(Vec3(12, 5, 1), Vec3(4, 0.2, 2)));
  w.boxes.push_back(Box(Vec3(12, 5.75, 1), Vec3(4, 0.2, 2)));  // faces 0.55 m apart
  w.goals = {Vec2(12, 5.375)};
  try {
    CheckBodyFits(w, rover);
    ADD_FAILURE() << "a goal no footprint fits at was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal 1 (12, 5.375)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at every heading"), std::string::npos) << e.what();
  }
  // Open ground: fits, with the search distance as the clearance.
  w.goals = {Vec2(17, 5)};
  EXPECT_NO_THROW(CheckBodyFits(w, rover));
  EXPECT_DOUBLE_EQ(BodyClearance(w, Vec2(17, 5), 0.3, rover), 0.5);
}

}  // namespace
}  // namespace fpas::worlds
