#include "fpas/planner/planner.h"

#include "fpas/common/error.h"
#include "fpas/planner/fpas_planner.h"

namespace fpas::planner {

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kPathFound: return "path_found";
    case PlanStatus::kGoalReached: return "goal_reached";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kUnreachable: return "unreachable";
  }
  return "?";
}

std::vector<std::string> PlannerNames() { return {"fpas", "fpas-fixed"}; }

std::unique_ptr<Planner> MakePlanner(std::string_view name, const FpasOptions& options) {
  if (name == "fpas") return std::make_unique<FpasPlanner>(options, "fpas");
  if (name == "fpas-fixed") {
    FpasOptions fixed = options;
    fixed.adaptive_sampling = false;
    return std::make_unique<FpasPlanner>(fixed, "fpas-fixed");
  }
  std::string known;
  for (const auto& n : PlannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace fpas::planner
