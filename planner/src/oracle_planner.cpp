#include "fpas/planner/oracle_planner.h"

#include <limits>

#include "fpas/common/error.h"

namespace fpas::planner {

OraclePlanner::OraclePlanner(const OccupancyGrid2& ground_truth_obstacles, const OracleOptions& options)
    : CyclePlanner(options.shared, "oracle", /*free_space_view=*/false), options_(options) {
  if (ground_truth_obstacles.cols <= 0 || ground_truth_obstacles.rows <= 0 ||
      ground_truth_obstacles.occupied.size() !=
          static_cast<std::size_t>(ground_truth_obstacles.cols) * ground_truth_obstacles.rows) {
    throw InputError("oracle: the ground-truth grid is empty or its size does not match cols x rows");
  }
  if (!(options.min_inflation_radius_m >= 0.0) || !(options.inflation_radius_m >= options.min_inflation_radius_m) ||
      !(options.replan_deviation_m > 0.0) || !(options.prefer_roomy_ratio > 0.0 && options.prefer_roomy_ratio <= 1.0)) {
    throw InputError(
        "OracleOptions: need inflation_radius_m >= min_inflation_radius_m >= 0, replan_deviation_m > 0 and "
        "prefer_roomy_ratio in (0, 1]");
  }
  inflated_ = Inflate(ground_truth_obstacles, options.inflation_radius_m);
  min_inflated_ = Inflate(ground_truth_obstacles, options.min_inflation_radius_m);
}

std::optional<Path2> OraclePlanner::PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) {
  // Where the vehicle is along the plan: the nearest segment at or after the last one.
  double deviation_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = progress_; i + 1 < planned_.size(); ++i) {
    const Vec2 a = planned_[i], b = planned_[i + 1];
    const double d = (a + ProjectOntoSegment(vehicle_m, a, b) * (b - a) - vehicle_m).norm();
    if (d < deviation_m) deviation_m = d, progress_ = i;
  }
  if (new_goal || planned_.size() < 2 || deviation_m > options_.replan_deviation_m) {
    planned_.clear();
    progress_ = 0;
    // The roomy path unless the tight one is clearly shorter (a narrow passage worth taking).
    ShortestPathResult best;
    for (const OccupancyGrid2* truth : {&inflated_, &min_inflated_}) {
      const std::optional<Vec2> start = NearestFreeCell(*truth, vehicle_m, options_.start_escape_radius_m);
      const std::optional<Vec2> target = NearestFreeCell(*truth, goal_m, shared_options().goal_tolerance_m);
      if (!start || !target) continue;
      ShortestPathResult found = ShortestPath(*truth, *start, *target);
      if (!found.reachable) continue;
      if ((*start - vehicle_m).norm() > 1e-9) {
        found.path.insert(found.path.begin(), vehicle_m);
        found.length_m += (*start - vehicle_m).norm();
      }
      if (!best.reachable || found.length_m < options_.prefer_roomy_ratio * best.length_m) best = std::move(found);
    }
    if (!best.reachable) return std::nullopt;
    ++plans_;
    planned_ = std::move(best.path);
  }
  Path2 rest{vehicle_m};
  rest.insert(rest.end(), planned_.begin() + static_cast<std::ptrdiff_t>(progress_) + 1, planned_.end());
  return rest;
}

bool OraclePlanner::PathStillUsable(const Path2&) const { return true; }  // the truth does not change

}  // namespace fpas::planner
