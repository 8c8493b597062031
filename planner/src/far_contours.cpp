#include "fpas/planner/far_contours.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace fpas::planner {

namespace {

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double SignedArea(const std::vector<Vec2>& poly) {
  double area = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) area += Cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * area;
}

bool Contains(const std::vector<Vec2>& poly, const Vec2& p) {  // even-odd rule
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

ContourExtraction ExtractObstaclePolygons(const ObstacleLayer& layer, const Vec2& center_m,
                                          const ContourOptions& options) {
  const TraversabilityGrid& grid = layer.grid();
  const double res = grid.resolution_m();
  ContourExtraction out;
  out.lo = grid.IndexOf(center_m - Vec2::Constant(options.window_half_width_m));
  const CellIndex hi = grid.IndexOf(center_m + Vec2::Constant(options.window_half_width_m));
  const CellIndex lo = out.lo;
  const int width = out.width = hi.x - lo.x + 1;
  const int height = out.height = hi.y - lo.y + 1;
  // Image row r = cell y (lo.y + r), column c = cell x: a positive scale in both axes, so polygon
  // orientation in the image is orientation in the world.
  cv::Mat image = cv::Mat::zeros(height, width, CV_8UC1);
  for (int r = 0; r < height; ++r) {
    auto* row = image.ptr<std::uint8_t>(r);
    for (int c = 0; c < width; ++c) {
      if (layer.IsConfirmedObstacle({lo.x + c, lo.y + r})) row[c] = 255;
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  // Two levels: outer boundaries of obstacles, and the holes (enclosed free regions) inside them.
  // (findContours traces 8-connected blobs, as connectedComponents labels them below.)
  cv::findContours(image, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  cv::Mat labels;
  const int blobs = cv::connectedComponents(image, labels, 8, CV_32S);
  std::vector<std::uint8_t> pillar_blob(static_cast<std::size_t>(blobs), 0);

  const double tolerance_px = options.simplify_tolerance_m / res;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    std::vector<cv::Point> simplified;
    cv::approxPolyDP(contours[i], simplified, tolerance_px, true);
    ObstaclePolygon poly;
    poly.is_hole = hierarchy[i][3] >= 0;
    for (const cv::Point& p : simplified) {
      poly.vertices_m.push_back(grid.CenterOf({lo.x + p.x, lo.y + p.y}));
      poly.on_window_edge.push_back(p.x <= 0 || p.y <= 0 || p.x >= width - 1 || p.y >= height - 1);
    }
    if (poly.is_hole && (poly.vertices_m.size() < 3 || !Contains(poly.vertices_m, center_m))) continue;
    // The centroid of the raw contour's points: stable for a small blob whatever approxPolyDP keeps.
    Vec2 sum = Vec2::Zero();
    for (const cv::Point& p : contours[i]) sum += grid.CenterOf({lo.x + p.x, lo.y + p.y});
    poly.centroid_m = sum / static_cast<double>(contours[i].size());
    // The raw contour's length: a one-cell-thick wall simplifies to its two end points, but its
    // contour runs along both sides.
    poly.perimeter_m = contours[i].size() < 2 ? 0.0 : cv::arcLength(contours[i], true) * res;
    poly.is_pillar = !poly.is_hole && poly.perimeter_m < options.pillar_perimeter_m;
    if (poly.is_pillar) pillar_blob[static_cast<std::size_t>(labels.at<int>(contours[i].front()))] = 1;
    out.polygons.push_back(std::move(poly));
  }
  out.pillar.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  for (int r = 0; r < height; ++r) {
    const int* row = labels.ptr<int>(r);
    for (int c = 0; c < width; ++c)
      out.pillar[static_cast<std::size_t>(r) * width + c] = pillar_blob[static_cast<std::size_t>(row[c])];
  }
  return out;
}

std::vector<Vec2> NodeCandidates(const std::vector<ObstaclePolygon>& polygons, double clearance_m,
                                 const ContourOptions& options) {
  std::vector<Vec2> nodes;
  const double min_turn_rad = DegToRad(options.min_corner_turn_deg);
  for (const ObstaclePolygon& poly : polygons) {
    if (poly.is_pillar) {
      if (std::find(poly.on_window_edge.begin(), poly.on_window_edge.end(), true) != poly.on_window_edge.end())
        continue;
      double radius = 0.0;
      for (const Vec2& v : poly.vertices_m) radius = std::max(radius, (v - poly.centroid_m).norm());
      const int k = std::max(3, options.pillar_nodes);
      // The chord between neighbouring nodes passes R cos(pi / k) from the centre.
      const double r = (radius + clearance_m) / std::cos(kPi / k);
      for (int j = 0; j < k; ++j) {
        const double angle = kPi / k + 2.0 * kPi * j / k;  // for k = 4: the diagonals
        nodes.push_back(poly.centroid_m + r * Vec2(std::cos(angle), std::sin(angle)));
      }
      continue;
    }
    const std::vector<Vec2>& v = poly.vertices_m;
    const std::size_t n = v.size();
    if (n == 2) {  // a thin straight wall: two nodes beside each end, clear of both end corners
      for (std::size_t e = 0; e < 2; ++e) {
        if (poly.on_window_edge[e]) continue;
        const Vec2 out = (v[e] - v[1 - e]).normalized();
        const Vec2 side(-out.y(), out.x());
        nodes.push_back(v[e] + clearance_m * (out + side));
        nodes.push_back(v[e] + clearance_m * (out - side));
      }
      continue;
    }
    if (n < 3) continue;
    const double orientation = SignedArea(v) > 0.0 ? 1.0 : -1.0;  // +1: counter-clockwise
    // Free space lies outside an obstacle's boundary and inside a hole's.
    const double free_side = (poly.is_hole ? 1.0 : -1.0) * orientation;  // times the left normal
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = v[(i + n - 1) % n];
      const Vec2& b = v[i];
      const Vec2& c = v[(i + 1) % n];
      const Vec2 d1 = (b - a).normalized();
      const Vec2 d2 = (c - b).normalized();
      const double turn = std::atan2(Cross(d1, d2), d1.dot(d2));  // > 0: a left turn
      if (std::abs(turn) < min_turn_rad) continue;
      // A corner of the obstacle that juts into free space: a convex vertex of an obstacle
      // boundary, a reflex vertex of a hole.
      const bool convex_vertex = orientation * turn > 0.0;
      if (convex_vertex == poly.is_hole) continue;
      if (poly.on_window_edge[i]) continue;  // made by the window's crop
      const Vec2 n1 = free_side * Vec2(-d1.y(), d1.x());
      const Vec2 n2 = free_side * Vec2(-d2.y(), d2.x());
      // The point clearance_m from both edge lines; capped for very sharp corners.
      Vec2 offset = clearance_m * (n1 + n2) / std::max(1.0 + n1.dot(n2), 1e-6);
      if (offset.norm() > 3.0 * clearance_m) offset *= 3.0 * clearance_m / offset.norm();
      nodes.push_back(b + offset);
    }
  }
  return nodes;
}

}  // namespace fpas::planner
