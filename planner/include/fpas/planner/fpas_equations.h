#pragma once
// The FPAS paper's decision rules as pure functions (Alg. 1, Eq. 2-8), so each is unit-tested on
// its own and reusable by the baselines. docs/algorithm.md maps every equation to these.

#include <functional>
#include <optional>
#include <vector>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/planner/frontiers.h"
#include "fpas/planner/stage.h"

namespace fpas::planner {

/// How far a point is from the goal, in metres: the straight line (the paper's dist(., g)), or the
/// optimistic drive through the map (CostToGoField). Infinite where the known map walls the point
/// off from the goal: such a frontier leads nowhere.
using GoalDistance = std::function<double(const Vec2&)>;
GoalDistance StraightLineTo(const Vec2& goal_m);

/// Eq. 3: S(x) = k1 (1 / (1 + exp(-x / k2)) - 1/2). Rises from 0 at x = 0 to k1 / 2.
double Sigmoid(double x_m, double k1, double k2_m);

/// Eq. 2: GoalDist(P) = PathLength(P) + dist(n_end, g), with dist(n_end, g) given (a GoalDistance's)
/// or the straight line.
inline double GoalDist(double path_length_m, double end_to_goal_m) { return path_length_m + end_to_goal_m; }
double GoalDist(double path_length_m, const Vec2& path_end_m, const Vec2& goal_m);

/// Eq. 4: Obj(P) = I(P) S(dist(n0, g)) - GoalDist(P).
double Objective(double path_gain, double sigmoid_value, double goal_dist_m);

/// Eq. 7: Open = N_local / N_max, clamped to [0, 1] (N_max is a design estimate, not a bound).
double Openness(std::size_t n_local, double n_max);

/// Eq. 8: a candidate at distance d from its nearest graph node is added iff
/// delta_min (1 + open) < d < delta_max (1 + open).
bool AdaptiveSpacingAccepts(double distance_m, double delta_min_m, double delta_max_m, double openness);

/// How Alg. 1 applies its goal-distance margin beta2.
///  kLiteral: the printed line, dist(F_hat, g) + beta2 > dist(F_i, g): a global frontier up to
///            beta2 *farther* from the goal than F_hat still triggers replanning.
///  kFavourReactive: the text's intent ("to prioritize the reactive planning stage and prevent
///            frequent switching"): F_i must be closer to the goal than F_hat by more than beta2,
///            dist(F_i, g) + beta2 < dist(F_hat, g).
///  kCostToGo: F_i must promise a shorter drive, going there first and then straight on:
///            dist(robot, F_i) + dist(F_i, g) + beta2 < dist(robot, F_hat) + dist(F_hat, g);
///            and the replanning stage tries global frontiers in that order too. A frontier a
///            few metres nearer the goal but 150 m behind the vehicle no longer wins (the forest's
///            third leg under the paper's rule).
enum class StageMargin { kLiteral, kFavourReactive, kCostToGo };
const char* ToString(StageMargin margin);

}  // namespace fpas::planner

template <>
struct fpas::EnumNames<fpas::planner::StageMargin> {
  static constexpr std::array<std::pair<planner::StageMargin, std::string_view>, 3> kNames{{
      {planner::StageMargin::kLiteral, "literal"},
      {planner::StageMargin::kFavourReactive, "favour-reactive"},
      {planner::StageMargin::kCostToGo, "cost-to-go"},
  }};
};

namespace fpas::planner {

/// Alg. 1: replanning when there is no local frontier, or when some global frontier F_i satisfies
/// dist(F_hat, robot) + beta1 < dist(F_i, robot) and the beta2 test of `margin`, where F_hat is
/// the local frontier closest to the goal.
struct StageDecision {
  Stage stage = Stage::kReplanning;
  std::optional<std::size_t> best_local;   ///< index of F_hat in the local set
  std::optional<std::size_t> trigger_global;  ///< the global frontier that triggered replanning
};
/// Stage dwell (FpasOptions::stage_dwell_m): the stage to run this cycle given the one Alg. 1
/// wants and the one held since the last switch. The held stage wins while the vehicle has moved
/// less than dwell_m since the switch and fewer than dwell_max_cycles cycles have passed, unless
/// it is the reactive stage and there is no local frontier left to explore. dwell_m = 0: `wanted`.
Stage StageAfterDwell(Stage wanted, Stage held, double moved_since_switch_m, int cycles_since_switch,
                      bool have_local_frontier, double dwell_m, int dwell_max_cycles);

/// Subgoal commitment (FpasOptions::subgoal_switch_margin_m): the frontier the last replanning
/// path led to, if a frontier (global, or local again as the vehicle nears it) still lies within
/// match_radius_m of it and no global frontier is closer to the goal by more than switch_margin_m.
std::optional<Frontier> CommittedSubgoal(const std::optional<Vec2>& previous_subgoal_m, const std::vector<Frontier>& global,
                                         const std::vector<Frontier>& local, const GoalDistance& to_goal,
                                         double match_radius_m, double switch_margin_m);
inline std::optional<Frontier> CommittedSubgoal(const std::optional<Vec2>& previous_subgoal_m,
                                                const std::vector<Frontier>& global, const std::vector<Frontier>& local,
                                                const Vec2& goal_m, double match_radius_m, double switch_margin_m) {
  return CommittedSubgoal(previous_subgoal_m, global, local, StraightLineTo(goal_m), match_radius_m, switch_margin_m);
}

/// Every rule below reads dist(., g) through a GoalDistance; the Vec2 overloads are the straight
/// line. Frontiers at an infinite distance are never chosen (not as F_hat, not as a trigger, not
/// as a subgoal): with no local frontier left at a finite distance, Alg. 1 replans.
StageDecision SelectStage(const Vec2& robot_m, const GoalDistance& to_goal, const std::vector<Frontier>& local,
                          const std::vector<Frontier>& global, double beta1_m, double beta2_m, StageMargin margin);
inline StageDecision SelectStage(const Vec2& robot_m, const Vec2& goal_m, const std::vector<Frontier>& local,
                                 const std::vector<Frontier>& global, double beta1_m, double beta2_m,
                                 StageMargin margin = StageMargin::kLiteral) {
  return SelectStage(robot_m, StraightLineTo(goal_m), local, global, beta1_m, beta2_m, margin);
}

/// Eq. 6: index of the frontier closest to the goal (nullopt for an empty set); `skip` marks
/// frontiers already found unreachable this cycle.
std::optional<std::size_t> ClosestToGoal(const std::vector<Frontier>& frontiers, const GoalDistance& to_goal,
                                         const std::vector<bool>& skip = {});
inline std::optional<std::size_t> ClosestToGoal(const std::vector<Frontier>& frontiers, const Vec2& goal_m,
                                                const std::vector<bool>& skip = {}) {
  return ClosestToGoal(frontiers, StraightLineTo(goal_m), skip);
}
/// The frontier with the least dist(robot, F) + dist(F, g) (StageMargin::kCostToGo), skipping `skip`.
std::optional<std::size_t> LeastCostToGo(const std::vector<Frontier>& frontiers, const Vec2& robot_m,
                                         const GoalDistance& to_goal, const std::vector<bool>& skip = {});
inline std::optional<std::size_t> LeastCostToGo(const std::vector<Frontier>& frontiers, const Vec2& robot_m,
                                                const Vec2& goal_m, const std::vector<bool>& skip = {}) {
  return LeastCostToGo(frontiers, robot_m, StraightLineTo(goal_m), skip);
}

}  // namespace fpas::planner
