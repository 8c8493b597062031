#include "fpas/render/bar_chart.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "fpas/common/error.h"
#include "fpas/render/png_file.h"

namespace fpas::render {

namespace {

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about five ticks up to top.
double TickStep(double top) {
  const double raw = top / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10.0 * power;
}

void Text(cairo_t* cr, const std::string& text, double x, double y, double size, bool bold, double align_x) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, x - align_x * extents.x_advance, y);
  cairo_show_text(cr, text.c_str());
}

}  // namespace

Color SeriesColor(std::size_t index) {
  static const Color colors[] = {{0.12f, 0.47f, 0.71f, 1.0f}, {1.00f, 0.50f, 0.05f, 1.0f}, {0.17f, 0.63f, 0.17f, 1.0f},
                                 {0.84f, 0.15f, 0.16f, 1.0f}, {0.58f, 0.40f, 0.74f, 1.0f}, {0.55f, 0.34f, 0.29f, 1.0f},
                                 {0.89f, 0.47f, 0.76f, 1.0f}, {0.50f, 0.50f, 0.50f, 1.0f}};
  return colors[index % (sizeof colors / sizeof colors[0])];
}

void WriteBarChartPng(const BarChart& chart, int width_px, int height_px, const std::filesystem::path& file) {
  if (width_px < 200 || height_px < 200 || width_px > 16384 || height_px > 16384) {
    throw InputError("bar chart: size " + std::to_string(width_px) + "x" + std::to_string(height_px) + " is outside [200, 16384] px");
  }
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px), &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  const double font = std::clamp(height_px / 40.0, 11.0, 20.0);
  const double left = 5.0 * font, right = width_px - 1.5 * font, top = 4.5 * font, bottom = height_px - 3.5 * font;
  double y_max = 0.0;
  bool any_reference = false;
  for (const BarSeries& s : chart.series) {
    for (std::size_t g = 0; g < s.values.size(); ++g) {
      if (std::isfinite(s.values[g])) y_max = std::max(y_max, s.values[g] + (g < s.errors.size() ? s.errors[g] : 0.0));
    }
    for (double r : s.references) {
      if (std::isfinite(r)) {
        y_max = std::max(y_max, r);
        any_reference = true;
      }
    }
  }
  if (!(y_max > 0.0)) y_max = 1.0;
  const double step = TickStep(1.1 * y_max);
  const double y_top = step * std::ceil(1.1 * y_max / step);
  const auto to_y = [&](double v) { return bottom - (bottom - top) * v / y_top; };

  // Axes, grid and ticks.
  cairo_set_line_width(cr, 1.0);
  for (double v = 0.0; v <= y_top + 1e-9 * y_top; v += step) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, to_y(v));
    cairo_line_to(cr, right, to_y(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    char label[32];
    std::snprintf(label, sizeof label, "%g", v);
    Text(cr, label, left - 0.4 * font, to_y(v) + 0.35 * font, 0.8 * font, false, 1.0);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, left, top);
  cairo_line_to(cr, left, bottom);
  cairo_line_to(cr, right, bottom);
  cairo_stroke(cr);
  Text(cr, chart.title, left, 1.6 * font, 1.1 * font, true, 0.0);
  cairo_save(cr);
  cairo_translate(cr, 1.3 * font, 0.5 * (top + bottom));
  cairo_rotate(cr, -kPi / 2);
  Text(cr, chart.y_label, 0.0, 0.0, 0.9 * font, false, 0.5);
  cairo_restore(cr);

  // Bars: each group takes an equal slot, its bars 80 % of it.
  const std::size_t groups = std::max<std::size_t>(chart.groups.size(), 1);
  const std::size_t bars = std::max<std::size_t>(chart.series.size(), 1);
  const double slot = (right - left) / static_cast<double>(groups);
  const double bar_w = 0.8 * slot / static_cast<double>(bars);
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const double slot_x = left + slot * static_cast<double>(g);
    cairo_set_source_rgb(cr, 0, 0, 0);
    Text(cr, chart.groups[g], slot_x + 0.5 * slot, bottom + 1.3 * font, 0.9 * font, false, 0.5);
    for (std::size_t s = 0; s < chart.series.size(); ++s) {
      const BarSeries& series = chart.series[s];
      const double x = slot_x + 0.1 * slot + bar_w * static_cast<double>(s);
      if (g >= series.values.size() || !std::isfinite(series.values[g])) continue;
      const double v = series.values[g];
      cairo_set_source_rgba(cr, series.color.r, series.color.g, series.color.b, series.color.a);
      cairo_rectangle(cr, x + 0.05 * bar_w, to_y(v), 0.9 * bar_w, bottom - to_y(v));
      cairo_fill(cr);
      const double e = g < series.errors.size() ? series.errors[g] : 0.0;
      cairo_set_source_rgb(cr, 0, 0, 0);
      if (e > 0.0) {
        const double cx = x + 0.5 * bar_w, whisker = 0.15 * bar_w;
        cairo_move_to(cr, cx, to_y(std::max(0.0, v - e)));
        cairo_line_to(cr, cx, to_y(v + e));
        cairo_move_to(cr, cx - whisker, to_y(v + e));
        cairo_line_to(cr, cx + whisker, to_y(v + e));
        cairo_move_to(cr, cx - whisker, to_y(std::max(0.0, v - e)));
        cairo_line_to(cr, cx + whisker, to_y(std::max(0.0, v - e)));
        cairo_stroke(cr);
      }
      char value[32];
      std::snprintf(value, sizeof value, "%.3g", v);
      const double label_y = to_y(v + e) - 0.4 * font;
      Text(cr, value, x + 0.5 * bar_w, label_y - (g < series.notes.size() && !series.notes[g].empty() ? 0.9 * font : 0.0), 0.75 * font,
           false, 0.5);
      if (g < series.notes.size() && !series.notes[g].empty()) Text(cr, series.notes[g], x + 0.5 * bar_w, label_y, 0.65 * font, false, 0.5);
    }
  }

  // Reference marks, over the bars.
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    for (std::size_t s = 0; s < chart.series.size(); ++s) {
      const BarSeries& series = chart.series[s];
      if (g >= series.references.size() || !std::isfinite(series.references[g])) continue;
      const double x = left + slot * static_cast<double>(g) + 0.1 * slot + bar_w * static_cast<double>(s);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 3.0);
      cairo_move_to(cr, x, to_y(series.references[g]));
      cairo_line_to(cr, x + bar_w, to_y(series.references[g]));
      cairo_stroke(cr);
    }
  }
  cairo_set_line_width(cr, 1.0);

  // Legend, top right.
  double legend_y = 2.9 * font;
  double legend_x = right;
  if (any_reference) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 0.85 * font);
    cairo_text_extents_t extents;
    cairo_text_extents(cr, chart.reference_label.c_str(), &extents);
    legend_x -= extents.x_advance + 2.2 * font;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 3.0);
    cairo_move_to(cr, legend_x, legend_y - 0.3 * font);
    cairo_line_to(cr, legend_x + 0.9 * font, legend_y - 0.3 * font);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.0);
    Text(cr, chart.reference_label, legend_x + 1.2 * font, legend_y, 0.85 * font, false, 0.0);
  }
  for (std::size_t s = chart.series.size(); s-- > 0;) {
    const BarSeries& series = chart.series[s];
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 0.85 * font);
    cairo_text_extents_t extents;
    cairo_text_extents(cr, series.name.c_str(), &extents);
    legend_x -= extents.x_advance + 2.2 * font;
    cairo_set_source_rgba(cr, series.color.r, series.color.g, series.color.b, series.color.a);
    cairo_rectangle(cr, legend_x, legend_y - 0.75 * font, 0.9 * font, 0.9 * font);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    Text(cr, series.name, legend_x + 1.2 * font, legend_y, 0.85 * font, false, 0.0);
  }
  WriteSurfacePng(surface.get(), file);
}

}  // namespace fpas::render
