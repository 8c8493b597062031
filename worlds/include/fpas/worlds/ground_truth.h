#pragma once
// Ground truth: a world rasterized into a 2D traversability grid at the vehicle's height band,
// and the omniscient shortest path between consecutive goals on it (any-angle, vehicle radius
// inflated). It is the lower reference for travel distance (suboptimality = travel / optimum).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fpas/common/occupancy_grid2.h"
#include "fpas/common/path.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

/// Default vehicle radius for inflation: half the 0.6 m width plus a 5 cm margin.
inline constexpr double kDefaultVehicleRadius_m = 0.35;

struct GroundTruthOptions {
  /// Edge of one grid cell.
  double cell_size_m = 0.2;
  /// Geometry lower than terrain + this is a step the vehicle drives over (or the floor).
  double clearance_m = 0.15;
  /// Geometry higher than terrain + this passes over the vehicle (ceilings, canopies).
  double band_top_m = 1.0;
  /// Terrain steeper than this is untraversable (the vehicle climbs ~10 deg, ramps <= 12 deg).
  double max_slope_rad = 15.0 * 3.14159265358979323846 / 180.0;
  /// Obstacles grow by this much before path search (the vehicle's radius).
  double inflation_radius_m = kDefaultVehicleRadius_m;
};

/// The grid and its searches live in common/ (the oracle planner shares them); these names keep
/// the ground truth's vocabulary.
using ::fpas::Inflate;
using ::fpas::LineOfSight;
using ::fpas::OccupancyGrid2;
using ::fpas::ReachableCells;
using ::fpas::ShortestPath;
using ::fpas::ShortestPathResult;

/// Cells blocked by geometry in the height band, or by steep terrain, over the world's bounds
/// (or over `window` when given, for cheap local checks).
OccupancyGrid2 RasterizeObstacles(const WorldSpec& world, const GroundTruthOptions& options,
                                  const std::optional<Bounds2>& window = std::nullopt);

/// One leg of the goal sequence: start -> goal 1, goal 1 -> goal 2, ...
struct GoalLeg {
  int goal_index = 0;  ///< 1-based goal number at the end of this leg
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  ShortestPathResult optimum;
  std::string problem;  ///< why it is unreachable, empty when reachable
};

struct GroundTruth {
  OccupancyGrid2 obstacles;  ///< raw band obstacles
  OccupancyGrid2 inflated;   ///< obstacles grown by the vehicle radius
  std::vector<GoalLeg> legs;
  double total_length_m = 0.0;  ///< sum over reachable legs
  bool all_reachable = true;
};

GroundTruth ComputeGroundTruth(const WorldSpec& world, const GroundTruthOptions& options = {});

/// `wanted` if the vehicle fits there, else the centre of the nearest cell where it does (for
/// loaders whose files carry no start). `wanted` when there is no such cell. With
/// `prefer_enclosed`, free space enclosed by geometry (not connected to the bounds' edge, e.g.
/// the inside of a tunnel mesh) wins: the point is taken from the largest enclosed region.
Vec2 NearestFreePoint(const WorldSpec& world, const Vec2& wanted, const GroundTruthOptions& options = {},
                      bool prefer_enclosed = false);

/// Throws InputError when the start or a goal (named by number) lies inside an obstacle of the
/// height band. Rasterizes only small windows around the points, so it is cheap for any world.
void CheckStartAndGoalsFree(const WorldSpec& world, const GroundTruthOptions& options = {});

/// The vehicle's body as the start and goal checks see it: the chassis box seen from above.
struct BodyRectangle {
  double half_length_m = 0.4;
  double half_width_m = 0.3;
};

/// Smallest distance from the body centred at p with heading yaw to geometry of the height band
/// (negative: the body overlaps it by that much), measured on a 2 cm raster of a window reaching
/// `search_m` beyond the body; search_m when nothing is that near.
double BodyClearance(const WorldSpec& world, const Vec2& p, double yaw_rad, const BodyRectangle& body,
                     const GroundTruthOptions& options = {}, double search_m = 0.5);

/// Throws InputError when the body overlaps an obstacle at the start pose, or when at a goal it
/// overlaps one at every heading (every 10 degrees): the vehicle would begin inside an obstacle,
/// or could never stand at the goal. The message gives the clearance found. (The ground truth's
/// optimum keeps its disc rule; this check uses the real footprint only to refuse such points.)
void CheckBodyFits(const WorldSpec& world, const BodyRectangle& body, const GroundTruthOptions& options = {});

}  // namespace fpas::worlds
