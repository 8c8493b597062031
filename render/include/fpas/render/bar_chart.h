#pragma once
// Grouped bar charts with error bars (Cairo -> PNG), for the paper's tables: one group per world,
// one bar per planner. Used by `fpas plot` on a bench folder.

#include <filesystem>
#include <string>
#include <vector>

#include "fpas/render/scene.h"

namespace fpas::render {

struct BarSeries {
  std::string name;  ///< legend entry (e.g. the planner)
  Color color;
  /// One value per group; NaN leaves the slot empty (the planner did not run there).
  std::vector<double> values;
  /// Half-length of each error bar (0: none).
  std::vector<double> errors;
  /// Text under each bar's value (e.g. "n=3"); may be empty.
  std::vector<std::string> notes;
  /// A reference value per group drawn as a black mark across the bar (e.g. the paper's number);
  /// NaN or missing: none.
  std::vector<double> references;
};

struct BarChart {
  std::string title;
  std::string y_label;
  std::vector<std::string> groups;
  std::vector<BarSeries> series;
  std::string reference_label = "paper";  ///< legend entry of the reference marks (shown when any is set)
};

/// A colour per series index, distinct for the first eight.
Color SeriesColor(std::size_t index);

/// Draws the chart at width_px x height_px and writes FILE.partial, then renames it. Throws
/// InputError for a size outside [200, 16384] px or when the file cannot be written.
void WriteBarChartPng(const BarChart& chart, int width_px, int height_px, const std::filesystem::path& file);

}  // namespace fpas::render
