#include "fpas/sim/static_geometry.h"

#include <cmath>
#include <map>

namespace fpas::sim {

// Keeps alive the arrays a btTriangleIndexVertexArray points into (meshes are used in place).
struct StaticGeometry::MeshData {
  std::shared_ptr<const worlds::TriangleMesh> mesh;
  std::unique_ptr<btTriangleIndexVertexArray> interface;
};

namespace {

// Bullet reads TriangleMesh's arrays in place.
static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(btScalar));
static_assert(sizeof(std::array<std::int32_t, 3>) == 3 * sizeof(int));

constexpr int kCylinderSides = 32;

std::unique_ptr<btTriangleIndexVertexArray> MakeInterface(int triangle_count, const int* indices, int index_stride_bytes,
                                                          int vertex_count, const btScalar* vertices,
                                                          int vertex_stride_bytes) {
  // Bullet's interface takes non-const pointers but only reads them for static BVH shapes.
  return std::make_unique<btTriangleIndexVertexArray>(
      triangle_count, const_cast<int*>(indices), index_stride_bytes, vertex_count, const_cast<btScalar*>(vertices),
      vertex_stride_bytes);
}

}  // namespace

StaticGeometry::StaticGeometry(const worlds::WorldSpec& world) {
  // Terrain: one static triangle mesh over the height grid (BVH: 3-4x faster ray tests than
  // btHeightfieldTerrainShape, see docs/simulation.md).
  {
    auto data = std::make_unique<MeshData>();
    data->mesh = std::make_shared<const worlds::TriangleMesh>(worlds::TriangulateTerrain(world.terrain));
    const worlds::TriangleMesh& terrain = *data->mesh;
    data->interface = MakeInterface(static_cast<int>(terrain.triangles.size()), terrain.triangles.front().data(),
                                    3 * sizeof(int), static_cast<int>(terrain.vertices_m.size()),
                                    terrain.vertices_m.front().data(), sizeof(Eigen::Vector3f));
    auto shape = std::make_unique<btBvhTriangleMeshShape>(data->interface.get(), /*useQuantizedAabbCompression=*/true);
    parts_.push_back({shape.get(), btTransform::getIdentity(), BodyKind::kTerrain, "terrain", data->mesh, Vec3::Ones()});
    shapes_.push_back(std::move(shape));
    mesh_data_.push_back(std::move(data));
    triangle_count_ += terrain.triangles.size();
  }

  // Boxes and cylinders become scaled instances of two shared unit meshes. Bullet ray-tests
  // triangle meshes exactly and cheaply, while its convex primitives go through an iterative
  // convex cast that costs several microseconds per candidate (measured: docs/simulation.md).
  std::vector<worlds::MeshInstance> instances;
  instances.reserve(world.boxes.size() + world.cylinders.size() + world.meshes.size());
  const auto unit_cube = worlds::UnitCubeMesh();
  for (const worlds::BoxObstacle& box : world.boxes) {
    instances.push_back({unit_cube, box.T_world_box, box.half_extents_m, box.name});
  }
  const auto unit_prism = worlds::UnitPrismMesh(kCylinderSides);
  for (const worlds::CylinderObstacle& cylinder : world.cylinders) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = cylinder.center_m;
    instances.push_back({unit_prism, T, Vec3(cylinder.radius_m, cylinder.radius_m, 0.5 * cylinder.height_m), cylinder.name});
  }
  instances.insert(instances.end(), world.meshes.begin(), world.meshes.end());

  // One BVH per distinct mesh, shared by all its instances; scaled instances wrap it.
  std::map<const worlds::TriangleMesh*, btBvhTriangleMeshShape*> bvh_of_mesh;
  for (const worlds::MeshInstance& instance : instances) {
    const worlds::TriangleMesh* mesh = instance.mesh.get();
    auto found = bvh_of_mesh.find(mesh);
    if (found == bvh_of_mesh.end()) {
      auto data = std::make_unique<MeshData>();
      data->mesh = instance.mesh;
      data->interface = MakeInterface(static_cast<int>(mesh->triangles.size()), mesh->triangles.front().data(),
                                      3 * sizeof(int), static_cast<int>(mesh->vertices_m.size()),
                                      mesh->vertices_m.front().data(), sizeof(Eigen::Vector3f));
      auto bvh = std::make_unique<btBvhTriangleMeshShape>(data->interface.get(), true);
      found = bvh_of_mesh.emplace(mesh, bvh.get()).first;
      shapes_.push_back(std::move(bvh));
      mesh_data_.push_back(std::move(data));
    }
    btCollisionShape* shape = found->second;
    if (!instance.scale.isOnes()) {
      auto scaled = std::make_unique<btScaledBvhTriangleMeshShape>(found->second, ToBt(instance.scale));
      shape = scaled.get();
      shapes_.push_back(std::move(scaled));
    }
    parts_.push_back({shape, ToBt(instance.T_world_mesh), BodyKind::kObstacle, instance.name, instance.mesh, instance.scale});
    triangle_count_ += mesh->triangles.size();
  }
}

StaticGeometry::~StaticGeometry() = default;

std::vector<std::unique_ptr<btCollisionObject>> StaticGeometry::MakeObjects() const {
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  objects.reserve(parts_.size());
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const Part& part = parts_[i];
    // A static rigid body rather than a bare collision object: btRaycastVehicle's wheel rays only
    // accept hits on rigid bodies.
    auto object = std::make_unique<btRigidBody>(0.0f, nullptr, part.shape);
    object->setWorldTransform(part.T_world_part);
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    object->setUserIndex(static_cast<int>(part.kind));
    object->setUserIndex2(static_cast<int>(i));
    objects.push_back(std::move(object));
  }
  return objects;
}

void StaticGeometry::AddTo(btCollisionWorld& world, std::vector<std::unique_ptr<btCollisionObject>>& objects) const {
  for (auto& object : MakeObjects()) {
    world.addCollisionObject(object.get(), btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    objects.push_back(std::move(object));
  }
}

}  // namespace fpas::sim
