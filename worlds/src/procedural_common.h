#pragma once
// Helpers shared by the procedural generators.

#include <string>
#include <vector>

#include "fpas/common/rng.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::worlds {

/// An upright box standing on z_bottom_m, rotated by yaw about its centre.
void AddStandingBox(WorldSpec& world, const Vec2& center_m, double z_bottom_m, const Vec3& size_m, double yaw_rad,
                    const std::string& name);

/// Circles that must stay clear of obstacles (start, goals) or are taken (placed obstacles).
class DiscSet {
 public:
  void Add(const Vec2& center_m, double radius_m) { discs_.push_back({center_m, radius_m}); }
  bool Overlaps(const Vec2& center_m, double radius_m) const {
    for (const auto& [c, r] : discs_) {
      if ((c - center_m).norm() < r + radius_m) return true;
    }
    return false;
  }

 private:
  std::vector<std::pair<Vec2, double>> discs_;
};

}  // namespace fpas::worlds
