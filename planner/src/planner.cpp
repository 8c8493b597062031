#include "fpas/planner/planner.h"

#include "fpas/common/error.h"
#include "fpas/planner/far_planner.h"
#include "fpas/planner/fpas_planner.h"
#include "fpas/planner/grid_planner.h"
#include "fpas/planner/oracle_planner.h"

namespace fpas::planner {

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kPathFound:
      return "path_found";
    case PlanStatus::kGoalReached:
      return "goal_reached";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kUnreachable:
      return "unreachable";
  }
  return "?";
}

std::vector<std::string> PlannerNames() {
  return {"fpas", "fpas-paper", "fpas-fixed", "dsvp-rrt", "far", "grid", "oracle"};
}

FpasOptions WithPaperStageRules(FpasOptions options) {
  options.stage_margin = StageMargin::kLiteral;
  options.subgoal_switch_margin_m = 0.0;
  options.stage_dwell_m = 0.0;
  return options;
}

bool NeedsGroundTruth(std::string_view name) { return name == "oracle"; }

std::unique_ptr<Planner> MakePlanner(std::string_view name, const FpasOptions& options, const PlannerPrior& prior) {
  if (name == "fpas") return std::make_unique<FpasPlanner>(options, "fpas");
  if (name == "fpas-paper") return std::make_unique<FpasPlanner>(WithPaperStageRules(options), "fpas-paper");
  if (name == "fpas-fixed") {
    FpasOptions fixed = options;
    fixed.adaptive_sampling = false;
    return std::make_unique<FpasPlanner>(fixed, "fpas-fixed");
  }
  if (name == "dsvp-rrt") {
    FpasOptions dsvp = options;
    dsvp.adaptive_sampling = false;
    dsvp.graph_rule = FpasOptions::GraphRule::kDsvp;
    return std::make_unique<FpasPlanner>(dsvp, "dsvp-rrt");
  }
  const SharedPlannerOptions shared = SharedPlannerOptions::From(options);
  if (name == "far") return std::make_unique<FarPlanner>(shared);
  if (name == "grid") return std::make_unique<GridPlanner>(shared);
  if (name == "oracle") {
    if (prior.ground_truth_obstacles == nullptr) {
      throw InputError("planner 'oracle' needs the world's ground truth (PlannerPrior::ground_truth_obstacles)");
    }
    return std::make_unique<OraclePlanner>(shared, *prior.ground_truth_obstacles);
  }
  std::string known;
  for (const auto& n : PlannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace fpas::planner
