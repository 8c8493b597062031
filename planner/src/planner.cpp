#include "fpas/planner/planner.h"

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

}  // namespace fpas::planner
