#include "fpas/worlds/world_spec.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "fpas/common/error.h"

namespace fpas::worlds {

std::string BoundsProblem(const Bounds2& bounds) {
  std::ostringstream os;
  os << "(" << bounds.min_m.x() << ", " << bounds.min_m.y() << ") .. (" << bounds.max_m.x() << ", " << bounds.max_m.y() << ")";
  const Vec2 size = bounds.Size();
  if (!bounds.min_m.allFinite() || !bounds.max_m.allFinite()) return os.str() + " are not finite";
  if (!(size.x() > 0.0 && size.y() > 0.0)) return os.str() + ": max must exceed min in x and y";
  if (size.maxCoeff() > kMaxWorldSide_m) {
    os << " are " << size.x() << " x " << size.y() << " m, more than the limit of " << kMaxWorldSide_m << " m a side";
    return os.str();
  }
  return {};
}

HeightGrid HeightGrid::Flat(const Bounds2& bounds, double cell_size_m) {
  // Every importer makes its ground here: check before allocating (bounds of 1e7 m would ask for
  // terabytes). The importers check the bounds first, with the file and field in the message.
  if (const std::string problem = BoundsProblem(bounds); !problem.empty()) throw InputError("world bounds " + problem);
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m)) throw InputError("terrain cell size must be positive");
  HeightGrid grid;
  grid.origin_m = bounds.min_m;
  grid.cell_size_m = cell_size_m;
  const Vec2 size = bounds.Size();
  // Counted in double before any cast or allocation: bounds read from a file can be anything
  // (1e7 m at 5 m cells asked for 4e12 samples and ended in std::bad_alloc).
  const double cols = std::max(2.0, std::ceil(size.x() / cell_size_m) + 1.0);
  const double rows = std::max(2.0, std::ceil(size.y() / cell_size_m) + 1.0);
  if (!(cols * rows <= static_cast<double>(kMaxTerrainSamples))) {
    std::ostringstream os;
    os << "bounds of " << size.x() << " x " << size.y() << " m at a " << cell_size_m << " m terrain cell need " << cols * rows
       << " terrain samples (more than " << kMaxTerrainSamples << "); give smaller bounds or a larger terrain cell";
    throw InputError(os.str());
  }
  grid.cols = static_cast<int>(cols);
  grid.rows = static_cast<int>(rows);
  grid.heights_m.assign(static_cast<std::size_t>(grid.cols) * grid.rows, 0.0f);
  return grid;
}

double HeightGrid::HeightAt(const Vec2& p_world) const {
  const double gx = std::clamp((p_world.x() - origin_m.x()) / cell_size_m, 0.0, cols - 1.0);
  const double gy = std::clamp((p_world.y() - origin_m.y()) / cell_size_m, 0.0, rows - 1.0);
  const int col = std::min(static_cast<int>(gx), cols - 2);
  const int row = std::min(static_cast<int>(gy), rows - 2);
  const double u = gx - col;
  const double v = gy - row;
  const double h00 = At(col, row), h10 = At(col + 1, row), h01 = At(col, row + 1), h11 = At(col + 1, row + 1);
  // Triangles (00, 10, 11) below the diagonal (u >= v) and (00, 11, 01) above it.
  if (u >= v) return h00 + u * (h10 - h00) + v * (h11 - h10);
  return h00 + v * (h01 - h00) + u * (h11 - h01);
}

std::shared_ptr<const worlds::TriangleMesh> UnitCubeMesh() {
  auto mesh = std::make_shared<worlds::TriangleMesh>();
  mesh->source = "unit cube";
  for (int i = 0; i < 8; ++i) mesh->vertices_m.emplace_back(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
  mesh->triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                     {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

std::shared_ptr<const worlds::TriangleMesh> UnitPrismMesh(int sides) {
  auto mesh = std::make_shared<worlds::TriangleMesh>();
  mesh->source = "unit prism";
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * kPi * k / sides;
    for (float z : {-1.0f, 1.0f}) mesh->vertices_m.emplace_back(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), z);
  }
  const int bottom_center = static_cast<int>(mesh->vertices_m.size());
  mesh->vertices_m.emplace_back(0.0f, 0.0f, -1.0f);
  mesh->vertices_m.emplace_back(0.0f, 0.0f, 1.0f);
  const int top_center = bottom_center + 1;
  for (int k = 0; k < sides; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % sides), t1 = b1 + 1;
    mesh->triangles.push_back({b0, b1, t1});
    mesh->triangles.push_back({b0, t1, t0});
    mesh->triangles.push_back({bottom_center, b1, b0});
    mesh->triangles.push_back({top_center, t0, t1});
  }
  return mesh;
}

TriangleMesh TriangulateTerrain(const HeightGrid& grid) {
  TriangleMesh mesh;
  mesh.source = "terrain";
  mesh.vertices_m.reserve(static_cast<std::size_t>(grid.cols) * grid.rows);
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      mesh.vertices_m.emplace_back(static_cast<float>(grid.origin_m.x() + col * grid.cell_size_m),
                                   static_cast<float>(grid.origin_m.y() + row * grid.cell_size_m), grid.At(col, row));
    }
  }
  mesh.triangles.reserve(2 * static_cast<std::size_t>(grid.cols - 1) * (grid.rows - 1));
  for (int row = 0; row + 1 < grid.rows; ++row) {
    for (int col = 0; col + 1 < grid.cols; ++col) {
      const std::int32_t i00 = row * grid.cols + col, i10 = i00 + 1, i01 = i00 + grid.cols, i11 = i01 + 1;
      mesh.triangles.push_back({i00, i10, i11});  // below the diagonal (u >= v)
      mesh.triangles.push_back({i00, i11, i01});  // above it
    }
  }
  return mesh;
}

namespace {

[[noreturn]] void Fail(const WorldSpec& world, const std::string& what) {
  throw InputError("world '" + world.name + "': " + what);
}

bool Finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

/// An obstacle larger than this, or centred farther than this outside the bounds, is refused: far
/// beyond anything a world can use, and Bullet's broadphase corrupts its heap on sizes near 1e30.
/// Axis-aligned box of each mesh in its own frame, computed once per mesh.
class MeshBoxCache {
 public:
  std::pair<Vec3, Vec3> Of(const TriangleMesh& mesh) {
    auto [it, added] = boxes_.try_emplace(&mesh);
    if (added) {
      Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
      Eigen::Vector3f hi = -lo;
      for (const Eigen::Vector3f& v : mesh.vertices_m) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      if (mesh.vertices_m.empty()) lo = hi = Eigen::Vector3f::Zero();
      it->second = {lo.cast<double>(), hi.cast<double>()};
    }
    return it->second;
  }

 private:
  std::unordered_map<const TriangleMesh*, std::pair<Vec3, Vec3>> boxes_;
};

double ObstacleLimitM(const WorldSpec& world) { return kObstacleLimitBoundsFactor * world.bounds.Size().norm(); }

void CheckObstacleExtent(const WorldSpec& world, const std::string& what, const Vec3& center_m, double size_m) {
  const double limit_m = ObstacleLimitM(world);
  const Vec2 c(center_m.x(), center_m.y());
  const Vec2 nearest = c.cwiseMax(world.bounds.min_m).cwiseMin(world.bounds.max_m);
  if (size_m > limit_m || (c - nearest).norm() > limit_m || std::abs(center_m.z()) > limit_m) {
    std::ostringstream os;
    os << what << ": size " << size_m << " m at (" << center_m.x() << ", " << center_m.y() << ", " << center_m.z()
       << ") is out of scale with the bounds (an obstacle may be at most " << kObstacleLimitBoundsFactor
       << " x the bounds' diagonal, " << limit_m << " m, in size and distance from them)";
    Fail(world, os.str());
  }
}

}  // namespace

void ValidateWorldSpec(const WorldSpec& world) {
  if (const std::string problem = BoundsProblem(world.bounds); !problem.empty()) Fail(world, "bounds " + problem);
  const HeightGrid& t = world.terrain;
  if (t.cols < 2 || t.rows < 2 || !(t.cell_size_m > 0.0) ||
      t.heights_m.size() != static_cast<std::size_t>(t.cols) * t.rows) {
    std::ostringstream os;
    os << "terrain grid must have >= 2 x 2 samples, a positive cell size and cols * rows heights (got "
       << t.cols << " x " << t.rows << ", cell " << t.cell_size_m << " m, " << t.heights_m.size() << " heights)";
    Fail(world, os.str());
  }
  if (t.heights_m.size() > kMaxTerrainSamples) {
    std::ostringstream os;
    os << "terrain has " << t.heights_m.size() << " samples (more than " << kMaxTerrainSamples
       << "); use a larger terrain cell";
    Fail(world, os.str());
  }
  if (!std::all_of(t.heights_m.begin(), t.heights_m.end(), [](float h) { return std::isfinite(h); })) {
    Fail(world, "terrain heights must be finite");
  }
  for (std::size_t i = 0; i < world.boxes.size(); ++i) {
    const BoxObstacle& b = world.boxes[i];
    if (!Finite(b.T_world_box.matrix()) || !Finite(b.half_extents_m) || (b.half_extents_m.array() <= 0.0).any()) {
      Fail(world, "box " + std::to_string(i) + " ('" + b.name + "') needs a finite pose and positive half extents");
    }
    CheckObstacleExtent(world, "box " + std::to_string(i) + " ('" + b.name + "')", b.T_world_box.translation(),
                        2.0 * b.half_extents_m.maxCoeff());
  }
  for (std::size_t i = 0; i < world.cylinders.size(); ++i) {
    const CylinderObstacle& c = world.cylinders[i];
    if (!Finite(c.center_m) || !(c.radius_m > 0.0) || !(c.height_m > 0.0)) {
      Fail(world, "cylinder " + std::to_string(i) + " ('" + c.name + "') needs a finite centre and positive radius and height");
    }
    CheckObstacleExtent(world, "cylinder " + std::to_string(i) + " ('" + c.name + "')", c.center_m,
                        std::max(2.0 * c.radius_m, c.height_m));
  }
  MeshBoxCache mesh_boxes;  // many instances share one mesh (234 trees): one pass over its vertices
  for (std::size_t i = 0; i < world.meshes.size(); ++i) {
    const MeshInstance& m = world.meshes[i];
    if (!m.mesh || m.mesh->triangles.empty()) {
      Fail(world, "mesh instance " + std::to_string(i) + " ('" + m.name + "') has no triangles" +
                      (m.mesh ? " (from '" + m.mesh->source + "')" : ""));
    }
    if (!Finite(m.T_world_mesh.matrix()) || !Finite(m.scale) || (m.scale.array() == 0.0).any()) {
      Fail(world, "mesh instance " + std::to_string(i) + " ('" + m.name + "') needs a finite pose and non-zero scale");
    }
    const auto [local_min, local_max] = mesh_boxes.Of(*m.mesh);
    const Vec3 half_m = 0.5 * ((local_max - local_min).cwiseProduct(m.scale.cwiseAbs()));
    const Vec3 center_m = m.T_world_mesh * (0.5 * (local_min + local_max)).cwiseProduct(m.scale);
    CheckObstacleExtent(world, "mesh instance " + std::to_string(i) + " ('" + m.name + "' from '" + m.mesh->source + "')",
                        center_m, 2.0 * half_m.maxCoeff());
  }
  if (!Finite(world.start.position_m) || !std::isfinite(world.start.yaw_rad)) Fail(world, "start pose must be finite");
  if (!world.bounds.Contains(world.start.position_m)) Fail(world, "start lies outside the bounds");
  for (std::size_t i = 0; i < world.goals.size(); ++i) {
    if (!Finite(world.goals[i]) || !world.bounds.Contains(world.goals[i])) {
      std::ostringstream os;
      os << "goal " << i + 1 << " (" << world.goals[i].x() << ", " << world.goals[i].y()
         << ") lies outside the bounds or is not finite";
      Fail(world, os.str());
    }
  }
}

}  // namespace fpas::worlds
