#include "fpas/sim/lidar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "fpas/common/error.h"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

namespace fpas::sim {

namespace {
constexpr int kRaysPerBlock = 64;
/// Azimuth bins of the per-scan culling (0.5 deg). An object is listed in every bin its bounding
/// box covers, widened by one bin each way, so rounding in (the approximate) atan2 can never drop one.
constexpr int kAzimuthBins = 720;
/// Bounding boxes are widened by this much (m) against rounding in the slab test, and a box is
/// skipped only when it starts this much beyond the closest hit.
constexpr double kBoxSlack_m = 0.01;
/// Meshes with more triangles than this are cut into chunks of at most this many for the LiDAR
/// (a tree's trunk and crown get boxes of their own), each with its own walk tree over the same
/// vertices in the same frame: Bullet's per-triangle ray test sees exactly the same numbers.
/// 512 rather than 128 since the walk stops at the closest hit (docs/performance.md).
constexpr std::size_t kChunkTriangles = 512;

/// Cuts triangles [first, last) in half at the median centroid along the longest axis of their
/// centroids' extent until each piece has at most kChunkTriangles; appends the pieces.
void SplitTriangles(const worlds::TriangleMesh& mesh, std::vector<std::array<std::int32_t, 3>>::iterator first,
                    std::vector<std::array<std::int32_t, 3>>::iterator last,
                    std::vector<std::vector<std::array<std::int32_t, 3>>>& chunks) {
  const auto count = static_cast<std::size_t>(last - first);
  if (count <= kChunkTriangles) {
    chunks.emplace_back(first, last);
    return;
  }
  auto centroid = [&](const std::array<std::int32_t, 3>& t) {
    return (mesh.vertices_m[static_cast<std::size_t>(t[0])] + mesh.vertices_m[static_cast<std::size_t>(t[1])] +
            mesh.vertices_m[static_cast<std::size_t>(t[2])]) / 3.0f;
  };
  Eigen::AlignedBox3f box;
  for (auto it = first; it != last; ++it) box.extend(centroid(*it));
  int axis = 0;
  box.sizes().maxCoeff(&axis);
  const auto middle = first + static_cast<std::ptrdiff_t>(count / 2);
  std::nth_element(first, middle, last, [&](const auto& a, const auto& b) {
    const float ca = centroid(a)[axis], cb = centroid(b)[axis];
    return ca < cb || (ca == cb && a < b);
  });
  SplitTriangles(mesh, first, middle, chunks);
  SplitTriangles(mesh, middle, last, chunks);
}

/// A chunk's own bounding-volume tree for the ray walk, in the mesh's frame: a filter only. Bullet's
/// quantized walk (btQuantizedBvh) visits every node whose box meets the ray segment, in a fixed
/// order, one triangle per leaf; this one visits children nearest first, skips every box that
/// starts beyond the closest hit so far, and hands each triangle it reaches to Bullet's own
/// triangle test (btTriangleRaycastCallback::processTriangle) with the vertices Bullet's mesh
/// interface gives it. A box holds its triangles widened by 1 mm plus 0.1 % of their size: more
/// than the edge tolerance of Bullet's test (1e-4 of the triangle's height) and than the error of
/// the float ray the walk follows, so every triangle Bullet's test can accept is reached.
struct WalkTree {
  struct Node {
    Eigen::Vector3f lo, hi;
    std::uint32_t first = 0;  // inner: children at first, first + 1; leaf: triangles[first ...]
    std::uint32_t count = 0;  // triangles of a leaf; 0 = inner node
  };
  std::vector<Node> nodes;  // the binary tree as built; walked as wide
  /// Four children's boxes per node (SoA, one lane per child) and what they are.
  struct Wide {
    std::array<Eigen::Array4f, 3> lo, hi;
    std::array<std::uint32_t, 4> child{};  // inner: index in wide; leaf: its first triangle
    std::array<std::uint32_t, 4> count{};  // leaf: its triangles; 0: inner node or empty slot
  };
  std::vector<Wide, Eigen::aligned_allocator<Wide>> wide;
  static constexpr int kMaxSahDepth = 32;
  std::vector<std::array<btVector3, 3>> triangles;  // in leaf order, as Bullet's mesh interface gives them
  std::vector<int> triangle_index;                   // index in the chunk, as Bullet's shape info has it

  WalkTree(const worlds::TriangleMesh& mesh, const std::vector<std::array<std::int32_t, 3>>& chunk) {
    std::vector<int> order(chunk.size());
    std::vector<Eigen::AlignedBox3f> boxes(chunk.size());
    for (std::size_t t = 0; t < chunk.size(); ++t) {
      order[t] = static_cast<int>(t);
      for (std::int32_t v : chunk[t]) boxes[t].extend(mesh.vertices_m[static_cast<std::size_t>(v)]);
      // Plus a float rounding's worth at the triangle's distance from the mesh's origin (the walk's
      // ray and slab test are in float): meshes far from their origin or in small units keep it.
      const float far_m = boxes[t].min().cwiseAbs().cwiseMax(boxes[t].max().cwiseAbs()).maxCoeff();
      const float slack = 1e-3f + 1e-3f * boxes[t].sizes().maxCoeff() + 1e-6f * far_m;
      boxes[t].min().array() -= slack;
      boxes[t].max().array() += slack;
    }
    nodes.emplace_back();
    Build(0, order.begin(), order.begin(), order.end(), boxes);
    if (nodes[0].count > 0) {  // one leaf: give it a parent (never for a chunk, which is big)
      nodes.push_back(nodes[0]);
      nodes.push_back(Node{Eigen::Vector3f::Constant(1e30f), Eigen::Vector3f::Constant(1e30f), 0, 1});
      nodes[0].first = 1;
      nodes[0].count = 0;
    }
    Collapse(0);
    for (int t : order) {
      std::array<btVector3, 3> triangle;
      for (std::size_t k = 0; k < 3; ++k) {
        const Eigen::Vector3f& v = mesh.vertices_m[static_cast<std::size_t>(chunk[static_cast<std::size_t>(t)][k])];
        triangle[k] = btVector3(v.x(), v.y(), v.z());
      }
      triangles.push_back(triangle);
      triangle_index.push_back(t);
    }
  }

  static float HalfArea(const Eigen::AlignedBox3f& box) {
    const Eigen::Vector3f d = box.sizes();
    return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
  }

  /// Fills node n with triangles [first, last) of order: split where the surface area heuristic
  /// says (sweeping the triangles sorted by centroid along each axis), or a leaf.
  void Build(std::size_t n, std::vector<int>::iterator begin, std::vector<int>::iterator first, std::vector<int>::iterator last,
             const std::vector<Eigen::AlignedBox3f>& boxes, int depth = 0) {
    Eigen::AlignedBox3f box;
    for (auto it = first; it != last; ++it) box.extend(boxes[static_cast<std::size_t>(*it)]);
    nodes[n].lo = box.min();
    nodes[n].hi = box.max();
    const auto count = static_cast<std::size_t>(last - first);
    // Costs relative to one box test: a triangle test costs about two.
    constexpr float kTriangleCost = 2.0f;
    float best_cost = kTriangleCost * static_cast<float>(count);
    int best_axis = -1;
    std::size_t best_split = 0;
    std::vector<float> right_area(count);
    // Deep down (never on real meshes) a median split keeps the walk's stack bounded.
    const bool median = depth >= kMaxSahDepth;
    for (int axis = 0; axis < 3 && count > 1; ++axis) {
      std::sort(first, last, [&](int a, int b) {
        const float ca = boxes[static_cast<std::size_t>(a)].center()[axis], cb = boxes[static_cast<std::size_t>(b)].center()[axis];
        return ca < cb || (ca == cb && a < b);
      });
      Eigen::AlignedBox3f right;
      for (std::size_t i = count; i-- > 1;) {
        right.extend(boxes[static_cast<std::size_t>(first[static_cast<std::ptrdiff_t>(i)])]);
        right_area[i] = HalfArea(right);
      }
      Eigen::AlignedBox3f left;
      for (std::size_t i = 1; i < count; ++i) {
        left.extend(boxes[static_cast<std::size_t>(first[static_cast<std::ptrdiff_t>(i - 1)])]);
        const float cost = 2.0f + kTriangleCost * (HalfArea(left) * static_cast<float>(i) + right_area[i] * static_cast<float>(count - i)) /
                                       std::max(HalfArea(box), 1e-12f);
        if (median ? i == count / 2 && (best_axis < 0 || box.sizes()[axis] > box.sizes()[best_axis]) : cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_split = i;
        }
      }
    }
    if (best_axis < 0) {
      nodes[n].first = static_cast<std::uint32_t>(first - begin);
      nodes[n].count = static_cast<std::uint32_t>(count);
      return;
    }
    std::sort(first, last, [&](int a, int b) {
      const float ca = boxes[static_cast<std::size_t>(a)].center()[best_axis], cb = boxes[static_cast<std::size_t>(b)].center()[best_axis];
      return ca < cb || (ca == cb && a < b);
    });
    const auto middle = first + static_cast<std::ptrdiff_t>(best_split);
    const std::size_t child = nodes.size();
    nodes[n].first = static_cast<std::uint32_t>(child);
    nodes.emplace_back();
    nodes.emplace_back();
    Build(child, begin, first, middle, boxes, depth + 1);
    Build(child + 1, begin, middle, last, boxes, depth + 1);
  }

  /// The binary tree with each node's children and grandchildren pulled up into one node of up
  /// to four (the child with the largest box opened first): half the steps of a walk, and four
  /// boxes tested at once.
  std::uint32_t Collapse(std::uint32_t n) {
    std::vector<std::uint32_t> children = {nodes[n].first, nodes[n].first + 1};
    while (children.size() < 4) {
      int open = -1;
      float open_area = -1.0f;
      for (std::size_t c = 0; c < children.size(); ++c) {
        const Node& child = nodes[children[c]];
        const float area = HalfArea(Eigen::AlignedBox3f(child.lo, child.hi));
        if (child.count == 0 && area > open_area) {
          open = static_cast<int>(c);
          open_area = area;
        }
      }
      if (open < 0) break;
      const std::uint32_t opened = children[static_cast<std::size_t>(open)];
      children[static_cast<std::size_t>(open)] = nodes[opened].first;
      children.push_back(nodes[opened].first + 1);
    }
    const auto index = static_cast<std::uint32_t>(wide.size());
    wide.emplace_back();
    for (std::size_t c = 0; c < 4; ++c) {
      for (int a = 0; a < 3; ++a) {  // an empty slot: a far point no ray reaches
        wide[index].lo[a][static_cast<Eigen::Index>(c)] = c < children.size() ? nodes[children[c]].lo[a] : 1e30f;
        wide[index].hi[a][static_cast<Eigen::Index>(c)] = c < children.size() ? nodes[children[c]].hi[a] : 1e30f;
      }
    }
    for (std::size_t c = 0; c < children.size(); ++c) {
      const Node& child = nodes[children[c]];
      if (child.count > 0) {
        wide[index].child[c] = child.first;
        wide[index].count[c] = child.count;
      } else {
        const std::uint32_t inner = Collapse(children[c]);
        wide[index].child[c] = inner;
        wide[index].count[c] = 0;
      }
    }
    return index;
  }

  /// Walks the ray from + t (to - from), t in [0, limit], nearest boxes first: each leaf's
  /// triangles [first, first + count) go to test(first, count), which returns the closest hit
  /// fraction so far (the new limit).
  template <class Test>
  void Walk(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float limit, Test&& test) const {
    const Eigen::Vector3f direction = to - from;
    std::array<Eigen::Array4f, 3> inverse, from_times_inverse;
    // A zero component: a huge factor keeps the slab test right (a box the ray lies within in
    // that axis spans t 0 .. huge; one it lies outside, none).
    for (int a = 0; a < 3; ++a) {
      inverse[static_cast<std::size_t>(a)] = Eigen::Array4f::Constant(std::abs(direction[a]) < 1e-30f ? 1e30f : 1.0f / direction[a]);
      from_times_inverse[static_cast<std::size_t>(a)] = inverse[static_cast<std::size_t>(a)] * from[a];
    }
    struct Entry {
      std::uint32_t node;
      std::uint32_t count;  // > 0: a leaf
      float t_enter;
    };
    // Not zeroed: a walk is short. At most three entries per level (kMaxSahDepth + the median
    // levels below it: far fewer than 64 levels).
    Entry stack[192];
    std::size_t top = 0;
    stack[top++] = {0, 0, 0.0f};
    while (top > 0) {
      const Entry entry = stack[--top];
      if (entry.t_enter > limit) continue;  // the closest hit moved in front of it
      if (entry.count > 0) {
        limit = test(entry.node, entry.count);
        continue;
      }
      const Wide& node = wide[entry.node];
      Eigen::Array4f t0 = Eigen::Array4f::Zero(), t1 = Eigen::Array4f::Constant(limit);
      for (std::size_t a = 0; a < 3; ++a) {
        const Eigen::Array4f ta = node.lo[a] * inverse[a] - from_times_inverse[a];
        const Eigen::Array4f tb = node.hi[a] * inverse[a] - from_times_inverse[a];
        t0 = t0.max(ta.min(tb));
        t1 = t1.min(ta.max(tb));
      }
      // The children the ray meets, farthest pushed first.
      std::array<std::pair<float, int>, 4> hit;
      int hits = 0;
      for (int c = 0; c < 4; ++c) {
        if (t0[c] <= t1[c]) hit[static_cast<std::size_t>(hits++)] = {t0[c], c};
      }
      for (int a = 1; a < hits; ++a) {
        for (int b = a; b > 0 && hit[static_cast<std::size_t>(b)].first > hit[static_cast<std::size_t>(b - 1)].first; --b) {
          std::swap(hit[static_cast<std::size_t>(b)], hit[static_cast<std::size_t>(b - 1)]);
        }
      }
      // Never on a tree built here (at most ~124 entries); a wrong bound must fail loudly.
      if (top + static_cast<std::size_t>(hits) > std::size(stack)) throw std::logic_error("LiDAR walk: stack bound exceeded");
      for (int h = 0; h < hits; ++h) {
        const auto c = static_cast<std::size_t>(hit[static_cast<std::size_t>(h)].second);
        stack[top++] = {node.child[c], node.count[c], hit[static_cast<std::size_t>(h)].first};
      }
    }
  }
};

int WrapBin(int bin) { return ((bin % kAzimuthBins) + kAzimuthBins) % kAzimuthBins; }
/// atan2(y, x) to within 2e-6 rad (a polynomial for atan on [0, 1]): for a ray's bin, where the
/// objects' widening by one bin (8.7e-3 rad) absorbs far more; libm's atan2 was 4 % of a scan.
double ApproxAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay);
  if (big == 0.0) return 0.0;
  const double a = std::min(ax, ay) / big, s = a * a;
  double r = a * (0.99997726 + s * (-0.33262347 + s * (0.19354346 + s * (-0.11643287 + s * (0.05265332 + s * -0.01172120)))));
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0.0) r = kPi - r;
  return y < 0.0 ? -r : r;
}
int AzimuthBin(double azimuth_rad) {
  return WrapBin(static_cast<int>(std::floor(azimuth_rad * (kAzimuthBins / (2.0 * kPi)))));
}
/// Bullet's own callback of btCollisionWorld::rayTestSingleInternal for triangle meshes (its
/// BridgeTriangleRaycastCallback): a hit goes to the ray's result callback with its normal in
/// world space.
class BridgeToResult : public btTriangleRaycastCallback {
 public:
  BridgeToResult(const btVector3& from, const btVector3& to, btCollisionWorld::RayResultCallback& result,
                 const btCollisionObject& object)
      : btTriangleRaycastCallback(from, to, result.m_flags), result_(result), object_(object) {}
  btScalar reportHit(const btVector3& hit_normal_local, btScalar hit_fraction, int part_id, int triangle_index) override {
    btCollisionWorld::LocalShapeInfo shape_info;
    shape_info.m_shapePart = part_id;
    shape_info.m_triangleIndex = triangle_index;
    const btVector3 hit_normal_world = object_.getWorldTransform().getBasis() * hit_normal_local;
    btCollisionWorld::LocalRayResult ray_result(&object_, &shape_info, hit_normal_world, hit_fraction);
    return result_.addSingleResult(ray_result, /*normalInWorldSpace=*/true);
  }

 private:
  btCollisionWorld::RayResultCallback& result_;
  const btCollisionObject& object_;
};

/// The ray from -> to in the frame of a (scaled) BVH triangle mesh object, computed as
/// btCollisionWorld::rayTestSingle computes it (scaled meshes: divided by the scale), and the
/// BVH shape; null for any other shape.
const btBvhTriangleMeshShape* LocalRay(const btVector3& from, const btVector3& to, const btCollisionObject& object,
                                       btVector3& from_local, btVector3& to_local, btVector3* scale_out = nullptr) {
  const btCollisionShape* shape = object.getCollisionShape();
  const btTransform world_to_object = object.getWorldTransform().inverse();
  from_local = world_to_object * from;
  to_local = world_to_object * to;
  if (shape->getShapeType() == TRIANGLE_MESH_SHAPE_PROXYTYPE) {
    if (scale_out != nullptr) *scale_out = btVector3(1, 1, 1);
    return static_cast<const btBvhTriangleMeshShape*>(shape);
  }
  if (shape->getShapeType() == SCALED_TRIANGLE_MESH_SHAPE_PROXYTYPE) {
    const auto* scaled = static_cast<const btScaledBvhTriangleMeshShape*>(shape);
    const btVector3 scale = scaled->getLocalScaling();
    from_local = from_local / scale;
    to_local = to_local / scale;
    if (scale_out != nullptr) *scale_out = scale;
    return scaled->getChildShape();
  }
  return nullptr;
}

/// What btCollisionWorld::rayTestSingle does on a (scaled) BVH triangle mesh, number for number,
/// except that the BVH is walked along walk_from -> walk_to only (a part of the ray known to
/// hold every hit that can still count): the triangle tests get the whole ray, so they compute
/// the same fractions. false (nothing done) for any other shape.
bool RayTestMesh(const btVector3& from, const btVector3& to, const btVector3& walk_from, const btVector3& walk_to,
                 const btCollisionObject& object, btCollisionWorld::RayResultCallback& result) {
  btVector3 from_local, to_local, scale;
  const btBvhTriangleMeshShape* mesh = LocalRay(from, to, object, from_local, to_local, &scale);
  if (mesh == nullptr) return false;
  const btTransform world_to_object = object.getWorldTransform().inverse();
  const btVector3 walk_from_local = (world_to_object * walk_from) / scale, walk_to_local = (world_to_object * walk_to) / scale;
  BridgeToResult bridge(from_local, to_local, result, object);
  bridge.m_hitFraction = result.m_closestHitFraction;
  // Bullet casts the constness away too: a ray walk only reads the BVH.
  const_cast<btBvhTriangleMeshShape*>(mesh)->performRaycast(&bridge, walk_from_local, walk_to_local);
  return true;
}

/// The same on a chunk with a walk tree: the tree is walked (in float, along the ray mapped by
/// frame, the object's world-to-mesh map) instead of Bullet's BVH, and Bullet's triangle test
/// gets the ray exactly as rayTestSingle computes it, from the first leaf on.
void RayTestChunk(const btVector3& from, const btVector3& to, const btCollisionObject& object, const WalkTree& tree,
                  const Eigen::Affine3f& frame, btCollisionWorld::RayResultCallback& result) {
  std::optional<BridgeToResult> bridge;
  const Eigen::Vector3f from_f = frame * Eigen::Vector3f(from.x(), from.y(), from.z());
  const Eigen::Vector3f to_f = frame * Eigen::Vector3f(to.x(), to.y(), to.z());
  tree.Walk(from_f, to_f, result.m_closestHitFraction, [&](std::uint32_t first, std::uint32_t count) {
    if (!bridge) {
      btVector3 from_local, to_local;
      LocalRay(from, to, object, from_local, to_local);
      bridge.emplace(from_local, to_local, result, object);
      bridge->m_hitFraction = result.m_closestHitFraction;
    }
    for (std::uint32_t t = first; t < first + count; ++t) {
      bridge->processTriangle(const_cast<btVector3*>(tree.triangles[t].data()), 0, tree.triangle_index[t]);
    }
    return bridge->m_hitFraction;
  });
}

}  // namespace

/// The LiDAR's own ray-test shapes: each big mesh cut into chunks (one walk tree each, shared by
/// all the mesh's instances), small ones as the physics has them.
struct RayCastLidar::Chunks {
  struct Piece {
    std::vector<std::array<std::int32_t, 3>> triangles;
    std::unique_ptr<btTriangleIndexVertexArray> interface;
    std::unique_ptr<btBvhTriangleMeshShape> bvh;  // without Bullet's BVH: the walk tree stands in for it
    std::unique_ptr<WalkTree> walk;
  };
  std::map<const worlds::TriangleMesh*, std::vector<std::unique_ptr<Piece>>> pieces;
  std::vector<std::shared_ptr<const worlds::TriangleMesh>> meshes;  // kept alive: used in place
  std::vector<std::unique_ptr<btCollisionShape>> scaled;
  std::vector<const WalkTree*> walk_of_object;  // per LiDAR object; null: Bullet's own walk
  std::vector<Eigen::Affine3f> frame_of_object;  // per LiDAR object: world to mesh frame (divided by the scale)
};

struct RayCastLidar::RayWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionObject>> objects;

  ~RayWorld() {
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }
};

/// A box a ray crosses: where it enters, and which object.
struct RayCastLidar::Candidate {
  double enter_m;
  double exit_m;
  std::uint32_t object;
  bool operator<(const Candidate& o) const { return enter_m < o.enter_m || (enter_m == o.enter_m && object < o.object); }
};

/// Per scan: the objects within range of the sensor, listed by the azimuth bins they cover
/// (compressed rows: bin b's objects are objects[start[b] .. start[b + 1])), plus those around
/// the sensor (the terrain, an enclosing mesh) that every ray tests.
struct RayCastLidar::Culling {
  std::vector<Eigen::AlignedBox3d> boxes;  // per object, widened by kBoxSlack_m
  std::vector<std::uint32_t> everywhere;
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> objects;
  /// The boxes of objects[j], relative to the sensor, as floats (lo x y z, hi x y z): the rays
  /// of a bin read them in a row.
  std::array<std::vector<float>, 6> bounds;
  std::vector<std::pair<int, int>> spans;  // per object: first bin, bin count (0 = culled or everywhere)
};

void ValidateLidarOptions(const LidarOptions& o) {
  auto fail = [](const std::string& field, double value, const std::string& why) {
    throw InputError("lidar option '" + field + "' = " + std::to_string(value) + ": " + why);
  };
  if (o.rings < 1) fail("rings", o.rings, "must be at least 1");
  if (o.azimuth_samples < 1) fail("azimuth_samples", o.azimuth_samples, "must be at least 1");
  if (!(o.highest_elevation_deg >= o.lowest_elevation_deg) || std::abs(o.lowest_elevation_deg) > 90.0 ||
      std::abs(o.highest_elevation_deg) > 90.0) {
    fail("highest_elevation_deg", o.highest_elevation_deg, "elevations must lie in [-90, 90] with highest >= lowest");
  }
  if (o.rings > 1 && o.highest_elevation_deg == o.lowest_elevation_deg) {
    fail("rings", o.rings, "several rings need distinct lowest and highest elevations");
  }
  if (!(o.max_range_m > 0.0) || !std::isfinite(o.max_range_m)) fail("max_range_m", o.max_range_m, "must be positive");
  if (!(o.min_range_m >= 0.0) || !(o.min_range_m < o.max_range_m)) {
    fail("min_range_m", o.min_range_m, "must be in [0, max_range_m)");
  }
  if (!(o.rate_hz > 0.0) || !std::isfinite(o.rate_hz)) fail("rate_hz", o.rate_hz, "must be positive");
  if (!(o.range_noise_stddev_m >= 0.0) || !std::isfinite(o.range_noise_stddev_m)) {
    fail("range_noise_stddev_m", o.range_noise_stddev_m, "must be >= 0");
  }
  if (o.threads < 1 || o.threads > 64) fail("threads", o.threads, "must be in [1, 64]");
}

RayCastLidar::RayCastLidar(const StaticGeometry& geometry, const LidarOptions& options)
    : options_(options), geometry_(geometry), noise_rng_(options.noise_seed) {
  ValidateLidarOptions(options_);
  directions_sensor_.reserve(static_cast<std::size_t>(options_.RaysPerScan()));
  for (int ring = 0; ring < options_.rings; ++ring) {
    const double elevation_deg =
        options_.rings == 1
            ? options_.lowest_elevation_deg
            : options_.lowest_elevation_deg +
                  (options_.highest_elevation_deg - options_.lowest_elevation_deg) * ring / (options_.rings - 1);
    const double elevation = DegToRad(elevation_deg);
    for (int sample = 0; sample < options_.azimuth_samples; ++sample) {
      const double azimuth = 2.0 * kPi * sample / options_.azimuth_samples;
      directions_sensor_.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                      std::sin(elevation));
    }
  }
  chunks_ = std::make_unique<Chunks>();
  for (std::size_t part = 0; part < geometry.PartCount(); ++part) {
    const StaticGeometry::PartMesh m = geometry.Mesh(part);
    std::vector<const btCollisionShape*> shapes;
    std::vector<const WalkTree*> walks;
    if (m.mesh->triangles.size() <= kChunkTriangles) {
      shapes.push_back(m.shape);
      walks.push_back(nullptr);
    } else {
      auto& pieces = chunks_->pieces[m.mesh.get()];
      if (pieces.empty()) {
        chunks_->meshes.push_back(m.mesh);
        std::vector<std::array<std::int32_t, 3>> triangles = m.mesh->triangles;
        std::vector<std::vector<std::array<std::int32_t, 3>>> split;
        SplitTriangles(*m.mesh, triangles.begin(), triangles.end(), split);
        for (auto& triangles_of_piece : split) {
          auto piece = std::make_unique<Chunks::Piece>();
          piece->triangles = std::move(triangles_of_piece);
          piece->interface = std::make_unique<btTriangleIndexVertexArray>(
              static_cast<int>(piece->triangles.size()), piece->triangles.front().data(), static_cast<int>(3 * sizeof(int)),
              static_cast<int>(m.mesh->vertices_m.size()), const_cast<btScalar*>(m.mesh->vertices_m.front().data()),
              static_cast<int>(sizeof(Eigen::Vector3f)));
          piece->bvh = std::make_unique<btBvhTriangleMeshShape>(piece->interface.get(), true, /*buildBvh=*/false);
          piece->walk = std::make_unique<WalkTree>(*m.mesh, piece->triangles);
          pieces.push_back(std::move(piece));
        }
      }
      for (const auto& piece : pieces) {
        walks.push_back(piece->walk.get());
        if (m.scale.isOnes()) {
          shapes.push_back(piece->bvh.get());
        } else {
          chunks_->scaled.push_back(std::make_unique<btScaledBvhTriangleMeshShape>(piece->bvh.get(), ToBt(m.scale)));
          shapes.push_back(chunks_->scaled.back().get());
        }
      }
    }
    chunks_->walk_of_object.insert(chunks_->walk_of_object.end(), walks.begin(), walks.end());
    Eigen::Isometry3d T_world_part = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) T_world_part.linear()(r, col) = m.T_world_part.getBasis()[r][col];
      T_world_part.translation()[r] = m.T_world_part.getOrigin()[r];
    }
    const Eigen::Affine3d frame = Eigen::Scaling(m.scale.cwiseInverse()) * T_world_part.inverse();
    chunks_->frame_of_object.insert(chunks_->frame_of_object.end(), shapes.size(), frame.cast<float>());
    for (const btCollisionShape* shape : shapes) {
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(const_cast<btCollisionShape*>(shape));  // ray tests only read it
      object->setWorldTransform(m.T_world_part);
      object->setUserIndex2(static_cast<int>(part));
      objects_.push_back(std::move(object));
    }
  }
  culling_ = std::make_unique<Culling>();
  for (const auto& object : objects_) {
    btVector3 lo, hi;
    object->getCollisionShape()->getAabb(object->getWorldTransform(), lo, hi);
    const Eigen::Vector3d slack = Eigen::Vector3d::Constant(kBoxSlack_m);
    culling_->boxes.emplace_back(ToEigen(lo) - slack, ToEigen(hi) + slack);
  }
  culling_->spans.resize(objects_.size());
}

RayCastLidar::~RayCastLidar() = default;

void RayCastLidar::BinObjects(const Eigen::Vector3d& o) {
  Culling& c = *culling_;
  c.everywhere.clear();
  std::vector<std::uint32_t> count(kAzimuthBins + 1, 0);
  for (std::size_t k = 0; k < c.boxes.size(); ++k) {
    const Eigen::AlignedBox3d& box = c.boxes[k];
    c.spans[k] = {0, 0};
    if (box.exteriorDistance(o) > options_.max_range_m) continue;  // no ray reaches it
    const Eigen::Vector2d lo = box.min().head<2>(), hi = box.max().head<2>();
    if (o.x() >= lo.x() && o.x() <= hi.x() && o.y() >= lo.y() && o.y() <= hi.y()) {
      c.everywhere.push_back(static_cast<std::uint32_t>(k));
      continue;
    }
    // The sensor is outside the box's footprint, which therefore subtends less than 180 deg:
    // the corners' azimuths, relative to the first one, bound it.
    const std::array<Eigen::Vector2d, 4> corners = {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
    const double a0 = std::atan2(corners[0].y() - o.y(), corners[0].x() - o.x());
    double d_min = 0.0, d_max = 0.0;
    for (const Eigen::Vector2d& corner : corners) {
      double d = std::atan2(corner.y() - o.y(), corner.x() - o.x()) - a0;
      if (d > kPi) d -= 2.0 * kPi;
      if (d < -kPi) d += 2.0 * kPi;
      d_min = std::min(d_min, d);
      d_max = std::max(d_max, d);
    }
    const int first = static_cast<int>(std::floor((a0 + d_min) * (kAzimuthBins / (2.0 * kPi)))) - 1;
    const int last = static_cast<int>(std::floor((a0 + d_max) * (kAzimuthBins / (2.0 * kPi)))) + 1;
    const int bins = std::min(last - first + 1, kAzimuthBins);
    c.spans[k] = {first, bins};
    for (int b = 0; b < bins; ++b) ++count[static_cast<std::size_t>(WrapBin(first + b))];
  }
  c.start.assign(kAzimuthBins + 1, 0);
  for (int b = 0; b < kAzimuthBins; ++b) c.start[b + 1] = c.start[b] + count[b];
  c.objects.resize(c.start.back());
  std::vector<std::uint32_t> fill(c.start.begin(), c.start.end() - 1);
  for (std::size_t k = 0; k < c.boxes.size(); ++k) {  // in object order: each bin's list is sorted
    for (int b = 0; b < c.spans[k].second; ++b) {
      const int bin = WrapBin(c.spans[k].first + b);
      c.objects[fill[static_cast<std::size_t>(bin)]++] = static_cast<std::uint32_t>(k);
    }
  }
  for (auto& bound : c.bounds) bound.resize(c.objects.size());
  for (std::size_t j = 0; j < c.objects.size(); ++j) {
    const Eigen::AlignedBox3d& box = c.boxes[c.objects[j]];
    for (int a = 0; a < 3; ++a) {
      c.bounds[static_cast<std::size_t>(a)][j] = static_cast<float>(box.min()[a] - o[a]);
      c.bounds[static_cast<std::size_t>(a + 3)][j] = static_cast<float>(box.max()[a] - o[a]);
    }
  }
}

void RayCastLidar::CastRange(const RayWorld* ray_world, const Eigen::Isometry3d& T_world_sensor, int first, int stride,
                             PointScan& scan, std::vector<Candidate>& candidates) const {
  const Eigen::Vector3d origin = T_world_sensor.translation();
  const Eigen::Matrix3d R = T_world_sensor.linear();
  const int count = static_cast<int>(directions_sensor_.size());
  const Culling& c = *culling_;
  for (int block = first * kRaysPerBlock; block < count; block += stride * kRaysPerBlock) {
    for (int i = block; i < std::min(block + kRaysPerBlock, count); ++i) {
      const Eigen::Vector3d direction = R * directions_sensor_[static_cast<std::size_t>(i)];
      const btVector3 from = ToBt(Vec3(origin + options_.min_range_m * direction));
      const btVector3 to = ToBt(Vec3(origin + options_.max_range_m * direction));
      btCollisionWorld::ClosestRayResultCallback callback(from, to);
      // Exact on convex shapes too (Bullet's default sub-simplex cast is ~1 cm off on cylinders).
      callback.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
      if (ray_world != nullptr) {
        ray_world->world.rayTest(from, to, callback);
      } else {
        // The boxes this ray's segment crosses, nearest first; Bullet's narrow phase on each until
        // the next box starts beyond the closest hit (the closest hit is the same whatever the
        // order, and so is its point: Bullet interpolates it from the fraction).
        candidates.clear();
        Eigen::Vector3d inverse;
        for (int a = 0; a < 3; ++a) inverse[a] = direction[a] == 0.0 ? 0.0 : 1.0 / direction[a];
        auto consider = [&](std::uint32_t k) {
          const Eigen::AlignedBox3d& box = c.boxes[k];
          double t0 = options_.min_range_m, t1 = options_.max_range_m;
          for (int a = 0; a < 3; ++a) {
            if (direction[a] == 0.0) {
              if (origin[a] < box.min()[a] || origin[a] > box.max()[a]) return;
              continue;
            }
            double ta = (box.min()[a] - origin[a]) * inverse[a], tb = (box.max()[a] - origin[a]) * inverse[a];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1) return;
          }
          candidates.push_back({t0, t1, k});
        };
        for (std::uint32_t k : c.everywhere) consider(k);
        const auto bin = static_cast<std::size_t>(AzimuthBin(ApproxAtan2(direction.y(), direction.x())));
        // The bin's boxes in float, relative to the sensor (rounding: micrometres, against the
        // boxes' 1 cm slack).
        const Eigen::Vector3f inverse_f = inverse.cast<float>().unaryExpr([](float v) { return v == 0.0f ? 1e30f : v; });
        const float min_range = static_cast<float>(options_.min_range_m), max_range = static_cast<float>(options_.max_range_m);
        for (std::uint32_t j = c.start[bin]; j < c.start[bin + 1]; ++j) {
          float t0 = min_range, t1 = max_range;
          for (std::size_t a = 0; a < 3; ++a) {
            const float ta = c.bounds[a][j] * inverse_f[static_cast<Eigen::Index>(a)];
            const float tb = c.bounds[a + 3][j] * inverse_f[static_cast<Eigen::Index>(a)];
            t0 = std::max(t0, std::min(ta, tb));
            t1 = std::min(t1, std::max(ta, tb));
          }
          if (t0 <= t1) candidates.push_back({t0, t1, c.objects[j]});
        }
        // Insertion sort: a ray has ~10 candidates, mostly in order already.
        for (std::size_t a = 1; a < candidates.size(); ++a) {
          for (std::size_t b = a; b > 0 && candidates[b] < candidates[b - 1]; --b) std::swap(candidates[b], candidates[b - 1]);
        }
        btTransform from_T = btTransform::getIdentity(), to_T = btTransform::getIdentity();
        from_T.setOrigin(from);
        to_T.setOrigin(to);
        const double length_m = options_.max_range_m - options_.min_range_m;
        for (const Candidate& candidate : candidates) {
          if (callback.hasHit() &&
              candidate.enter_m > options_.min_range_m + callback.m_closestHitFraction * length_m + kBoxSlack_m) {
            break;
          }
          btCollisionObject* object = objects_[candidate.object].get();
          // The BVH walk only needs the part of the ray inside this box and before the closest
          // hit so far (+ slack); the triangle tests keep the whole ray (see RayTestMesh).
          double walk_end_m = candidate.exit_m;
          if (callback.hasHit()) walk_end_m = std::min(walk_end_m, options_.min_range_m + callback.m_closestHitFraction * length_m);
          const Eigen::Vector3d walk_from = origin + std::max(options_.min_range_m, candidate.enter_m - kBoxSlack_m) * direction;
          const Eigen::Vector3d walk_to = origin + std::min(options_.max_range_m, walk_end_m + kBoxSlack_m) * direction;
          if (const WalkTree* tree = chunks_->walk_of_object[candidate.object]) {
            RayTestChunk(from, to, *object, *tree, chunks_->frame_of_object[candidate.object], callback);
          } else if (!RayTestMesh(from, to, ToBt(Vec3(walk_from)), ToBt(Vec3(walk_to)), *object, callback)) {
            btCollisionWorld::rayTestSingle(from_T, to_T, object, object->getCollisionShape(), object->getWorldTransform(),
                                            callback);
          }
        }
      }
      const std::size_t k = static_cast<std::size_t>(i);
      if (callback.hasHit()) {
        scan.points_world[k] =
            Eigen::Vector3f(callback.m_hitPointWorld.x(), callback.m_hitPointWorld.y(), callback.m_hitPointWorld.z());
        scan.is_return[k] = 1;
      } else {
        scan.points_world[k] = (origin + options_.max_range_m * direction).cast<float>();
        scan.is_return[k] = 0;
      }
    }
  }
}

PointScan RayCastLidar::Scan(const Eigen::Isometry3d& T_world_sensor, double stamp_s) {
  return Cast(T_world_sensor, stamp_s, /*broadphase=*/false);
}

PointScan RayCastLidar::ScanWithBroadphase(const Eigen::Isometry3d& T_world_sensor, double stamp_s) {
  while (static_cast<int>(worlds_.size()) < options_.threads) {
    auto world = std::make_unique<RayWorld>();
    geometry_.AddTo(world->world, world->objects);
    world->world.updateAabbs();
    // Objects added one by one leave an incrementally built tree; a top-down rebuild makes the
    // broadphase ray traversal about a third cheaper (callgrind).
    world->broadphase.optimize();
    worlds_.push_back(std::move(world));
  }
  return Cast(T_world_sensor, stamp_s, /*broadphase=*/true);
}

PointScan RayCastLidar::Cast(const Eigen::Isometry3d& T_world_sensor, double stamp_s, bool broadphase) {
  PointScan scan;
  scan.stamp_s = stamp_s;
  scan.origin_world = T_world_sensor.translation();
  scan.max_range_m = options_.max_range_m;
  scan.points_world.resize(directions_sensor_.size());
  scan.is_return.resize(directions_sensor_.size());
  if (!broadphase) BinObjects(scan.origin_world);

  // Interleaved blocks of rays balance the load (low rings hit the ground early, high rings fly to
  // max range) while each thread writes whole cache lines of its own.
  const int thread_count = options_.threads;
  std::vector<std::vector<Candidate>> scratch(static_cast<std::size_t>(thread_count));
  auto cast = [&](int t) {
    CastRange(broadphase ? worlds_[static_cast<std::size_t>(t)].get() : nullptr, T_world_sensor, t, thread_count, scan,
              scratch[static_cast<std::size_t>(t)]);
  };
  std::vector<std::jthread> helpers;  // joined on unwinding too, if a thread fails to start
  helpers.reserve(static_cast<std::size_t>(thread_count - 1));
  for (int t = 1; t < thread_count; ++t) helpers.emplace_back(cast, t);
  cast(0);
  for (std::jthread& helper : helpers) helper.join();

  // Noise is drawn sequentially in ray order after casting, so it does not depend on threading.
  if (options_.range_noise_stddev_m > 0.0) {
    const Eigen::Vector3f origin = scan.origin_world.cast<float>();
    for (std::size_t i = 0; i < scan.points_world.size(); ++i) {
      if (!scan.is_return[i]) continue;
      const Eigen::Vector3f offset = scan.points_world[i] - origin;
      const double range = offset.norm();
      const double noisy = std::clamp(range + noise_rng_.Normal(0.0, options_.range_noise_stddev_m),
                                      options_.min_range_m, options_.max_range_m);
      scan.points_world[i] = origin + offset * static_cast<float>(noisy / range);
    }
  }
  return scan;
}

}  // namespace fpas::sim
