#include "fpas/planner/fpas_equations.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fpas::planner {

const char* ToString(StageMargin margin) {
  switch (margin) {
    case StageMargin::kLiteral: return "literal";
    case StageMargin::kFavourReactive: return "favour-reactive";
    case StageMargin::kCostToGo: return "cost-to-go";
  }
  return "?";
}

GoalDistance StraightLineTo(const Vec2& goal_m) {
  return [goal_m](const Vec2& p) { return (p - goal_m).norm(); };
}

double Sigmoid(double x_m, double k1, double k2_m) { return k1 * (1.0 / (1.0 + std::exp(-x_m / k2_m)) - 0.5); }

double GoalDist(double path_length_m, const Vec2& path_end_m, const Vec2& goal_m) {
  return GoalDist(path_length_m, (path_end_m - goal_m).norm());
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

std::optional<std::size_t> ClosestToGoal(const std::vector<Frontier>& frontiers, const GoalDistance& to_goal,
                                         const std::vector<bool>& skip) {
  std::optional<std::size_t> best;
  double best_d = 0.0;
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    if (i < skip.size() && skip[i]) continue;
    const double d = to_goal(frontiers[i].position_m);
    if (!std::isfinite(d)) continue;
    if (!best || d < best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

std::optional<std::size_t> LeastCostToGo(const std::vector<Frontier>& frontiers, const Vec2& robot_m,
                                         const GoalDistance& to_goal, const std::vector<bool>& skip) {
  std::optional<std::size_t> best;
  double best_cost = 0.0;
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    if (i < skip.size() && skip[i]) continue;
    const double cost = (frontiers[i].position_m - robot_m).norm() + to_goal(frontiers[i].position_m);
    if (!std::isfinite(cost)) continue;
    if (!best || cost < best_cost) {
      best = i;
      best_cost = cost;
    }
  }
  return best;
}

Stage StageAfterDwell(Stage wanted, Stage held, double moved_since_switch_m, int cycles_since_switch,
                      bool have_local_frontier, double dwell_m, int dwell_max_cycles) {
  const bool dwelling = dwell_m > 0.0 && (held == Stage::kReactive || held == Stage::kReplanning) &&
                        moved_since_switch_m < dwell_m && cycles_since_switch < dwell_max_cycles;
  if (!dwelling || (held == Stage::kReactive && !have_local_frontier)) return wanted;
  return held;
}

std::optional<Frontier> CommittedSubgoal(const std::optional<Vec2>& previous_subgoal_m, const std::vector<Frontier>& global,
                                         const std::vector<Frontier>& local, const GoalDistance& to_goal,
                                         double match_radius_m, double switch_margin_m) {
  if (!previous_subgoal_m || switch_margin_m <= 0.0) return std::nullopt;
  std::optional<Frontier> match;
  double match_distance_m = match_radius_m;
  for (const std::vector<Frontier>* set : {&global, &local}) {
    for (const Frontier& f : *set) {
      const double d = (f.position_m - *previous_subgoal_m).norm();
      if (d <= match_distance_m) {
        match = f;
        match_distance_m = d;
      }
    }
  }
  if (!match) return std::nullopt;
  const double match_to_goal_m = to_goal(match->position_m);
  if (!std::isfinite(match_to_goal_m)) return std::nullopt;  // walled off since it was chosen
  double best_global_to_goal_m = std::numeric_limits<double>::infinity();
  for (const Frontier& f : global) best_global_to_goal_m = std::min(best_global_to_goal_m, to_goal(f.position_m));
  if (match_to_goal_m > best_global_to_goal_m + switch_margin_m) return std::nullopt;
  return match;
}

StageDecision SelectStage(const Vec2& robot_m, const GoalDistance& to_goal, const std::vector<Frontier>& local,
                          const std::vector<Frontier>& global, double beta1_m, double beta2_m, StageMargin margin) {
  StageDecision decision;
  decision.best_local = ClosestToGoal(local, to_goal);  // line 5
  if (!decision.best_local) {  // Alg. 1 lines 2-4 (no local frontier that leads anywhere)
    decision.stage = Stage::kReplanning;
    return decision;
  }
  const Vec2& f_hat = local[*decision.best_local].position_m;
  const double hat_to_robot = (f_hat - robot_m).norm();
  const double hat_to_goal = to_goal(f_hat);
  for (std::size_t i = 0; i < global.size(); ++i) {  // lines 7-14
    const Vec2& f = global[i].position_m;
    const double f_to_goal = to_goal(f);
    if (!std::isfinite(f_to_goal)) continue;
    const double f_to_robot = (f - robot_m).norm();
    bool better = false;
    switch (margin) {
      case StageMargin::kLiteral: better = hat_to_goal + beta2_m > f_to_goal; break;
      case StageMargin::kFavourReactive: better = f_to_goal + beta2_m < hat_to_goal; break;
      case StageMargin::kCostToGo: better = f_to_robot + f_to_goal + beta2_m < hat_to_robot + hat_to_goal; break;
    }
    if (hat_to_robot + beta1_m < f_to_robot && better) {
      decision.stage = Stage::kReplanning;
      decision.trigger_global = i;
      return decision;
    }
  }
  decision.stage = Stage::kReactive;
  return decision;
}

}  // namespace fpas::planner
