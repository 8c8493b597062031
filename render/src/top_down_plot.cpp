#include "fpas/render/top_down_plot.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fpas/common/error.h"
#include "fpas/render/png_file.h"

namespace fpas::render {

struct TopDownPlot::Surface {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  ~Surface() {
    if (cr != nullptr) cairo_destroy(cr);
    if (surface != nullptr) cairo_surface_destroy(surface);
  }
};

namespace {
constexpr int kMarginPx = 40;
constexpr int kColorBarPx = 110;

void SetColor(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }
}  // namespace

Color TimeRamp(double t) {
  // Piecewise-linear through viridis' key colours.
  static const Color keys[] = {{0.267f, 0.005f, 0.329f}, {0.230f, 0.322f, 0.546f}, {0.128f, 0.567f, 0.551f},
                               {0.369f, 0.789f, 0.383f}, {0.993f, 0.906f, 0.144f}};
  const double x = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(static_cast<int>(x), 3);
  const float f = static_cast<float>(x - i);
  const Color& a = keys[i];
  const Color& b = keys[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1.0f};
}

TopDownPlot::TopDownPlot(const Vec2& min_m, const Vec2& max_m, int width_px, bool color_bar) : min_m_(min_m), max_m_(max_m) {
  const Vec2 size = max_m - min_m;
  if (!(size.x() > 0.0) || !(size.y() > 0.0) || width_px < 64 || width_px > 16384) {
    throw InputError("plot: the area must be non-empty and the width in [64, 16384] px (got " + std::to_string(width_px) + ")");
  }
  map_width_px_ = width_px;
  scale_px_per_m_ = (width_px - 2.0 * kMarginPx) / size.x();
  height_px_ = static_cast<int>(std::lround(size.y() * scale_px_per_m_)) + 2 * kMarginPx;
  width_px_ = map_width_px_ + (color_bar ? kColorBarPx : 0);
  surface_ = std::make_unique<Surface>();
  surface_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px_, height_px_);
  surface_->cr = cairo_create(surface_->surface);
  cairo_set_source_rgb(surface_->cr, 1, 1, 1);
  cairo_paint(surface_->cr);
  cairo_set_line_cap(surface_->cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(surface_->cr, CAIRO_LINE_JOIN_ROUND);
  // The map's frame.
  cairo_set_source_rgb(surface_->cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(surface_->cr, 1.0);
  const Vec2 a = ToPixel(min_m), b = ToPixel(max_m);
  cairo_rectangle(surface_->cr, a.x(), b.y(), b.x() - a.x(), a.y() - b.y());
  cairo_stroke_preserve(surface_->cr);
  // Everything drawn in world coordinates stays inside the map's frame.
  cairo_clip(surface_->cr);
}

TopDownPlot::~TopDownPlot() = default;

Vec2 TopDownPlot::ToPixel(const Vec2& p_m) const {
  return {kMarginPx + (p_m.x() - min_m_.x()) * scale_px_per_m_, height_px_ - kMarginPx - (p_m.y() - min_m_.y()) * scale_px_per_m_};
}

void TopDownPlot::DrawOccupancy(const std::vector<std::uint8_t>& occupied, int cols, int rows, const Vec2& origin_m, double cell_m) {
  cairo_t* cr = surface_->cr;
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  const double cell_px = cell_m * scale_px_per_m_;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols;) {
      if (!occupied[static_cast<std::size_t>(r) * cols + c]) {
        ++c;
        continue;
      }
      int end = c;
      while (end < cols && occupied[static_cast<std::size_t>(r) * cols + end]) ++end;  // one rectangle per run
      const Vec2 p = ToPixel(origin_m + cell_m * Vec2(c, r + 1));
      cairo_rectangle(cr, p.x(), p.y(), (end - c) * cell_px + 0.5, cell_px + 0.5);
      c = end;
    }
  }
  cairo_fill(cr);
}

void TopDownPlot::DrawPolyline(const std::vector<Vec2>& points_m, const Color& color, double width_px) {
  if (points_m.size() < 2) return;
  cairo_t* cr = surface_->cr;
  SetColor(cr, color);
  cairo_set_line_width(cr, width_px);
  const Vec2 first = ToPixel(points_m.front());
  cairo_move_to(cr, first.x(), first.y());
  for (const Vec2& p_m : points_m) {
    const Vec2 p = ToPixel(p_m);
    cairo_line_to(cr, p.x(), p.y());
  }
  cairo_stroke(cr);
}

void TopDownPlot::DrawSegments(const std::vector<std::pair<Vec2, Vec2>>& segments_m, const Color& color, double width_px) {
  cairo_t* cr = surface_->cr;
  SetColor(cr, color);
  cairo_set_line_width(cr, width_px);
  for (const auto& [a_m, b_m] : segments_m) {
    const Vec2 a = ToPixel(a_m), b = ToPixel(b_m);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
  }
  cairo_stroke(cr);
}

void TopDownPlot::DrawTimedPolyline(const std::vector<Vec2>& points_m, const std::vector<double>& times_s, double width_px) {
  if (points_m.size() < 2 || times_s.size() != points_m.size()) return;
  cairo_t* cr = surface_->cr;
  cairo_set_line_width(cr, width_px);
  const double t0 = times_s.front(), span = std::max(times_s.back() - t0, 1e-9);
  for (std::size_t i = 1; i < points_m.size(); ++i) {
    SetColor(cr, TimeRamp((times_s[i] - t0) / span));
    const Vec2 a = ToPixel(points_m[i - 1]), b = ToPixel(points_m[i]);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    cairo_stroke(cr);
  }
}

void TopDownPlot::DrawDisc(const Vec2& center_m, double radius_px, const Color& color, const std::string& label) {
  cairo_t* cr = surface_->cr;
  const Vec2 c = ToPixel(center_m);
  SetColor(cr, color);
  cairo_new_path(cr);  // a label's text leaves a current point the arc would connect to
  cairo_arc(cr, c.x(), c.y(), radius_px, 0, 2 * kPi);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  if (!label.empty()) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, std::max(12.0, 1.6 * radius_px));
    cairo_move_to(cr, c.x() + 1.3 * radius_px, c.y() - 1.3 * radius_px);
    cairo_show_text(cr, label.c_str());
  }
}

void TopDownPlot::DrawTimeColorBar(double t_min_s, double t_max_s, const std::string& label) {
  cairo_t* cr = surface_->cr;
  cairo_save(cr);  // the bar lies outside the map's clip
  cairo_reset_clip(cr);
  const double x = map_width_px_ + 15.0, top = kMarginPx, bottom = height_px_ - kMarginPx, bar_w = 22.0;
  const int steps = 100;
  for (int i = 0; i < steps; ++i) {
    SetColor(cr, TimeRamp(static_cast<double>(i) / (steps - 1)));
    const double y = bottom - (bottom - top) * (i + 1) / steps;
    cairo_rectangle(cr, x, y, bar_w, (bottom - top) / steps + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13.0);
  char text[64];
  std::snprintf(text, sizeof text, "%.0f", t_max_s);
  cairo_move_to(cr, x + bar_w + 5, top + 10);
  cairo_show_text(cr, text);
  std::snprintf(text, sizeof text, "%.0f", t_min_s);
  cairo_move_to(cr, x + bar_w + 5, bottom);
  cairo_show_text(cr, text);
  cairo_move_to(cr, x, top - 12);
  cairo_show_text(cr, label.c_str());
  cairo_restore(cr);
}

void TopDownPlot::DrawTitle(const std::string& title) {
  cairo_t* cr = surface_->cr;
  cairo_save(cr);  // the title lies outside the map's clip
  cairo_reset_clip(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 16.0);
  cairo_move_to(cr, kMarginPx, kMarginPx - 14);
  cairo_show_text(cr, title.c_str());
  cairo_restore(cr);
}

void TopDownPlot::WritePng(const std::filesystem::path& file) const { WriteSurfacePng(surface_->surface, file); }

void TopDownPlot::WritePngSideBySide(const std::vector<const TopDownPlot*>& panels, const std::filesystem::path& file) {
  int width = 0, height = 0;
  for (const TopDownPlot* panel : panels) {
    width += panel->width_px_;
    height = std::max(height, panel->height_px_);
  }
  if (panels.empty()) throw InputError("plot: no panels to write to '" + file.string() + "'");
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double x = 0.0;
  for (const TopDownPlot* panel : panels) {
    cairo_surface_flush(panel->surface_->surface);
    cairo_set_source_surface(cr, panel->surface_->surface, x, 0.0);
    cairo_paint(cr);
    x += panel->width_px_;
  }
  cairo_destroy(cr);
  try {
    WriteSurfacePng(surface, file);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
}

}  // namespace fpas::render
