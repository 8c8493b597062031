// The 2D figures: PNGs of the requested size with the data where it belongs.

#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "fpas/common/error.h"
#include "fpas/render/bar_chart.h"
#include "fpas/render/top_down_plot.h"

namespace fpas::render {
namespace {

/// The PNG read back with Cairo (which also proves it is a valid PNG).
struct Png {
  explicit Png(const std::filesystem::path& file) : surface(cairo_image_surface_create_from_png(file.c_str())) {}
  ~Png() { cairo_surface_destroy(surface); }
  bool valid() const { return cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface); }
  int height() const { return cairo_image_surface_get_height(surface); }
  std::array<int, 3> RgbAt(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface) + y * cairo_image_surface_get_stride(surface);
    const unsigned char* p = row + 4 * x;  // BGRA on little-endian
    return {p[2], p[1], p[0]};
  }
  cairo_surface_t* surface;
};

/// Within 2 of 255 x the colour per channel (Cairo rounds its own way).
bool Near(const std::array<int, 3>& rgb, const Color& c) {
  const float channels[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k) {
    if (std::abs(rgb[static_cast<std::size_t>(k)] - 255.0f * channels[k]) > 2.0f) return false;
  }
  return true;
}

TEST(BarChart, AValidPngOfTheRequestedSizeWithTheBarsInTheirColours) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_bar_chart_test.png";
  std::filesystem::remove(file);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BarChart chart{"title", "ms", {"a", "b"}, {}};
  chart.series.push_back({"tall", SeriesColor(0), {10.0, 10.0}, {1.0, 0.0}, {"n=3", ""}, {4.0, nan}});
  chart.series.push_back({"missing in a", SeriesColor(1), {nan, 5.0}, {0.0, 0.0}, {}, {}});
  WriteBarChartPng(chart, 640, 400, file);
  const Png png(file);
  ASSERT_TRUE(png.valid());
  EXPECT_EQ(png.width(), 640);
  EXPECT_EQ(png.height(), 400);
  // Find the colours along a horizontal line low in the plot (every bar reaches down to it).
  int tall = 0, short_bar = 0;
  std::vector<int> tall_starts;  // where each run of the tall series' colour begins
  for (int x = 0; x < 640; ++x) {
    const auto rgb = png.RgbAt(x, 330);
    const bool is_tall = Near(rgb, SeriesColor(0));
    if (is_tall && (x == 0 || !Near(png.RgbAt(x - 1, 330), SeriesColor(0)))) tall_starts.push_back(x);
    tall += is_tall;
    short_bar += Near(rgb, SeriesColor(1));
  }
  // The reference mark (4 in group a, none in group b) crosses the bar in black, off its error bar.
  ASSERT_EQ(tall_starts.size(), 2u);
  const auto black_rows = [&](int x) {
    int n = 0;
    for (int y = 150; y < 360; ++y) n += png.RgbAt(x, y) == std::array<int, 3>{0, 0, 0};
    return n;
  };
  EXPECT_GE(black_rows(tall_starts[0] + 8), 2);
  EXPECT_EQ(black_rows(tall_starts[1] + 8), 0);
  EXPECT_GT(tall, 2 * 50);          // two bars of ~100 px each
  EXPECT_GT(short_bar, 50);         // one bar (the NaN slot is empty)
  EXPECT_LT(short_bar, tall);        // one bar against two
  EXPECT_THROW(WriteBarChartPng(chart, 100, 400, file), InputError);
  EXPECT_THROW(WriteBarChartPng(chart, 640, 400, "/proc/fpas/none.png"), InputError);
}

TEST(TopDownPlot, SideBySidePanelsMakeOnePngAsWideAsBoth) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_side_by_side_test.png";
  TopDownPlot left(Vec2(0, 0), Vec2(20, 10), 300, false), right(Vec2(0, 0), Vec2(20, 10), 300, false);
  left.DrawDisc(Vec2(10, 5), 10.0, {1.0f, 0.0f, 0.0f, 1.0f});
  right.DrawDisc(Vec2(10, 5), 10.0, {0.0f, 0.0f, 1.0f, 1.0f});
  TopDownPlot::WritePngSideBySide({&left, &right}, file);
  const Png png(file);
  ASSERT_TRUE(png.valid());
  EXPECT_EQ(png.width(), 600);
  EXPECT_EQ(png.height(), left.height_px());
  const int cy = left.height_px() / 2;
  EXPECT_EQ(png.RgbAt(150, cy), (std::array<int, 3>{255, 0, 0}));  // the disc centres, one per panel
  EXPECT_EQ(png.RgbAt(450, cy), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(TopDownPlot(Vec2(0, 0), Vec2(20, 10), 300).width_px(), 300 + 110);  // with the colour bar's margin
}

}  // namespace
}  // namespace fpas::render
