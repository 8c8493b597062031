#include "procedural_common.h"

#include <cmath>
#include <string>

#include "fpas/common/error.h"
#include "fpas/worlds/procedural.h"

namespace fpas::worlds {

void AddStandingBox(WorldSpec& world, const Vec2& center_m, double z_bottom_m, const Vec3& size_m, double yaw_rad,
                    const std::string& name) {
  BoxObstacle box;
  box.T_world_box = Eigen::Translation3d(center_m.x(), center_m.y(), z_bottom_m + 0.5 * size_m.z()) *
                    Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ());
  box.half_extents_m = 0.5 * size_m;
  box.name = name;
  world.boxes.push_back(box);
}

HeightGrid MakeNoiseTerrain(const Bounds2& bounds, const NoiseTerrainOptions& options, std::uint64_t seed) {
  // Each octave is a pass over the grid and a lattice of (extent / wavelength)^2 points: an octave
  // finer than the terrain cell adds only aliasing, and 1e9 octaves took minutes and gigabytes.
  if (options.octaves > kMaxNoiseOctaves) {
    throw InputError("noise terrain: " + std::to_string(options.octaves) + " octaves, more than " +
                     std::to_string(kMaxNoiseOctaves));
  }
  if (options.octaves > 0 && !(std::ldexp(options.wavelength_m, 1 - options.octaves) >= options.cell_size_m)) {
    throw InputError("noise terrain: the last of " + std::to_string(options.octaves) + " octaves would have a wavelength of " +
                     std::to_string(std::ldexp(options.wavelength_m, 1 - options.octaves)) + " m, below the terrain cell of " +
                     std::to_string(options.cell_size_m) + " m; give fewer octaves or a longer wavelength");
  }
  HeightGrid grid = HeightGrid::Flat(bounds, options.cell_size_m);
  Rng rng(seed);
  double amplitude = options.amplitude_m, wavelength = options.wavelength_m;
  for (int octave = 0; octave < options.octaves; ++octave, amplitude *= 0.5, wavelength *= 0.5) {
    const Vec2 extent = grid.Extent();
    const int lx = static_cast<int>(std::ceil(extent.x() / wavelength)) + 2;
    const int ly = static_cast<int>(std::ceil(extent.y() / wavelength)) + 2;
    std::vector<double> lattice(static_cast<std::size_t>(lx) * ly);
    for (double& v : lattice) v = rng.Uniform(-1.0, 1.0);
    auto at = [&](int i, int j) { return lattice[static_cast<std::size_t>(j) * lx + i]; };
    auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
    for (int row = 0; row < grid.rows; ++row) {
      for (int col = 0; col < grid.cols; ++col) {
        const double gx = col * grid.cell_size_m / wavelength, gy = row * grid.cell_size_m / wavelength;
        const int i = static_cast<int>(gx), j = static_cast<int>(gy);
        const double u = smooth(gx - i), v = smooth(gy - j);
        const double h = (1 - v) * ((1 - u) * at(i, j) + u * at(i + 1, j)) + v * ((1 - u) * at(i, j + 1) + u * at(i + 1, j + 1));
        grid.heights_m[static_cast<std::size_t>(row) * grid.cols + col] += static_cast<float>(amplitude * h);
      }
    }
  }
  return grid;
}

}  // namespace fpas::worlds
