#include "fpas/render/osmesa_renderer.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstring>

#include "fpas/common/error.h"
#include "fpas/render/hud.h"

namespace fpas::render {

struct OsMesaRenderer::Context {
  OSMesaContext gl = nullptr;
  std::vector<std::uint8_t> buffer;  // BGRA, bottom row first (OpenGL's order)
};

namespace {

static_assert(sizeof(Color) == 4 * sizeof(float), "glColorPointer reads Color as 4 packed floats");

/// Column-major 4x4 for glLoadMatrixf.
using Matrix4 = Eigen::Matrix<float, 4, 4, Eigen::ColMajor>;

Matrix4 Perspective(double fov_deg, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(0.5 * DegToRad(fov_deg));
  Matrix4 m = Matrix4::Zero();
  m(0, 0) = static_cast<float>(f / aspect);
  m(1, 1) = static_cast<float>(f);
  m(2, 2) = static_cast<float>((far_m + near_m) / (near_m - far_m));
  m(2, 3) = static_cast<float>(2.0 * far_m * near_m / (near_m - far_m));
  m(3, 2) = -1.0f;
  return m;
}

Matrix4 LookAt(const Camera& c) {
  const Vec3 forward = (c.target_world - c.eye_world).normalized();
  const Vec3 right = forward.cross(c.up).normalized();
  const Vec3 up = right.cross(forward);
  Matrix4 m = Matrix4::Identity();
  m.block<1, 3>(0, 0) = right.cast<float>().transpose();
  m.block<1, 3>(1, 0) = up.cast<float>().transpose();
  m.block<1, 3>(2, 0) = -forward.cast<float>().transpose();
  m(0, 3) = static_cast<float>(-right.dot(c.eye_world));
  m(1, 3) = static_cast<float>(-up.dot(c.eye_world));
  m(2, 3) = static_cast<float>(forward.dot(c.eye_world));
  return m;
}

}  // namespace

OsMesaRenderer::OsMesaRenderer(int width, int height) : width_(width), height_(height), context_(std::make_unique<Context>()) {
  if (width < 16 || height < 16 || width > 7680 || height > 4320 || width % 2 != 0 || height % 2 != 0) {
    throw InputError("resolution " + std::to_string(width) + "x" + std::to_string(height) +
                     ": width and height must be even, from 16x16 to 7680x4320");
  }
  const int attributes[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  context_->gl = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_->gl == nullptr) throw std::runtime_error("OSMesa: cannot create an offscreen OpenGL context");
  context_->buffer.assign(4 * static_cast<std::size_t>(width) * height, 0);
  if (!OSMesaMakeCurrent(context_->gl, context_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  image_.width = width;
  image_.height = height;
  image_.bgra.resize(context_->buffer.size());
}

OsMesaRenderer::~OsMesaRenderer() {
  if (context_->gl != nullptr) OSMesaDestroyContext(context_->gl);
}

const Image& OsMesaRenderer::Render(const Scene& scene) {
  OSMesaMakeCurrent(context_->gl, context_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_);
  glViewport(0, 0, width_, height_);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);

  glMatrixMode(GL_PROJECTION);
  const Matrix4 projection = Perspective(scene.camera.vertical_fov_deg, static_cast<double>(width_) / height_,
                                         scene.camera.near_m, scene.camera.far_m);
  glLoadMatrixf(projection.data());
  glMatrixMode(GL_MODELVIEW);
  const Matrix4 view = LookAt(scene.camera);
  glLoadMatrixf(view.data());

  // A sun from above and one side plus ambient light: faces of different orientation differ in shade.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat sun_direction[] = {0.35f, 0.55f, 0.76f, 0.0f};  // w = 0: directional, world frame
  const GLfloat sun[] = {0.75f, 0.75f, 0.72f, 1.0f};
  const GLfloat ambient[] = {0.35f, 0.35f, 0.38f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, sun_direction);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, sun);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);  // instances are scaled non-uniformly
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const MeshInstance& instance : scene.meshes) {
    if (!instance.mesh || instance.mesh->positions.empty()) continue;
    glPushMatrix();
    const Eigen::Matrix4f T = instance.T_world_mesh.matrix().cast<float>();
    glMultMatrixf(T.data());
    glScalef(static_cast<float>(instance.scale.x()), static_cast<float>(instance.scale.y()), static_cast<float>(instance.scale.z()));
    glColor4f(instance.color.r, instance.color.g, instance.color.b, instance.color.a);
    glVertexPointer(3, GL_FLOAT, 0, instance.mesh->positions.data());
    glNormalPointer(GL_FLOAT, 0, instance.mesh->normals.data());
    const bool vertex_colors = instance.mesh->colors.size() == instance.mesh->positions.size();
    if (vertex_colors) {
      glEnableClientState(GL_COLOR_ARRAY);
      glColorPointer(4, GL_FLOAT, 0, instance.mesh->colors.data());
    }
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(instance.mesh->positions.size()));
    if (vertex_colors) glDisableClientState(GL_COLOR_ARRAY);
    glPopMatrix();
  }
  glDisableClientState(GL_NORMAL_ARRAY);

  glDisable(GL_LIGHTING);
  for (const LineSet& lines : scene.lines) {
    if (lines.vertices_world.empty()) continue;
    glLineWidth(lines.width_px);
    glColor4f(lines.color.r, lines.color.g, lines.color.b, lines.color.a);
    glVertexPointer(3, GL_FLOAT, 0, lines.vertices_world.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.vertices_world.size()));
  }
  for (const PointSet& points : scene.points) {
    if (points.points_world.empty()) continue;
    glPointSize(points.size_px);
    if (points.colors.size() == points.points_world.size()) {
      glEnableClientState(GL_COLOR_ARRAY);
      glColorPointer(4, GL_FLOAT, 0, points.colors.data());
    } else {
      glColor4f(points.color.r, points.color.g, points.color.b, points.color.a);
    }
    glVertexPointer(3, GL_FLOAT, 0, points.points_world.data());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points.points_world.size()));
    glDisableClientState(GL_COLOR_ARRAY);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();

  // OpenGL fills the buffer bottom row first; images are top row first.
  const std::size_t row_bytes = 4 * static_cast<std::size_t>(width_);
  for (int y = 0; y < height_; ++y) {
    std::memcpy(image_.bgra.data() + static_cast<std::size_t>(y) * row_bytes,
                context_->buffer.data() + static_cast<std::size_t>(height_ - 1 - y) * row_bytes, row_bytes);
  }
  DrawHud(image_, scene.hud_lines);
  return image_;
}

}  // namespace fpas::render
