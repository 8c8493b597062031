#pragma once
// The static part of a world (terrain and obstacles) as Bullet collision shapes, built once from a
// WorldSpec. The shapes are shared: the dynamics world and every LiDAR ray-test world get their
// own btCollisionObjects that point at the same shapes (an object can live in one world only).

#include <memory>
#include <string>
#include <vector>

#include "fpas/sim/bullet.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::sim {

class StaticGeometry {
 public:
  explicit StaticGeometry(const worlds::WorldSpec& world);
  ~StaticGeometry();
  StaticGeometry(const StaticGeometry&) = delete;
  StaticGeometry& operator=(const StaticGeometry&) = delete;

  /// Adds one static rigid body per static part to the world; the caller keeps the objects alive
  /// as long as the world uses them. Objects are added in a fixed order, so every world built this
  /// way is identical.
  void AddTo(btCollisionWorld& world, std::vector<std::unique_ptr<btCollisionObject>>& objects) const;
  /// The same static rigid bodies as AddTo, in the same order, in no world (for direct ray tests
  /// with btCollisionWorld::rayTestSingle).
  std::vector<std::unique_ptr<btCollisionObject>> MakeObjects() const;

  /// Static part i as a placed, scaled triangle mesh (every part is one: the terrain, the shared
  /// unit cube and prism of boxes and cylinders, the world's meshes). The LiDAR builds its own,
  /// finer-grained ray-test shapes from these.
  struct PartMesh {
    std::shared_ptr<const worlds::TriangleMesh> mesh;
    Vec3 scale = Vec3::Ones();
    btTransform T_world_part;
    const btCollisionShape* shape = nullptr;  ///< the physics shape of the part
  };
  PartMesh Mesh(std::size_t part) const {
    const Part& p = parts_[part];
    return {p.mesh, p.scale, p.T_world_part, p.shape};
  }

  /// Name of obstacle number i (as stored in a collision object's user index 2).
  const std::string& ObstacleName(int obstacle_index) const { return parts_[static_cast<std::size_t>(obstacle_index)].name; }
  std::size_t TriangleCount() const { return triangle_count_; }
  std::size_t PartCount() const { return parts_.size(); }

 private:
  struct Part {
    btCollisionShape* shape = nullptr;  // owned by shapes_
    btTransform T_world_part;
    BodyKind kind = BodyKind::kObstacle;
    std::string name;
    std::shared_ptr<const worlds::TriangleMesh> mesh;
    Vec3 scale = Vec3::Ones();
  };
  struct MeshData;  // vertex / index storage a Bullet mesh interface points into

  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<MeshData>> mesh_data_;
  std::vector<Part> parts_;
  std::size_t triangle_count_ = 0;
};

}  // namespace fpas::sim
