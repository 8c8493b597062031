#pragma once
// FPAS: frontier-based path planning with adaptive sampling (the paper's Alg. 1-3, Eq. 1-8).
// Every parameter lives in FpasOptions; docs/algorithm.md says how each default was chosen.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "fpas/common/rng.h"
#include "fpas/planner/cost_to_go.h"
#include "fpas/planner/cycle_planner.h"
#include "fpas/planner/dsvp_graph.h"
#include "fpas/planner/dynamic_rrt.h"
#include "fpas/planner/frontiers.h"
#include "fpas/planner/gain.h"
#include "fpas/planner/graph.h"
#include "fpas/planner/fpas_equations.h"
#include "fpas/planner/planner.h"
#include "fpas/planner/planner_options.h"

namespace fpas::planner {

struct FpasOptions {
  /// The map, goal tolerance, path spacing, commitment (here: the reactive stage's bonus for the
  /// tree node chosen last cycle), unreachable rule and seed (the RRT's sampling).
  SharedPlannerOptions shared;
  FrontierOptions frontiers;
  RrtOptions rrt;
  GainOptions gain;

  /// Eq. 3 scale: S saturates at k1 / 2 per gain cell. With paths summing ~10^3 visible unknown
  /// cells, k1 = 0.01 makes a fully informative path worth at most ~5-15 m of detour.
  double k1 = 0.01;
  /// Eq. 3 distance scale: gain's weight is 46% of its maximum k2_m from the goal, 10% at 0.2 k2.
  double k2_m = 10.0;
  /// Alg. 1 margins: a global frontier triggers replanning only if it is more than beta1_m farther
  /// from the robot than F_hat (so near-local ones do not) and less than beta2_m farther from the
  /// goal than F_hat (literal reading of Alg. 1; see docs/algorithm.md).
  double beta1_m = 5.0;
  double beta2_m = 1.0;
  /// Which way Alg. 1's beta2 test reads (fpas_equations.h). kCostToGo by default: 26% shorter
  /// forest runs than the literal rule over 10 seeds (docs/results.md); `fpas-paper` keeps it literal.
  StageMargin stage_margin = StageMargin::kCostToGo;
  /// What dist(., g) means in Alg. 1's test, Eq. 2's GoalDist, Eq. 6's subgoal order and the
  /// subgoal commitment: kMap, the optimistic drive through the map (cost_to_go.h: corridors, not
  /// lines through walls; a frontier the map walls off is dropped, and the goal is declared
  /// unreachable only when the map encloses it or no frontier is left); kStraightLine, the paper's
  /// Euclidean distance (`fpas-paper`).
  enum class GoalDistanceRule { kStraightLine, kMap };
  GoalDistanceRule goal_distance = GoalDistanceRule::kMap;
  /// kMap's search window: the world's bounds when at most this many cells, else the box around
  /// vehicle and goal grown by cost_to_go_margin_m.
  double cost_to_go_margin_m = 40.0;
  std::size_t cost_to_go_max_cells = 2'000'000;
  /// kMap: cells re-priced per cycle at most when the map changes (CostToGoField's repair budget;
  /// about 1 ms of work on the 2-core VM). The rest waits for the next cycles.
  std::size_t cost_to_go_repair_budget = 2000;
  /// kMap: cells within this of a confirmed obstacle cost more in the field, by this factor per
  /// metre (the grid baseline's caution zone, Nav2's inflation cost): the drive the replanning
  /// stage follows keeps off the walls where there is room, and path shortcuts do not bring it
  /// back against them. 0.8 m: twice the map's inflation radius, as `grid`.
  double cost_to_go_caution_radius_m = 0.8;
  double cost_to_go_caution_cost_factor = 1.0;
  /// Subgoal commitment: replanning keeps driving to the frontier it chose last time (while it is
  /// still a frontier, global or local again, and reachable) unless another global frontier is
  /// closer to the goal by more than this. Without it two near-tied frontiers on opposite sides
  /// swap the heading every cycle (the tunnel: 120 s at one corner between two frontiers 0.06 m
  /// apart in goal distance, one flickering between local and global). 0 = re-pick every cycle,
  /// as the paper (`fpas-paper`).
  double subgoal_switch_margin_m = 3.0;
  /// Stage dwell: once the stage switches (reactive <-> replanning), Alg. 1's new choice is held
  /// until the vehicle has moved stage_dwell_m from the switch, or for stage_dwell_max_cycles
  /// cycles if it cannot. Alg. 1's tests are knife-edge in the vehicle's position: in the tunnel
  /// they flipped every 0.4 s as the car rocked 0.3 m, each flip reversing its heading, and it
  /// never got anywhere; cost-to-go's test is as sharp. 0 = the paper's per-cycle choice
  /// (`fpas-paper`).
  double stage_dwell_m = 3.0;
  int stage_dwell_max_cycles = 25;
  /// A remembered subgoal still counts as a frontier if one lies within this distance of it
  /// (frontier clusters' centroids shift a little as the map grows).
  double subgoal_match_radius_m = 2.0;
  /// Eq. 8 spacing thresholds: DSVP's graph spacing (1 m) and edge radius (3 m); with
  /// openness -> 1 they double (2 m / 6 m, DSVP's longest edge).
  double delta_min_m = 1.0;
  double delta_max_m = 3.0;
  /// Eq. 7 N_max: local frontier bins on the sensor-range circle, 2 pi 16 m / 2 m ~ 50.
  double n_max = 50.0;
  /// false: openness is ignored (spacing fixed at delta_min / delta_max): the fpas-fixed ablation.
  bool adaptive_sampling = true;
  /// How the global graph grows: FPAS's Eq. 8, or DSVP's rules (the dsvp-rrt baseline: same
  /// tree, objective and stages, DSVP's fixed-spacing graph; docs/baselines.md).
  enum class GraphRule { kFpas, kDsvp };
  GraphRule graph_rule = GraphRule::kFpas;
  /// DSVP's graph rules (graph_rule = kDsvp only).
  DsvpGraphOptions dsvp_graph;
  /// A replanning subgoal is served by the graph node nearest it within this radius.
  double subgoal_connect_radius_m = 8.0;
  /// Global frontiers tried per cycle (nearest the goal first) before giving up this cycle.
  int max_subgoal_attempts = 5;

  template <class V>
  void VisitFields(V& v) {
    v.Section("shared", shared);
    VisitOwnFields(v);
  }
  template <class V>
  void VisitOwnFields(V& v) {
    v.Section("frontiers", frontiers);
    v.Section("rrt", rrt);
    v.Section("gain", gain);
    v(FieldInfo{"k1", "Eq. 3 scale of the gain's weight", 0.0}, k1);
    v(FieldInfo{"k2_m", "Eq. 3 distance scale (m)", 1e-3}, k2_m);
    v(FieldInfo{"beta1_m", "Alg. 1: a global frontier must be this much farther from the robot than F_hat (m)"}, beta1_m);
    v(FieldInfo{"beta2_m", "Alg. 1: the goal-distance margin of stage_margin's test (m)"}, beta2_m);
    v(FieldInfo{"stage_margin", "how Alg. 1's beta2 test reads"}, stage_margin);
    v(FieldInfo{"goal_distance", "dist(., g): straight-line (the paper) or map (the drive through the map)"},
      goal_distance);
    v(FieldInfo{"cost_to_go_margin_m", "goal_distance map: the search box around vehicle and goal grows by this (m)", 1e-3},
      cost_to_go_margin_m);
    v(FieldInfo{"cost_to_go_max_cells", "goal_distance map: the world's bounds are the window when at most this many cells",
                1, 1e9},
      cost_to_go_max_cells);
    v(FieldInfo{"cost_to_go_repair_budget", "goal_distance map: cells re-priced per cycle at most", 1, 1e12},
      cost_to_go_repair_budget);
    v(FieldInfo{"cost_to_go_caution_radius_m", "goal_distance map: cells this near a confirmed obstacle cost more (m; 0 = none)",
                0.0},
      cost_to_go_caution_radius_m);
    v(FieldInfo{"cost_to_go_caution_cost_factor", "goal_distance map: extra cost of a move between caution cells, per metre",
                0.0},
      cost_to_go_caution_cost_factor);
    v(FieldInfo{"subgoal_switch_margin_m", "keep the replanning subgoal unless another is this much closer to the goal (m)",
                0.0},
      subgoal_switch_margin_m);
    v(FieldInfo{"stage_dwell_m", "hold a new stage until the vehicle has moved this far (m; 0 = per-cycle choice)", 0.0},
      stage_dwell_m);
    v(FieldInfo{"stage_dwell_max_cycles", "...or for at most this many cycles", 0, 1e9}, stage_dwell_max_cycles);
    v(FieldInfo{"subgoal_match_radius_m", "a remembered subgoal is still a frontier if one lies within this (m)", 0.0},
      subgoal_match_radius_m);
    v(FieldInfo{"delta_min_m", "Eq. 8 graph spacing threshold (m; < delta_max_m)", 1e-3}, delta_min_m);
    v(FieldInfo{"delta_max_m", "Eq. 8 graph edge threshold (m; > delta_min_m)", 1e-3}, delta_max_m);
    v(FieldInfo{"n_max", "Eq. 7 N_max: local frontiers at openness 1", 1e-3}, n_max);
    v(FieldInfo{"adaptive_sampling", "false: openness ignored (the fpas-fixed ablation)"}, adaptive_sampling);
    v(FieldInfo{"graph_rule", "how the global graph grows: fpas (Eq. 8) or dsvp"}, graph_rule);
    v.Section("dsvp_graph", dsvp_graph);
    v(FieldInfo{"subgoal_connect_radius_m", "a subgoal is served by a graph node within this (m)", 0.0},
      subgoal_connect_radius_m);
    v(FieldInfo{"max_subgoal_attempts", "global frontiers tried per cycle", 0, 1e9}, max_subgoal_attempts);
  }
};

}  // namespace fpas::planner

template <>
struct fpas::EnumNames<fpas::planner::FpasOptions::GoalDistanceRule> {
  static constexpr std::array<std::pair<planner::FpasOptions::GoalDistanceRule, std::string_view>, 2> kNames{{
      {planner::FpasOptions::GoalDistanceRule::kStraightLine, "straight-line"},
      {planner::FpasOptions::GoalDistanceRule::kMap, "map"},
  }};
};

template <>
struct fpas::EnumNames<fpas::planner::FpasOptions::GraphRule> {
  static constexpr std::array<std::pair<planner::FpasOptions::GraphRule, std::string_view>, 2> kNames{{
      {planner::FpasOptions::GraphRule::kFpas, "fpas"},
      {planner::FpasOptions::GraphRule::kDsvp, "dsvp"},
  }};
};

namespace fpas::planner {

class FpasPlanner final : public CyclePlanner {
 public:
  explicit FpasPlanner(const FpasOptions& options = {}, std::string name = "fpas");

  const FrontierDetector& Frontiers() const { return frontiers_; }
  const DynamicRrt& Tree() const { return tree_; }
  const Graph& GlobalGraph() const { return graph_; }
  const FpasOptions& options() const { return options_; }
  /// The cost-to-go field (goal_distance map), else nullptr.
  const CostToGoField* CostToGo() const { return cost_to_go_ ? &*cost_to_go_ : nullptr; }

 private:
  // The cycle skeleton is CyclePlanner's; what FPAS does differently there:
  //  - PlanPath is Alg. 1-3 (frontiers, tree, graph, stage choice and dwell); PathStage reports
  //    the stage it ran.
  //  - FinishPath shortcuts the path through traversable straight lines before resampling.
  //  - KeepsCommittedPath is false: FPAS commits inside its stages (the reactive stage's bonus for
  //    the previous target, the replanning stage's subgoal commitment), and the path it finds is
  //    always taken.
  //  - A previous path driven on after a failed search reports the previous cycle's stage
  //    (ReusedPathStage), and is usable while every segment stays traversable on the 2.5D grid.
  std::optional<Path2> PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) override;
  bool PathStillUsable(const Path2& path) const override;
  Stage PathStage() const override { return path_stage_; }
  Stage ReusedPathStage() const override { return diagnostics_.stage; }
  Path2 FinishPath(const Path2& path) const override;
  bool KeepsCommittedPath() const override { return false; }
  void OnNewGoal() override;
  void FillDiagnostics() override;
  std::optional<std::string> UnreachableReason() const override;
  bool VerdictBeforeReuse() const override { return cost_to_go_.has_value(); }

  std::optional<Path2> DirectPath(const Vec2& vehicle_m, const Vec2& goal_requested_m);
  std::optional<Path2> ReactiveStage(const Vec2& vehicle_m, const Vec2& goal_m);
  std::optional<Path2> ReplanningStage(const Vec2& vehicle_m);
  /// goal_distance map, when neither stage has a path: the known part of the optimistic drive to
  /// the goal, up to the frontier where it enters unknown space.
  std::optional<Path2> CostToGoPath(const Vec2& vehicle_m) const;
  /// The optimistic drive from p to the goal (goal_distance map, where the field covers p), else
  /// the straight line.
  double ToGoal(const Vec2& p_m) const;
  std::optional<Path2> PathToSubgoal(const std::vector<int>& starts, const Vec2& vehicle_m, const Frontier& subgoal);
  std::optional<Path2> KnownPathToSubgoal(const Vec2& vehicle_m, const Frontier& subgoal);
  void UpdateGlobalGraph(const Vec2& vehicle_m, double openness);
  void TryAddGraphNode(const Vec3& p, double openness);
  std::vector<int> GraphStartNodes(const Vec2& from_m) const;
  /// starts: GraphStartNodes(from_m), computed once by the caller for all its searches.
  std::optional<Path2> GraphPath(const std::vector<int>& starts, const Vec2& from_m, const Vec2& to_m, double to_radius_m);

  FpasOptions options_;
  FrontierDetector frontiers_;
  DynamicRrt tree_;
  GainEvaluator gain_;
  Graph graph_;
  std::optional<std::uint64_t> diagnostics_graph_revision_;  // the graph's revision the diagnostics hold
  DsvpGraphBuilder dsvp_graph_;
  Rng rng_;
  std::optional<CostToGoField> cost_to_go_;  // goal_distance map only
  Vec2 goal_m_ = Vec2::Zero();               // this cycle's goal, for ToGoal
  std::optional<std::string> unreachable_reason_;  // this cycle's, when the goal looks out of reach
  Stage path_stage_ = Stage::kNone;         // the stage of the path PlanPath returned last
  std::optional<Vec2> previous_target_m_;  // end node of the last reactive path
  static constexpr std::size_t kMaxAbandonedTargets = 16;
  static constexpr std::size_t kMaxDriveCells = 20000;  // 6 km of 0.3 m cells: longer is a cycle
  std::vector<Vec2> abandoned_targets_m_;   // reactive targets given up since the last one reached
  std::optional<Vec2> drive_exit_m_;        // where the replanning stage's drive leaves known space
  std::optional<Vec2> previous_subgoal_m_;  // the frontier the last replanning path led to
  Stage dwell_stage_ = Stage::kNone;        // the stage being held (stage_dwell_m)
  Vec2 dwell_anchor_m_ = Vec2::Zero();      // where the vehicle was when it switched to it
  int dwell_cycles_ = 0;
};

}  // namespace fpas::planner
