#include "fpas/worlds/world_fingerprint.h"

#include <cstddef>

namespace fpas::worlds {

std::uint64_t WorldFingerprint(const WorldSpec& world) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bit
  const auto add_bytes = [&](const void* data, std::size_t n) {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < n; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  };
  const auto add = [&](double v) { add_bytes(&v, sizeof v); };
  const auto add_isometry = [&](const Eigen::Isometry3d& T) { add_bytes(T.matrix().data(), 16 * sizeof(double)); };
  add(world.bounds.min_m.x());
  add(world.bounds.min_m.y());
  add(world.bounds.max_m.x());
  add(world.bounds.max_m.y());
  const HeightGrid& t = world.terrain;
  add(t.origin_m.x());
  add(t.origin_m.y());
  add(t.cell_size_m);
  add(t.cols);
  add(t.rows);
  add_bytes(t.heights_m.data(), t.heights_m.size() * sizeof(float));
  for (const BoxObstacle& b : world.boxes) {
    add_isometry(b.T_world_box);
    add_bytes(b.half_extents_m.data(), 3 * sizeof(double));
  }
  for (const CylinderObstacle& c : world.cylinders) {
    add_bytes(c.center_m.data(), 3 * sizeof(double));
    add(c.radius_m);
    add(c.height_m);
  }
  for (const MeshInstance& m : world.meshes) {
    add_isometry(m.T_world_mesh);
    add_bytes(m.scale.data(), 3 * sizeof(double));
    add(static_cast<double>(m.mesh->vertices_m.size()));
    add_bytes(m.mesh->vertices_m.data(), m.mesh->vertices_m.size() * sizeof(Eigen::Vector3f));
  }
  return hash;
}

}  // namespace fpas::worlds
