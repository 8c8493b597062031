#include "fpas/planner/registry.h"

#include <array>

#include "fpas/common/error.h"

namespace fpas::planner {

namespace {

template <class Options>
Options WithShared(Options options, const SharedPlannerOptions& shared) {
  options.shared = shared;
  return options;
}

std::unique_ptr<Planner> MakeFpas(const PlannerConfig& config, const PlannerPrior&) {
  return std::make_unique<FpasPlanner>(config.Fpas(), "fpas");
}
std::unique_ptr<Planner> MakeFpasPaper(const PlannerConfig& config, const PlannerPrior&) {
  return std::make_unique<FpasPlanner>(WithPaperStageRules(config.Fpas()), "fpas-paper");
}
std::unique_ptr<Planner> MakeFpasFixed(const PlannerConfig& config, const PlannerPrior&) {
  FpasOptions fixed = config.Fpas();
  fixed.adaptive_sampling = false;
  return std::make_unique<FpasPlanner>(fixed, "fpas-fixed");
}
std::unique_ptr<Planner> MakeDsvpRrt(const PlannerConfig& config, const PlannerPrior&) {
  FpasOptions dsvp = config.Fpas();
  dsvp.adaptive_sampling = false;
  dsvp.graph_rule = FpasOptions::GraphRule::kDsvp;
  return std::make_unique<FpasPlanner>(dsvp, "dsvp-rrt");
}
std::unique_ptr<Planner> MakeFar(const PlannerConfig& config, const PlannerPrior&) {
  return std::make_unique<FarPlanner>(config.Far());
}
std::unique_ptr<Planner> MakeGrid(const PlannerConfig& config, const PlannerPrior&) {
  return std::make_unique<GridPlanner>(config.Grid());
}
std::unique_ptr<Planner> MakeOracle(const PlannerConfig& config, const PlannerPrior& prior) {
  if (prior.ground_truth_obstacles == nullptr) {
    throw InputError("planner 'oracle' needs the world's ground truth (PlannerPrior::ground_truth_obstacles)");
  }
  return std::make_unique<OraclePlanner>(*prior.ground_truth_obstacles, config.Oracle());
}

constexpr std::array<PlannerInfo, 7> kPlanners{{
    {"fpas", "FPAS with this project's stage selection (cost-to-go, subgoal commitment, stage dwell)", false, MakeFpas},
    {"fpas-paper", "FPAS with Alg. 1 and the subgoal choice exactly as the paper prints them", false, MakeFpasPaper},
    {"fpas-fixed", "FPAS with openness ignored (fixed graph spacing): the adaptive-sampling ablation", false,
     MakeFpasFixed},
    {"dsvp-rrt", "FPAS's tree, objective and stages with DSVP's fixed-spacing global graph", false, MakeDsvpRrt},
    {"far", "a visibility-graph planner in the spirit of FAR", false, MakeFar},
    {"grid", "D* Lite on the 2.5D grid under the free-space assumption", false, MakeGrid},
    {"oracle", "the omniscient optimum on the world's ground truth (a reference line)", true, MakeOracle},
}};

}  // namespace

FpasOptions PlannerConfig::Fpas() const { return WithShared(fpas, shared); }
FarOptions PlannerConfig::Far() const { return WithShared(far, shared); }
GridPlannerOptions PlannerConfig::Grid() const { return WithShared(grid, shared); }
OracleOptions PlannerConfig::Oracle() const { return WithShared(oracle, shared); }

std::span<const PlannerInfo> Planners() { return kPlanners; }

std::vector<std::string> PlannerNames() {
  std::vector<std::string> names;
  for (const PlannerInfo& info : kPlanners) names.emplace_back(info.name);
  return names;
}

const PlannerInfo* FindPlanner(std::string_view name) {
  for (const PlannerInfo& info : kPlanners) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

bool NeedsGroundTruth(std::string_view name) {
  const PlannerInfo* info = FindPlanner(name);
  return info != nullptr && info->needs_ground_truth;
}

std::unique_ptr<Planner> MakePlanner(std::string_view name, const PlannerConfig& config, const PlannerPrior& prior) {
  if (const PlannerInfo* info = FindPlanner(name)) return info->make(config, prior);
  std::string known;
  for (const auto& n : PlannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

FpasOptions WithPaperStageRules(FpasOptions options) {
  options.stage_margin = StageMargin::kLiteral;
  options.subgoal_switch_margin_m = 0.0;
  options.stage_dwell_m = 0.0;
  options.goal_distance = FpasOptions::GoalDistanceRule::kStraightLine;
  return options;
}

}  // namespace fpas::planner
