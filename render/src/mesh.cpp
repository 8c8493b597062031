#include <cmath>

#include "fpas/render/scene.h"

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
    std::vector<Eigen::Vector3f> v;
    for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
    return MeshFromTriangles(v, {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}});
  }();
  return cube;
}

std::shared_ptr<const Mesh> UnitCylinder(int sides) {
  std::vector<Eigen::Vector3f> v;
  std::vector<std::array<std::int32_t, 3>> t;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * kPi * k / sides;
    v.emplace_back(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), -1.0f);
    v.emplace_back(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 1.0f);
  }
  const int bottom = static_cast<int>(v.size());
  v.emplace_back(0.0f, 0.0f, -1.0f);
  v.emplace_back(0.0f, 0.0f, 1.0f);
  for (int k = 0; k < sides; ++k) {
    const int b0 = 2 * k, t0 = b0 + 1, b1 = 2 * ((k + 1) % sides), t1 = b1 + 1;
    t.push_back({b0, b1, t1});
    t.push_back({b0, t1, t0});
    t.push_back({bottom, b1, b0});
    t.push_back({bottom + 1, t0, t1});
  }
  return MeshFromTriangles(v, t);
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
