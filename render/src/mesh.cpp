#include <cmath>

#include "fpas/render/scene.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::render {

std::shared_ptr<const Mesh> MeshFromTriangles(const std::vector<Eigen::Vector3f>& vertices,
                                              const std::vector<std::array<std::int32_t, 3>>& triangles) {
  auto mesh = std::make_shared<Mesh>();
  mesh->positions.reserve(3 * triangles.size());
  mesh->normals.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    const Eigen::Vector3f& a = vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3f& b = vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3f& c = vertices[static_cast<std::size_t>(t[2])];
    Eigen::Vector3f n = (b - a).cross(c - a);
    n = n.norm() > 0.0f ? n.normalized() : Eigen::Vector3f::UnitZ();
    for (const Eigen::Vector3f* v : {&a, &b, &c}) {
      mesh->positions.push_back(*v);
      mesh->normals.push_back(n);
    }
  }
  return mesh;
}

std::shared_ptr<const Mesh> UnitCube() {
  static const std::shared_ptr<const Mesh> cube = [] {
    const auto mesh = worlds::UnitCubeMesh();
    return MeshFromTriangles(mesh->vertices_m, mesh->triangles);
  }();
  return cube;
}

std::shared_ptr<const Mesh> UnitCylinder(int sides) {
  const auto prism = worlds::UnitPrismMesh(sides);
  return MeshFromTriangles(prism->vertices_m, prism->triangles);
}

bool ProjectToPixel(const Camera& camera, int width, int height, const Vec3& p_world, Vec2* pixel) {
  const Vec3 forward = (camera.target_world - camera.eye_world).normalized();
  const Vec3 right = forward.cross(camera.up).normalized();
  const Vec3 up = right.cross(forward);
  const Vec3 d = p_world - camera.eye_world;
  const double z = d.dot(forward);
  if (z <= camera.near_m) return false;
  const double f = 1.0 / std::tan(0.5 * DegToRad(camera.vertical_fov_deg));
  const double aspect = static_cast<double>(width) / height;
  const double x_ndc = f / aspect * d.dot(right) / z;
  const double y_ndc = f * d.dot(up) / z;
  *pixel = Vec2((x_ndc + 1.0) * 0.5 * width, (1.0 - y_ndc) * 0.5 * height);
  return true;
}

}  // namespace fpas::render
