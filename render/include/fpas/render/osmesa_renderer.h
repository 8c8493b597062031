#pragma once
// Offscreen OpenGL through OSMesa (software, llvmpipe): no display, no GPU.

#include <memory>

#include "fpas/render/scene.h"

namespace fpas::render {

class OsMesaRenderer {
 public:
  /// Throws InputError for an odd or non-positive size (H.264 in yuv420p needs even sides).
  OsMesaRenderer(int width, int height);
  ~OsMesaRenderer();
  OsMesaRenderer(const OsMesaRenderer&) = delete;
  OsMesaRenderer& operator=(const OsMesaRenderer&) = delete;

  /// Draws the scene (3D, then the HUD) and returns the image, top row first.
  const Image& Render(const Scene& scene);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Context;
  int width_;
  int height_;
  std::unique_ptr<Context> context_;
  Image image_;
};

}  // namespace fpas::render
