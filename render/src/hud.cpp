#include "fpas/render/hud.h"

#include <cairo.h>

#include <algorithm>

namespace fpas::render {

void DrawHud(Image& image, const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  cairo_surface_t* surface = cairo_image_surface_create_for_data(image.bgra.data(), CAIRO_FORMAT_ARGB32, image.width,
                                                                 image.height, 4 * image.width);
  cairo_t* cr = cairo_create(surface);
  const double font_px = std::max(12.0, image.height / 40.0);
  cairo_select_font_face(cr, "monospace", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, font_px);
  double widest = 0.0;
  for (const std::string& line : lines) {
    cairo_text_extents_t extents;
    cairo_text_extents(cr, line.c_str(), &extents);
    widest = std::max(widest, extents.x_advance);
  }
  const double margin = 0.6 * font_px, line_height = 1.35 * font_px;
  cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.55);
  cairo_rectangle(cr, margin * 0.5, margin * 0.5, widest + 2 * margin, line_height * static_cast<double>(lines.size()) + margin);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    cairo_move_to(cr, 1.5 * margin, margin + line_height * (static_cast<double>(i) + 0.8));
    cairo_show_text(cr, lines[i].c_str());
  }
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
}

}  // namespace fpas::render
