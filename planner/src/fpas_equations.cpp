#include "fpas/planner/fpas_equations.h"

#include <algorithm>
#include <cmath>

namespace fpas::planner {

const char* ToString(Stage stage) {
  switch (stage) {
    case Stage::kNone: return "none";
    case Stage::kReactive: return "reactive";
    case Stage::kReplanning: return "replanning";
    case Stage::kDirectToGoal: return "direct";
  }
  return "?";
}

double Sigmoid(double x_m, double k1, double k2_m) { return k1 * (1.0 / (1.0 + std::exp(-x_m / k2_m)) - 0.5); }

double GoalDist(double path_length_m, const Vec2& path_end_m, const Vec2& goal_m) {
  return path_length_m + (path_end_m - goal_m).norm();
}

double Objective(double path_gain, double sigmoid_value, double goal_dist_m) {
  return path_gain * sigmoid_value - goal_dist_m;
}

double Openness(std::size_t n_local, double n_max) {
  if (n_max <= 0.0) return 0.0;
  return std::clamp(static_cast<double>(n_local) / n_max, 0.0, 1.0);
}

bool AdaptiveSpacingAccepts(double distance_m, double delta_min_m, double delta_max_m, double openness) {
  const double scale = 1.0 + openness;
  return distance_m > delta_min_m * scale && distance_m < delta_max_m * scale;
}

std::optional<std::size_t> ClosestToGoal(const std::vector<Frontier>& frontiers, const Vec2& goal_m,
                                         const std::vector<bool>& skip) {
  std::optional<std::size_t> best;
  double best_d = 0.0;
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    if (i < skip.size() && skip[i]) continue;
    const double d = (frontiers[i].position_m - goal_m).norm();
    if (!best || d < best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

StageDecision SelectStage(const Vec2& robot_m, const Vec2& goal_m, const std::vector<Frontier>& local,
                          const std::vector<Frontier>& global, double beta1_m, double beta2_m) {
  StageDecision decision;
  if (local.empty()) {  // Alg. 1 lines 2-4
    decision.stage = Stage::kReplanning;
    return decision;
  }
  decision.best_local = ClosestToGoal(local, goal_m);  // line 5
  const Vec2& f_hat = local[*decision.best_local].position_m;
  const double hat_to_robot = (f_hat - robot_m).norm();
  const double hat_to_goal = (f_hat - goal_m).norm();
  for (std::size_t i = 0; i < global.size(); ++i) {  // lines 7-14
    const Vec2& f = global[i].position_m;
    if (hat_to_robot + beta1_m < (f - robot_m).norm() && hat_to_goal + beta2_m > (f - goal_m).norm()) {
      decision.stage = Stage::kReplanning;
      decision.trigger_global = i;
      return decision;
    }
  }
  decision.stage = Stage::kReactive;
  return decision;
}

}  // namespace fpas::planner
