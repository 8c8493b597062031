#pragma once
// Ends an episode as stalled when the vehicle stays within a radius of one spot too long.

#include "fpas/common/geometry.h"

namespace fpas::app {

class StallMonitor {
 public:
  StallMonitor(double radius_m, double timeout_s, const Vec2& start_m) : radius_m_(radius_m), timeout_s_(timeout_s), anchor_m_(start_m) {}
  void Update(const Vec2& position_m, double time_s) {
    if ((position_m - anchor_m_).norm() > radius_m_) {
      anchor_m_ = position_m;
      anchor_s_ = time_s;
    }
  }
  bool Stalled(double time_s) const { return timeout_s_ > 0.0 && time_s - anchor_s_ >= timeout_s_; }
  const Vec2& anchor_m() const { return anchor_m_; }

 private:
  double radius_m_;
  double timeout_s_;
  Vec2 anchor_m_;
  double anchor_s_ = 0.0;
};

}  // namespace fpas::app
