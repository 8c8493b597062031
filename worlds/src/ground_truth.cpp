#include "fpas/worlds/ground_truth.h"

#include <algorithm>
#include <cstdio>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <queue>
#include <sstream>

#include "fpas/common/error.h"

namespace fpas::worlds {

namespace {

/// Rasterization state: the grid plus, per cell, the height band [lo, hi] in world z.
class BandRasterizer {
 public:
  BandRasterizer(const WorldSpec& world, const GroundTruthOptions& options, const Bounds2& region) : options_(options) {
    grid_.origin_m = region.min_m;
    grid_.cell_size_m = options.cell_size_m;
    grid_.cols = std::max(1, static_cast<int>(std::ceil(region.Size().x() / options.cell_size_m - 1e-9)));
    grid_.rows = std::max(1, static_cast<int>(std::ceil(region.Size().y() / options.cell_size_m - 1e-9)));
    const std::size_t n = static_cast<std::size_t>(grid_.cols) * grid_.rows;
    grid_.occupied.assign(n, 0);
    ground_.resize(n);
    terrain_.resize(n);
    const double h = 0.5 * options.cell_size_m;
    const double max_gradient = std::tan(options.max_slope_rad);
    for (int row = 0; row < grid_.rows; ++row) {
      for (int col = 0; col < grid_.cols; ++col) {
        const Vec2 c = grid_.CellCenter(col, row);
        const std::size_t i = grid_.Index(col, row);
        terrain_[i] = ground_[i] = world.terrain.HeightAt(c);
        const double gx = (world.terrain.HeightAt(c + Vec2(h, 0)) - world.terrain.HeightAt(c - Vec2(h, 0))) / (2 * h);
        const double gy = (world.terrain.HeightAt(c + Vec2(0, h)) - world.terrain.HeightAt(c - Vec2(0, h))) / (2 * h);
        if (std::hypot(gx, gy) > max_gradient) grid_.occupied[i] = 1;
      }
    }
    ComputeBands();
  }

  /// Near-horizontal mesh surfaces a little above the terrain (a mesh's own floor, e.g. the
  /// uneven floor of a tunnel mesh) raise the ground the band is measured from.
  void RaiseGround(const MeshInstance& instance) {
    std::vector<Vec3> p_world;
    if (!Transform(instance, band_min_ - options_.clearance_m, band_min_ - options_.clearance_m + kMaxFloorRise_m, p_world)) return;
    const double cos_max_tilt = std::cos(options_.max_slope_rad);
    for (const auto& t : instance.mesh->triangles) {
      const Vec3 &a = p_world[t[0]], &b = p_world[t[1]], &c = p_world[t[2]];
      const Vec3 normal = (b - a).cross(c - a);
      if (normal.norm() == 0.0 || std::abs(normal.z()) < cos_max_tilt * normal.norm()) continue;
      ForEachCell(a, b, c, [&](std::size_t i, double, double zmax) {
        if (zmax <= terrain_[i] + kMaxFloorRise_m) ground_[i] = std::max(ground_[i], zmax);
      });
    }
  }

  void ComputeBands() {
    lo_.resize(ground_.size());
    hi_.resize(ground_.size());
    band_min_ = std::numeric_limits<double>::infinity();
    band_max_ = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ground_.size(); ++i) {
      lo_[i] = ground_[i] + options_.clearance_m;
      hi_[i] = ground_[i] + options_.band_top_m;
      band_min_ = std::min(band_min_, lo_[i]);
      band_max_ = std::max(band_max_, hi_[i]);
    }
  }

  /// Calls fn(cell index, zmin, zmax) for every cell the triangle overlaps, with the z range of
  /// the part of the triangle over that cell's square. Scanline order: the triangle is clipped
  /// to each row's slab first, so a long diagonal wall visits only the cells it crosses, not
  /// its whole bounding box.
  template <typename Fn>
  void ForEachCell(const Vec3& a, const Vec3& b, const Vec3& c, Fn&& fn) {
    int c0, c1, r0, r1;
    if (!CellRange(std::min({a.x(), b.x(), c.x()}), std::max({a.x(), b.x(), c.x()}),
                   std::min({a.y(), b.y(), c.y()}), std::max({a.y(), b.y(), c.y()}), c0, c1, r0, r1)) {
      return;
    }
    const double s = grid_.cell_size_m;
    for (int row = r0; row <= r1; ++row) {
      const double y0 = grid_.origin_m.y() + row * s;
      row_ = {a, b, c};
      Clip(row_, 1, y0, 1.0);
      Clip(row_, 1, y0 + s, -1.0);
      if (row_.empty()) continue;
      double xmin = row_[0].x(), xmax = xmin;
      for (const Vec3& p : row_) xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
      int rc0, rc1, unused0, unused1;
      if (!CellRange(xmin, xmax, y0, y0, rc0, rc1, unused0, unused1)) continue;
      for (int col = std::max(rc0, c0); col <= std::min(rc1, c1); ++col) {
        const double x0 = grid_.origin_m.x() + col * s;
        cell_ = row_;
        Clip(cell_, 0, x0, 1.0);
        Clip(cell_, 0, x0 + s, -1.0);
        if (cell_.empty()) continue;
        double pmin = cell_[0].z(), pmax = pmin;
        for (const Vec3& p : cell_) pmin = std::min(pmin, p.z()), pmax = std::max(pmax, p.z());
        fn(grid_.Index(col, row), pmin, pmax);
      }
    }
  }

  /// Sutherland-Hodgman: keeps the part of the polygon with sign * (p[axis] - bound) >= 0,
  /// carrying the other coordinates (z) along.
  void Clip(std::vector<Vec3>& poly, int axis, double bound, double sign) {
    clipped_.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec3& p = poly[k];
      const Vec3& q = poly[(k + 1) % poly.size()];
      const double dp = sign * (p[axis] - bound), dq = sign * (q[axis] - bound);
      if (dp >= 0) clipped_.push_back(p);
      if ((dp >= 0) != (dq >= 0)) clipped_.push_back(p + (q - p) * (dp / (dp - dq)));
    }
    poly.swap(clipped_);
  }

  /// Marks the cells whose band the triangle passes through.
  void Triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double zmin = std::min({a.z(), b.z(), c.z()}), zmax = std::max({a.z(), b.z(), c.z()});
    if (zmax < band_min_ || zmin > band_max_) return;
    ForEachCell(a, b, c, [&](std::size_t i, double pmin, double pmax) {
      if (pmax >= lo_[i] && pmin <= hi_[i]) grid_.occupied[i] = 1;
    });
  }

  void Box(const BoxObstacle& box) {
    const Vec3& e = box.half_extents_m;
    Vec3 corners[8];
    for (int k = 0; k < 8; ++k) {
      corners[k] = box.T_world_box * Vec3((k & 1 ? 1 : -1) * e.x(), (k & 2 ? 1 : -1) * e.y(), (k & 4 ? 1 : -1) * e.z());
    }
    // Faces as triangles: connected outlines even for thin walls at any angle...
    static constexpr int kFaces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    for (const auto& f : kFaces) {
      Triangle(corners[f[0]], corners[f[1]], corners[f[2]]);
      Triangle(corners[f[0]], corners[f[2]], corners[f[3]]);
    }
    // ... and the interior by a vertical segment test at each cell centre (slabs in the box frame).
    double xmin = corners[0].x(), xmax = xmin, ymin = corners[0].y(), ymax = ymin;
    for (const Vec3& p : corners) {
      xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
      ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
    }
    int c0, c1, r0, r1;
    if (!CellRange(xmin, xmax, ymin, ymax, c0, c1, r0, r1)) return;
    const Eigen::Isometry3d T_box_world = box.T_world_box.inverse();
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        const std::size_t i = grid_.Index(col, row);
        if (grid_.occupied[i]) continue;
        const Vec2 c = grid_.CellCenter(col, row);
        const Vec3 p0 = T_box_world * Vec3(c.x(), c.y(), lo_[i]);
        const Vec3 d = T_box_world.linear() * Vec3(0, 0, hi_[i] - lo_[i]);
        double t0 = 0.0, t1 = 1.0;
        for (int axis = 0; axis < 3 && t0 <= t1; ++axis) {
          if (std::abs(d[axis]) < 1e-12) {
            if (std::abs(p0[axis]) > e[axis]) t0 = 2.0;
            continue;
          }
          double ta = (-e[axis] - p0[axis]) / d[axis], tb = (e[axis] - p0[axis]) / d[axis];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (t0 <= t1) grid_.occupied[i] = 1;
      }
    }
  }

  void Cylinder(const CylinderObstacle& cyl) {
    int c0, c1, r0, r1;
    const Vec2 center = cyl.center_m.head<2>();
    if (!CellRange(center.x() - cyl.radius_m, center.x() + cyl.radius_m, center.y() - cyl.radius_m,
                   center.y() + cyl.radius_m, c0, c1, r0, r1)) {
      return;
    }
    const double zlo = cyl.center_m.z() - 0.5 * cyl.height_m, zhi = cyl.center_m.z() + 0.5 * cyl.height_m;
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        const std::size_t i = grid_.Index(col, row);
        if (zhi < lo_[i] || zlo > hi_[i]) continue;
        // Closest point of the cell square to the axis: thin trunks still block their cell.
        const Vec2 mn = grid_.origin_m + grid_.cell_size_m * Vec2(col, row);
        const Vec2 closest = center.cwiseMax(mn).cwiseMin(mn + Vec2::Constant(grid_.cell_size_m));
        if ((closest - center).norm() < cyl.radius_m) grid_.occupied[i] = 1;
      }
    }
  }

  void Mesh(const MeshInstance& instance) {
    std::vector<Vec3> p_world;
    if (!Transform(instance, band_min_, band_max_, p_world)) return;
    for (const auto& t : instance.mesh->triangles) Triangle(p_world[t[0]], p_world[t[1]], p_world[t[2]]);
    if (IsClosed(*instance.mesh)) FillInterior(*instance.mesh, p_world);
  }

  /// A closed (watertight) mesh has a solid inside: cells whose band middle lies inside it are
  /// blocked too, so a goal placed inside a closed mesh is caught. Parity of the crossings of a
  /// vertical ray upward from the band middle, by scanlines through the cell centres (half-open
  /// rules, so a shared edge counts once).
  void FillInterior(const TriangleMesh& mesh, const std::vector<Vec3>& p_world) {
    std::vector<std::uint8_t> parity(grid_.occupied.size(), 0);
    const double s = grid_.cell_size_m;
    for (const auto& t : mesh.triangles) {
      const Vec3* v[3] = {&p_world[t[0]], &p_world[t[1]], &p_world[t[2]]};
      const double ymin = std::min({v[0]->y(), v[1]->y(), v[2]->y()}), ymax = std::max({v[0]->y(), v[1]->y(), v[2]->y()});
      const int r0 = std::max(0, static_cast<int>(std::ceil((ymin - grid_.origin_m.y()) / s - 0.5)));
      const int r1 = std::min(grid_.rows - 1, static_cast<int>(std::floor((ymax - grid_.origin_m.y()) / s - 0.5)));
      for (int row = r0; row <= r1; ++row) {
        const double yc = grid_.origin_m.y() + (row + 0.5) * s;
        Vec3 hits[2];
        int n = 0;
        for (int e = 0; e < 3 && n < 2; ++e) {
          const Vec3 &a = *v[e], &b = *v[(e + 1) % 3];
          if ((a.y() <= yc) == (b.y() <= yc)) continue;  // half-open: [min y, max y)
          hits[n++] = a + (b - a) * ((yc - a.y()) / (b.y() - a.y()));
        }
        if (n < 2 || hits[0].x() == hits[1].x()) continue;
        if (hits[0].x() > hits[1].x()) std::swap(hits[0], hits[1]);
        const int c0 = std::max(0, static_cast<int>(std::ceil((hits[0].x() - grid_.origin_m.x()) / s - 0.5)));
        const int c1 = std::min(grid_.cols - 1, static_cast<int>(std::ceil((hits[1].x() - grid_.origin_m.x()) / s - 0.5)) - 1);
        for (int col = c0; col <= c1; ++col) {
          const double xc = grid_.origin_m.x() + (col + 0.5) * s;
          const double z = hits[0].z() + (hits[1].z() - hits[0].z()) * ((xc - hits[0].x()) / (hits[1].x() - hits[0].x()));
          const std::size_t i = grid_.Index(col, row);
          if (z > 0.5 * (lo_[i] + hi_[i])) parity[i] ^= 1;
        }
      }
    }
    for (std::size_t i = 0; i < parity.size(); ++i) grid_.occupied[i] |= parity[i];
  }

  /// Every edge shared by exactly two triangles, vertices compared by position (assimp does not
  /// weld). Cached per mesh: 342 tree instances share two meshes.
  bool IsClosed(const TriangleMesh& mesh) {
    if (auto it = closed_.find(&mesh); it != closed_.end()) return it->second;
    std::map<std::array<float, 3>, int> id;
    std::vector<int> welded(mesh.vertices_m.size());
    for (std::size_t k = 0; k < welded.size(); ++k) {
      const Eigen::Vector3f& p = mesh.vertices_m[k];
      welded[k] = id.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(id.size())).first->second;
    }
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : mesh.triangles) {
      for (int e = 0; e < 3; ++e) {
        const int a = welded[t[e]], b = welded[t[(e + 1) % 3]];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
    }
    const bool closed = std::all_of(edges.begin(), edges.end(), [](const auto& kv) { return kv.second == 2; });
    closed_[&mesh] = closed;
    return closed;
  }

  OccupancyGrid2 Take() { return std::move(grid_); }

 private:
  /// Cells overlapping an x-y box, clamped to the grid; false when none.
  bool CellRange(double xmin, double xmax, double ymin, double ymax, int& c0, int& c1, int& r0, int& r1) const {
    const double s = grid_.cell_size_m;
    c0 = std::max(0, static_cast<int>(std::floor((xmin - grid_.origin_m.x()) / s)));
    r0 = std::max(0, static_cast<int>(std::floor((ymin - grid_.origin_m.y()) / s)));
    c1 = std::min(grid_.cols - 1, static_cast<int>(std::floor((xmax - grid_.origin_m.x()) / s)));
    r1 = std::min(grid_.rows - 1, static_cast<int>(std::floor((ymax - grid_.origin_m.y()) / s)));
    return c0 <= c1 && r0 <= r1;
  }

  /// World-frame vertices of an instance; false (and nothing done) when the instance's box misses
  /// the grid or the z range [zlo, zhi], so far-away instances cost 8 corner transforms only.
  bool Transform(const MeshInstance& instance, double zlo, double zhi, std::vector<Vec3>& p_world) const {
    const TriangleMesh& mesh = *instance.mesh;
    Eigen::AlignedBox3d local;
    for (const Eigen::Vector3f& v : mesh.vertices_m) local.extend(v.cast<double>().cwiseProduct(instance.scale));
    Eigen::AlignedBox3d world_box;
    for (int k = 0; k < 8; ++k) world_box.extend(instance.T_world_mesh * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
    int c0, c1, r0, r1;
    if (world_box.max().z() < zlo || world_box.min().z() > zhi ||
        !CellRange(world_box.min().x(), world_box.max().x(), world_box.min().y(), world_box.max().y(), c0, c1, r0, r1)) {
      return false;
    }
    p_world.resize(mesh.vertices_m.size());
    for (std::size_t k = 0; k < p_world.size(); ++k) {
      p_world[k] = instance.T_world_mesh * mesh.vertices_m[k].cast<double>().cwiseProduct(instance.scale);
    }
    return true;
  }

  /// How far above the terrain a mesh surface may lie and still be floor rather than obstacle.
  static constexpr double kMaxFloorRise_m = 0.6;

  const GroundTruthOptions& options_;
  OccupancyGrid2 grid_;
  std::vector<double> terrain_, ground_, lo_, hi_;
  std::vector<Vec3> row_, cell_, clipped_;
  std::map<const TriangleMesh*, bool> closed_;
  double band_min_ = std::numeric_limits<double>::infinity();
  double band_max_ = -std::numeric_limits<double>::infinity();
};

std::string Format(const Vec2& p) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

std::string PointName(int index) { return index == 0 ? "the start" : "goal " + std::to_string(index); }

}  // namespace

/// Above this many cells the ground truth prints a note that it is working (about 3 s here).
constexpr double kLargeGroundTruthCells = 1e7;

OccupancyGrid2 RasterizeObstacles(const WorldSpec& world, const GroundTruthOptions& options,
                                  const std::optional<Bounds2>& window) {
  if (!(options.cell_size_m > 0.0)) throw InputError("ground truth: cell_size_m must be positive");
  const Vec2 cells = window.value_or(world.bounds).Size() / options.cell_size_m;
  if (cells.x() * cells.y() > 1e8) {  // ~1 GB of search state
    std::ostringstream os;
    os << "ground truth: a " << options.cell_size_m << " m grid over " << world.bounds.Size().x() << " x "
       << world.bounds.Size().y() << " m has " << cells.x() * cells.y() << " cells (limit 1e8); use a larger grid cell";
    throw InputError(os.str());
  }
  if (cells.x() * cells.y() > kLargeGroundTruthCells) {
    // Legitimate but slow (a 2 km square: ~30 s and 3 GB on a 2-core VM): say so rather than
    // leave the user guessing whether fpas hangs.
    std::fprintf(stderr, "fpas: note: the ground truth's %g m grid over %.0f x %.0f m has %.3g cells; this takes a while\n",
                 options.cell_size_m, window.value_or(world.bounds).Size().x(), window.value_or(world.bounds).Size().y(),
                 cells.x() * cells.y());
  }
  BandRasterizer raster(world, options, window.value_or(world.bounds));
  if (!world.meshes.empty()) {
    for (const MeshInstance& mesh : world.meshes) raster.RaiseGround(mesh);
    raster.ComputeBands();
  }
  for (const BoxObstacle& box : world.boxes) raster.Box(box);
  for (const CylinderObstacle& cyl : world.cylinders) raster.Cylinder(cyl);
  for (const MeshInstance& mesh : world.meshes) raster.Mesh(mesh);
  return raster.Take();
}

GroundTruth ComputeGroundTruth(const WorldSpec& world, const GroundTruthOptions& options) {
  GroundTruth truth;
  truth.obstacles = RasterizeObstacles(world, options);
  truth.inflated = Inflate(truth.obstacles, options.inflation_radius_m);
  std::vector<Vec2> points = {world.start.position_m};
  points.insert(points.end(), world.goals.begin(), world.goals.end());
  for (std::size_t k = 1; k < points.size(); ++k) {
    GoalLeg leg;
    leg.goal_index = static_cast<int>(k);
    leg.from = points[k - 1];
    leg.to = points[k];
    for (std::size_t e : {k - 1, k}) {
      if (!leg.problem.empty()) break;
      const std::string who = PointName(static_cast<int>(e)) + " " + Format(points[e]);
      if (truth.obstacles.BlockedAt(points[e])) {
        leg.problem = who + " lies inside an obstacle or outside the bounds";
      } else if (truth.inflated.BlockedAt(points[e])) {
        std::ostringstream os;
        os << who << " is closer than the vehicle radius (" << options.inflation_radius_m << " m) to an obstacle";
        leg.problem = os.str();
      }
    }
    if (leg.problem.empty()) {
      leg.optimum = ShortestPath(truth.inflated, leg.from, leg.to);
      if (!leg.optimum.reachable) {
        leg.problem = PointName(leg.goal_index) + " " + Format(leg.to) + " cannot be reached from " +
                      PointName(leg.goal_index - 1) + " even with full knowledge of the world";
      }
    }
    if (leg.optimum.reachable) {
      truth.total_length_m += leg.optimum.length_m;
    } else {
      truth.all_reachable = false;
    }
    truth.legs.push_back(std::move(leg));
  }
  return truth;
}

void CheckStartAndGoalsFree(const WorldSpec& world, const GroundTruthOptions& options) {
  std::vector<Vec2> points = {world.start.position_m};
  points.insert(points.end(), world.goals.begin(), world.goals.end());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2& p = points[k];
    if (!world.bounds.Contains(p)) {
      throw InputError("world '" + world.name + "': " + PointName(static_cast<int>(k)) + " " + Format(p) +
                       " lies outside the bounds");
    }
    const Vec2 half = Vec2::Constant(options.cell_size_m);
    const OccupancyGrid2 local = RasterizeObstacles(world, options, Bounds2{p - half, p + half});
    if (local.BlockedAt(p)) {
      throw InputError("world '" + world.name + "': " + PointName(static_cast<int>(k)) + " " + Format(p) +
                       " lies inside an obstacle");
    }
  }
}

namespace {

/// The window BodyClearance rasterizes, at 2 cm (the disc rule's 0.2 m cells would misjudge a body
/// by up to a cell), covering the body at every heading.
OccupancyGrid2 BodyWindow(const WorldSpec& world, const Vec2& p, const BodyRectangle& body, const GroundTruthOptions& options,
                          double search_m) {
  GroundTruthOptions fine = options;
  fine.cell_size_m = 0.02;
  const double reach_m = std::hypot(body.half_length_m, body.half_width_m) + search_m;
  return RasterizeObstacles(world, fine, Bounds2{p - Vec2::Constant(reach_m), p + Vec2::Constant(reach_m)});
}

double ClearanceOn(const OccupancyGrid2& local, const Vec2& p, double yaw_rad, const BodyRectangle& body, double search_m) {
  const Eigen::Rotation2Dd to_body(-yaw_rad);
  double clearance_m = search_m;
  for (int row = 0; row < local.rows; ++row) {
    for (int col = 0; col < local.cols; ++col) {
      if (!local.Occupied(col, row)) continue;
      // Signed distance from the cell's centre to the rectangle, less half the cell's diagonal
      // (the geometry may lie anywhere in the cell).
      const Vec2 q = to_body * (local.CellCenter(col, row) - p);
      const Vec2 d(std::abs(q.x()) - body.half_length_m, std::abs(q.y()) - body.half_width_m);
      const double signed_m = d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0) - 0.5 * std::sqrt(2.0) * local.cell_size_m;
      clearance_m = std::min(clearance_m, signed_m);
    }
  }
  return clearance_m;
}

}  // namespace

double BodyClearance(const WorldSpec& world, const Vec2& p, double yaw_rad, const BodyRectangle& body,
                     const GroundTruthOptions& options, double search_m) {
  return ClearanceOn(BodyWindow(world, p, body, options, search_m), p, yaw_rad, body, search_m);
}

void CheckBodyFits(const WorldSpec& world, const BodyRectangle& body, const GroundTruthOptions& options) {
  auto size = [&] {
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << 2.0 * body.half_length_m << " x " << 2.0 * body.half_width_m << " m";
    return os.str();
  };
  constexpr double kSearch_m = 0.5;
  const double start_m = BodyClearance(world, world.start.position_m, world.start.yaw_rad, body, options, kSearch_m);
  if (start_m < 0.0) {
    std::ostringstream os;
    os << "world '" << world.name << "': at the start " << Format(world.start.position_m) << ", heading " << std::setprecision(3)
       << world.start.yaw_rad << " rad, the vehicle's " << size() << " body overlaps an obstacle by " << std::fixed
       << std::setprecision(2) << -start_m << " m; move the start or turn it";
    throw InputError(os.str());
  }
  for (std::size_t k = 0; k < world.goals.size(); ++k) {
    const OccupancyGrid2 local = BodyWindow(world, world.goals[k], body, options, kSearch_m);
    double best_m = -std::numeric_limits<double>::infinity();
    for (int step = 0; step < 18 && best_m < 0.0; ++step) {  // 0..170 deg: the body is symmetric
      best_m = std::max(best_m, ClearanceOn(local, world.goals[k], step * kPi / 18.0, body, kSearch_m));
    }
    if (best_m < 0.0) {
      std::ostringstream os;
      os << "world '" << world.name << "': at goal " << k + 1 << " " << Format(world.goals[k]) << " the vehicle's " << size()
         << " body overlaps an obstacle at every heading (by at least " << std::fixed << std::setprecision(2) << -best_m
         << " m); no footprint fits there";
      throw InputError(os.str());
    }
  }
}

}  // namespace fpas::worlds

namespace fpas::worlds {

Vec2 NearestFreePoint(const WorldSpec& world, const Vec2& wanted, const GroundTruthOptions& options, bool prefer_enclosed) {
  // The full-resolution grid: a coarser one would under-inflate (inflation counts whole cells).
  const OccupancyGrid2 grid = Inflate(RasterizeObstacles(world, options), options.inflation_radius_m);
  // Label the 4-connected free regions; remember which touch the grid's edge and their sizes.
  std::vector<int> label(grid.occupied.size(), -1);
  std::vector<std::size_t> size;
  std::vector<bool> touches_edge;
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      if (grid.Occupied(col, row) || label[grid.Index(col, row)] >= 0) continue;
      const int id = static_cast<int>(size.size());
      size.push_back(0);
      touches_edge.push_back(false);
      std::vector<std::pair<int, int>> stack = {{col, row}};
      label[grid.Index(col, row)] = id;
      while (!stack.empty()) {
        const auto [c, r] = stack.back();
        stack.pop_back();
        ++size[id];
        if (c == 0 || r == 0 || c == grid.cols - 1 || r == grid.rows - 1) touches_edge[id] = true;
        for (const auto& [dc, dr] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
          const int nc = c + dc, nr = r + dr;
          if (!grid.InGrid(nc, nr) || grid.Occupied(nc, nr) || label[grid.Index(nc, nr)] >= 0) continue;
          label[grid.Index(nc, nr)] = id;
          stack.emplace_back(nc, nr);
        }
      }
    }
  }
  int wanted_region = -1;  // -1: any free cell
  if (prefer_enclosed) {
    for (std::size_t id = 0; id < size.size(); ++id) {
      if (!touches_edge[id] && (wanted_region < 0 || size[id] > size[static_cast<std::size_t>(wanted_region)])) {
        wanted_region = static_cast<int>(id);
      }
    }
  }
  if (const auto cell = grid.CellOf(wanted); cell && !grid.Occupied(cell->first, cell->second) &&
                                             (wanted_region < 0 || label[grid.Index(cell->first, cell->second)] == wanted_region)) {
    return wanted;
  }
  double best = std::numeric_limits<double>::infinity();
  Vec2 result = wanted;
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const int id = label[grid.Index(col, row)];
      if (id < 0 || (wanted_region >= 0 && id != wanted_region)) continue;
      const double d = (grid.CellCenter(col, row) - wanted).squaredNorm();
      if (d < best) best = d, result = grid.CellCenter(col, row);
    }
  }
  return result;
}

}  // namespace fpas::worlds
