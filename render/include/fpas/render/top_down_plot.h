#pragma once
// Top-down 2D pictures (Cairo -> PNG) in world coordinates: the ground-truth map, trajectories
// coloured by time, graphs, markers, a colour bar. Used by `fpas plot` and `fpas world export`.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/render/scene.h"

namespace fpas::render {

/// Perceptually ordered colour ramp (dark blue -> green -> yellow) for t in [0, 1].
Color TimeRamp(double t);

class TopDownPlot {
 public:
  /// A canvas showing [min_m, max_m] at width_px wide (height from the aspect ratio), plus a
  /// margin on the right for a colour bar unless color_bar is false.
  TopDownPlot(const Vec2& min_m, const Vec2& max_m, int width_px, bool color_bar = true);
  ~TopDownPlot();
  TopDownPlot(const TopDownPlot&) = delete;
  TopDownPlot& operator=(const TopDownPlot&) = delete;

  /// Grid cells with a non-zero value drawn dark grey; cell (c, r) covers origin + [c, c+1) x [r, r+1) cells.
  void DrawOccupancy(const std::vector<std::uint8_t>& occupied, int cols, int rows, const Vec2& origin_m, double cell_m);
  void DrawPolyline(const std::vector<Vec2>& points_m, const Color& color, double width_px);
  /// Segments (pairs of points).
  void DrawSegments(const std::vector<std::pair<Vec2, Vec2>>& segments_m, const Color& color, double width_px);
  /// A polyline whose colour follows time along TimeRamp.
  void DrawTimedPolyline(const std::vector<Vec2>& points_m, const std::vector<double>& times_s, double width_px);
  void DrawDisc(const Vec2& center_m, double radius_px, const Color& color, const std::string& label = "");
  /// A vertical colour bar for TimeRamp from t_min to t_max, labelled.
  void DrawTimeColorBar(double t_min_s, double t_max_s, const std::string& label);
  void DrawTitle(const std::string& title);
  /// Writes FILE.partial, then renames it. Throws InputError when it cannot.
  void WritePng(const std::filesystem::path& file) const;
  /// The panels left to right in one PNG (as high as the highest), e.g. two graphs to compare.
  static void WritePngSideBySide(const std::vector<const TopDownPlot*>& panels, const std::filesystem::path& file);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  struct Surface;
  Vec2 ToPixel(const Vec2& p_m) const;
  Vec2 min_m_, max_m_;
  double scale_px_per_m_ = 1.0;
  int map_width_px_ = 0;
  int width_px_ = 0;
  int height_px_ = 0;
  std::unique_ptr<Surface> surface_;
};

}  // namespace fpas::render
