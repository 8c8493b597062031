#pragma once
// WorldSpec: a plain-data description of a static world. The simulation (sim/) builds a Bullet
// world from it, the ground-truth tools rasterize it, loaders and procedural generators fill it.
// No physics, no rendering, no file formats here.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fpas/common/geometry.h"

namespace fpas::worlds {

/// Axis-aligned rectangle in the world x-y plane.
struct Bounds2 {
  Vec2 min_m = Vec2::Zero();
  Vec2 max_m = Vec2::Zero();

  bool Contains(const Vec2& p_world) const {
    return p_world.x() >= min_m.x() && p_world.x() <= max_m.x() && p_world.y() >= min_m.y() &&
           p_world.y() <= max_m.y();
  }
  Vec2 Size() const { return max_m - min_m; }
};

/// Terrain as a regular height grid. Sample (col, row) lies at origin + (col, row) * cell_size and
/// has height heights_m[row * cols + col]. Each cell is split into two triangles along the
/// diagonal from (col, row) to (col + 1, row + 1); HeightAt interpolates on exactly those
/// triangles, so it agrees with the physics ground.
struct HeightGrid {
  Vec2 origin_m = Vec2::Zero();
  double cell_size_m = 1.0;
  int cols = 0;  ///< samples along x (>= 2)
  int rows = 0;  ///< samples along y (>= 2)
  std::vector<float> heights_m;

  /// A flat grid covering the bounds at height 0. Throws InputError for a grid of more than
  /// kMaxTerrainSamples samples (checked before anything is allocated).
  static HeightGrid Flat(const Bounds2& bounds, double cell_size_m);

  float At(int col, int row) const { return heights_m[static_cast<std::size_t>(row) * cols + col]; }
  /// Terrain height under an x-y point (clamped to the grid's edge outside it).
  double HeightAt(const Vec2& p_world) const;
  Vec2 Extent() const { return {(cols - 1) * cell_size_m, (rows - 1) * cell_size_m}; }
};

/// A static box obstacle.
struct BoxObstacle {
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();  ///< pose of the box centre
  Vec3 half_extents_m = Vec3::Constant(0.5);
  std::string name;
};

/// A static upright cylinder (axis along world z), e.g. a tree trunk or a pillar.
struct CylinderObstacle {
  Vec3 center_m = Vec3::Zero();  ///< centre of the cylinder (half way up)
  double radius_m = 0.5;
  double height_m = 1.0;
  std::string name;
};

/// Triangle soup in the mesh's own frame. Shared between instances (e.g. 234 copies of one tree).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices_m;
  std::vector<std::array<std::int32_t, 3>> triangles;
  std::string source;  ///< file the mesh came from, for messages
};

/// The terrain as triangles in the world frame: one vertex per sample, two triangles per cell split
/// along the same diagonal HeightGrid::HeightAt interpolates on, faces up. The physics ground and
/// the rendered ground are both this mesh.
TriangleMesh TriangulateTerrain(const HeightGrid& grid);

/// The cube [-1, 1]^3 (12 outward-facing triangles): scaled by half extents it is any box.
std::shared_ptr<const TriangleMesh> UnitCubeMesh();
/// A regular prism of circumradius 1 around z, z in [-1, 1], capped: scaled by (r, r, h / 2) it
/// stands in for a cylinder (faces within 1 - cos(pi / sides) of the radius).
std::shared_ptr<const TriangleMesh> UnitPrismMesh(int sides);

/// A placed, scaled instance of a shared mesh.
struct MeshInstance {
  std::shared_ptr<const TriangleMesh> mesh;  // shared: many instances, one immutable mesh
  Eigen::Isometry3d T_world_mesh = Eigen::Isometry3d::Identity();
  Vec3 scale = Vec3::Ones();
  std::string name;
};

/// Everything needed to build and evaluate a static world.
struct WorldSpec {
  std::string name;
  std::string description;
  Bounds2 bounds;  ///< the region the vehicle and the planner may use
  HeightGrid terrain;
  std::vector<BoxObstacle> boxes;
  std::vector<CylinderObstacle> cylinders;
  std::vector<MeshInstance> meshes;
  Pose2 start;             ///< vehicle start (z comes from the terrain)
  std::vector<Vec2> goals;  ///< goal sequence, reached in order
};

/// A world's bounds may be at most this on each side (2 km): the ground truth's 0.2 m grid then
/// holds at most 1e8 cells. The largest worlds we know of (AEDE's tunnel, 252 x 327 m; a 1024-cell
/// MovingAI map at 1 m) are well inside it.
inline constexpr double kMaxWorldSide_m = 2000.0;

/// Empty when the bounds are finite, have max > min and sides of at most kMaxWorldSide_m; else
/// what is wrong with them, numbers included (callers prefix the file and field).
std::string BoundsProblem(const Bounds2& bounds);

/// Terrain grids beyond this many samples are rejected: the physics ground would be a mesh of
/// twice as many triangles (4M samples = 2000 x 2000, e.g. 2 km square at 1 m).
inline constexpr std::size_t kMaxTerrainSamples = 4'000'000;

/// An obstacle's size, and its distance outside the bounds, may be at most this many times the
/// bounds' diagonal (docs/worlds.md).
inline constexpr double kObstacleLimitBoundsFactor = 10.0;

/// Checks internal consistency (grid sizes, positive extents, finite numbers). Throws InputError
/// naming the world and the offending element.
void ValidateWorldSpec(const WorldSpec& world);

}  // namespace fpas::worlds
