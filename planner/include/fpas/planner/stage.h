#pragma once
// Which part of a planner produced a path: FPAS's stages (Alg. 1), or kDirectToGoal for a path
// straight to the goal (and for every path of the baselines, which have no stages). Its own
// header so the planner interface (planner.h) does not depend on FPAS's equations.

namespace fpas::planner {

enum class Stage { kNone, kReactive, kReplanning, kDirectToGoal };
const char* ToString(Stage stage);

}  // namespace fpas::planner
