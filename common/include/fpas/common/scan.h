#pragma once
// A range scan as the planner sees it: the sensor origin and, per ray, an end point in the world
// frame. Rays with no return within range end at max range and have is_return == 0; the map
// needs those too, to clear free space. Produced by sim/ (Bullet ray tests), consumed by planner/.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace fpas {

struct PointScan {
  double stamp_s = 0.0;                                ///< simulated time of the scan
  Eigen::Vector3d origin_world = Eigen::Vector3d::Zero();  ///< sensor origin
  double max_range_m = 0.0;                            ///< range of the no-return end points
  std::vector<Eigen::Vector3f> points_world;           ///< hit point, or max-range end point
  std::vector<std::uint8_t> is_return;                 ///< 1 for a hit, 0 for a no-return

  std::size_t size() const { return points_world.size(); }
  std::size_t ReturnCount() const {
    std::size_t n = 0;
    for (std::uint8_t r : is_return) n += r;
    return n;
  }
};

}  // namespace fpas
