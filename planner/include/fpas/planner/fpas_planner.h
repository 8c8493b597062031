#pragma once
// FPAS: frontier-based path planning with adaptive sampling (the paper's Alg. 1-3, Eq. 1-8).
// Every parameter lives in FpasOptions; docs/algorithm.md says how each default was chosen.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "fpas/common/rng.h"
#include "fpas/planner/dsvp_graph.h"
#include "fpas/planner/dynamic_rrt.h"
#include "fpas/planner/frontiers.h"
#include "fpas/planner/gain.h"
#include "fpas/planner/graph.h"
#include "fpas/planner/planner.h"

namespace fpas::planner {

struct FpasOptions {
  MapOptions map;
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
  enum class GraphRule { kFpas, kDsvp } graph_rule = GraphRule::kFpas;
  /// DSVP's graph rules (graph_rule = kDsvp only).
  DsvpGraphOptions dsvp_graph;
  /// A replanning subgoal is served by the graph node nearest it within this radius.
  double subgoal_connect_radius_m = 8.0;
  /// Global frontiers tried per cycle (nearest the goal first) before giving up this cycle.
  int max_subgoal_attempts = 5;

  /// The vehicle is at the goal within this distance.
  double goal_tolerance_m = 1.0;
  /// Consecutive cycles without a new path before the goal is declared unreachable, counted only
  /// once the previous path is used up or blocked (6 s at 5 Hz: the map settles after a turn).
  int unreachable_after_cycles = 30;
  /// Reactive stage: the tree node chosen last cycle gets this bonus on Obj (metres of GoalDist),
  /// so near-equal random paths do not make the heading flicker. 0 = the paper's plain argmax.
  double path_commitment_m = 2.0;
  /// Returned paths are shortcut (traversable shortcuts only) and resampled to this spacing.
  double path_spacing_m = 1.0;
  /// Seed of the planner's only RNG (the RRT's sampling).
  std::uint64_t seed = 1;
};

class FpasPlanner final : public Planner {
 public:
  explicit FpasPlanner(const FpasOptions& options = {}, std::string name = "fpas");

  void UpdateMap(const PointScan& scan, const Pose2& pose_estimate) override;
  PlanResult Plan(const Pose2& pose_estimate, const Vec2& goal_m) override;
  const PlannerDiagnostics& Diagnostics() const override { return diagnostics_; }
  const OccupancyMap& Map() const override { return map_; }
  void SaveMap(const std::string& path) override { map_.WriteBinary(path); }
  std::string_view Name() const override { return name_; }

  /// For tests and prior maps: write the 2.5D view or voxels directly.
  OccupancyMap& MutableMap() { return map_; }
  const FrontierDetector& Frontiers() const { return frontiers_; }
  const DynamicRrt& Tree() const { return tree_; }
  const Graph& GlobalGraph() const { return graph_; }
  const FpasOptions& options() const { return options_; }

 private:
  std::optional<Path2> DirectPath(const Vec2& vehicle_m, const Vec2& goal_requested_m);
  std::optional<Path2> ReactiveStage(const Vec2& vehicle_m, const Vec2& goal_m);
  std::optional<Path2> ReplanningStage(const Vec2& vehicle_m, const Vec2& goal_m);
  std::optional<Path2> PathToSubgoal(const std::vector<int>& starts, const Vec2& vehicle_m, const Frontier& subgoal);
  void UpdateGlobalGraph(const Vec2& vehicle_m, double openness);
  void TryAddGraphNode(const Vec3& p, double openness);
  std::vector<int> GraphStartNodes(const Vec2& from_m) const;
  /// starts: GraphStartNodes(from_m), computed once by the caller for all its searches.
  std::optional<Path2> GraphPath(const std::vector<int>& starts, const Vec2& from_m, const Vec2& to_m, double to_radius_m);
  Path2 Finish(Path2 path) const;
  void FillDiagnostics();

  FpasOptions options_;
  std::string name_;
  OccupancyMap map_;
  FrontierDetector frontiers_;
  DynamicRrt tree_;
  GainEvaluator gain_;
  Graph graph_;
  DsvpGraphBuilder dsvp_graph_;
  Rng rng_;
  PlannerDiagnostics diagnostics_;
  Path2 previous_path_;
  std::optional<Vec2> previous_target_m_;  // end node of the last reactive path
  std::optional<Vec2> previous_subgoal_m_;  // the frontier the last replanning path led to
  Stage dwell_stage_ = Stage::kNone;        // the stage being held (stage_dwell_m)
  Vec2 dwell_anchor_m_ = Vec2::Zero();      // where the vehicle was when it switched to it
  int dwell_cycles_ = 0;
  Vec2 previous_goal_m_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  int cycles_without_path_ = 0;
};

}  // namespace fpas::planner
