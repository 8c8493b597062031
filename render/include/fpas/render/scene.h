#pragma once
// What to draw: a plain description of one frame, filled from the episode state and handed to a
// backend (OsMesaRenderer). The simulation never depends on it; a run without video builds none.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fpas/common/geometry.h"

namespace fpas::render {

struct Color {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};

/// Triangles in a mesh's own frame, flat-shaded (three vertices and a face normal per triangle).
struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  ///< one per position
  std::vector<Color> colors;             ///< one per position, or empty for the instance's color
};

struct MeshInstance {
  std::shared_ptr<const Mesh> mesh;
  Eigen::Isometry3d T_world_mesh = Eigen::Isometry3d::Identity();
  Vec3 scale = Vec3::Ones();
  Color color;
};

struct PointSet {
  std::vector<Eigen::Vector3f> points_world;
  std::vector<Color> colors;  ///< per point, or empty for `color`
  Color color;
  float size_px = 2.0f;
};

struct LineSet {
  std::vector<Eigen::Vector3f> vertices_world;  ///< consecutive pairs are segments
  Color color;
  float width_px = 1.0f;
};

struct Camera {
  Vec3 eye_world = Vec3(-10, 0, 10);
  Vec3 target_world = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();
  double vertical_fov_deg = 55.0;
  double near_m = 0.2;
  double far_m = 1000.0;
};

struct Scene {
  Camera camera;
  Color background{0.55f, 0.68f, 0.82f, 1.0f};
  std::vector<MeshInstance> meshes;
  std::vector<PointSet> points;
  std::vector<LineSet> lines;
  std::vector<std::string> hud_lines;  ///< drawn top-left over the image
};

/// The frame as 8-bit BGRA (Cairo's native ARGB32 on little-endian), top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> bgra;
  std::array<std::uint8_t, 3> RgbAt(int x, int y) const {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * width + x);
    return {bgra[i + 2], bgra[i + 1], bgra[i]};
  }
};

// Shared unit meshes, built once.
std::shared_ptr<const Mesh> UnitCube();            ///< [-1, 1]^3
std::shared_ptr<const Mesh> UnitCylinder(int sides);  ///< radius 1 around z, z in [-1, 1]
/// A mesh from indexed triangles (any imported geometry).
std::shared_ptr<const Mesh> MeshFromTriangles(const std::vector<Eigen::Vector3f>& vertices,
                                              const std::vector<std::array<std::int32_t, 3>>& triangles);

/// Pixel position of a world point for the camera and image size (top-left origin), or nothing
/// when it lies behind the camera. The same projection the renderer uses.
bool ProjectToPixel(const Camera& camera, int width, int height, const Vec3& p_world, Vec2* pixel);

}  // namespace fpas::render
