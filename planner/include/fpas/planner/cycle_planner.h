#pragma once
// The planning cycle every planner shares (FPAS and the baselines), so they are measured exactly
// alike: the same OccupancyMap and 2.5D view fed the same scans (map_update_ms comparable), the
// same goal tolerance, waypoint spacing and "unreachable" rule (SharedPlannerOptions), and one
// cycle skeleton. Each planner supplies its search (PlanPath) and says whether an old path may
// still be driven (PathStillUsable); the hooks below are where FPAS and the baselines differ.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fpas/planner/obstacle_layer.h"
#include "fpas/planner/occupancy_map.h"
#include "fpas/planner/planner.h"
#include "fpas/planner/planner_options.h"

namespace fpas::planner {

class CyclePlanner : public Planner {
 public:
  /// free_space_view: keep an ObstacleLayer over the map (the grid and far planners), brought up
  /// to date with every scan's window at the start of each Plan (its cost counts as planning).
  /// caution_radius_m: the layer's caution zone (obstacle_layer.h), 0 for none.
  CyclePlanner(const SharedPlannerOptions& shared, std::string name, bool free_space_view,
               double caution_radius_m = 0.0);

  void UpdateMap(const PointScan& scan, const Pose2& pose_estimate) override;
  /// The cycle skeleton: goal reached? -> no map yet? -> PlanPath -> FinishPath -> keep the
  /// previous path if it is committed to (KeepsCommittedPath, path_commitment_m); when PlanPath
  /// finds nothing, the previous path is driven on while PathStillUsable accepts it, and after
  /// unreachable_after_cycles such cycles with nothing left the goal is unreachable.
  PlanResult Plan(const Pose2& pose_estimate, const Vec2& goal_m) final;
  const PlannerDiagnostics& Diagnostics() const override { return diagnostics_; }
  const OccupancyMap& Map() const override { return map_; }
  void SaveMap(const std::string& path) override { map_.WriteBinary(path); }
  std::string_view Name() const override { return name_; }

  /// For tests and prior maps: write the voxels or the 2.5D view directly. The obstacle layer
  /// reads cells within its trust range of the scans; after direct writes, call ObserveAt.
  OccupancyMap& MutableMap() { return map_; }
  /// Lets the obstacle layer read the map around p as if a scan had been taken there.
  void ObserveAt(const Vec2& p_m) { scans_since_plan_.push_back(p_m); }
  const SharedPlannerOptions& shared_options() const { return shared_; }
  /// The free-space view (free_space_view planners only).
  const ObstacleLayer& Layer() const { return *layer_; }

 protected:
  /// One search from the vehicle toward the goal (a new goal has reset the per-goal state);
  /// nullopt when nothing was found this cycle. Fills its own diagnostics (graph, timings).
  virtual std::optional<Path2> PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) = 0;
  /// May the vehicle drive on along this (the previous) path after a failed search?
  virtual bool PathStillUsable(const Path2& path) const = 0;
  /// False for planners that do not plan on the map (the oracle): they plan before any scan.
  virtual bool NeedsMap() const { return true; }
  /// The stage of the path PlanPath just returned (FPAS's stages; the baselines have none).
  virtual Stage PathStage() const { return Stage::kDirectToGoal; }
  /// The stage reported while the previous path is driven on after a failed search.
  virtual Stage ReusedPathStage() const { return Stage::kDirectToGoal; }
  /// What a found path becomes before it is returned: resampled to path_spacing_m.
  virtual Path2 FinishPath(const Path2& path) const;
  /// Whether the skeleton keeps the previous path over a new one that ends at the same place and
  /// is at most path_commitment_m shorter (the baselines). FPAS commits inside its stages instead.
  virtual bool KeepsCommittedPath() const { return true; }
  /// Called when the goal changes (before PlanPath sees new_goal): forget per-goal commitments.
  virtual void OnNewGoal() {}
  /// Called at the end of every cycle, before plan_ms is taken: copy state into diagnostics_.
  virtual void FillDiagnostics() {}
  /// Why the goal is out of reach, asked once unreachable_after_cycles cycles have passed with no
  /// path and nothing left to follow; nullopt = it is not (keep trying). The baselines' rule is
  /// those cycles themselves: "no path".
  virtual std::optional<std::string> UnreachableReason() const { return std::string("no path"); }
  /// True when UnreachableReason names a cause (the map encloses the goal, nothing is left to
  /// explore) that driving on along the previous path cannot change: the verdict comes first.
  virtual bool VerdictBeforeReuse() const { return false; }
  /// Every segment passable in the obstacle layer (the first may start inside an inflation): the
  /// free-space planners' PathStillUsable.
  bool PathPassable(const Path2& path) const;

  OccupancyMap map_;
  PlannerDiagnostics diagnostics_;

 private:
  std::unique_ptr<ObstacleLayer> layer_;
  std::vector<Vec2> scans_since_plan_;  // sensor positions the layer has not read yet
  SharedPlannerOptions shared_;
  std::string name_;
  Path2 previous_path_;
  Vec2 previous_goal_m_;
  bool have_goal_ = false;
  int cycles_without_path_ = 0;
};

}  // namespace fpas::planner
