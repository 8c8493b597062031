#include "fpas/planner/cycle_planner.h"

#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"
#include "fpas/planner/path_tools.h"

namespace fpas::planner {

CyclePlanner::CyclePlanner(const SharedPlannerOptions& shared, std::string name, bool free_space_view,
                           double caution_radius_m)
    : map_(shared.map), shared_(shared), name_(std::move(name)) {
  if (free_space_view) layer_ = std::make_unique<ObstacleLayer>(map_.Grid(), shared.map.free_range_m, caution_radius_m);
  if (!(shared.path_spacing_m > 0.0)) throw InputError(name_ + ": path_spacing_m must be > 0");
  if (!(shared.goal_tolerance_m > 0.0)) throw InputError(name_ + ": goal_tolerance_m must be > 0");
}

void CyclePlanner::UpdateMap(const PointScan& scan, const Pose2& /*pose_estimate*/) {
  // The scan is world-frame with its own origin; the pose is not needed to insert it.
  Stopwatch watch;
  diagnostics_.last_insert = map_.InsertScan(scan);
  diagnostics_.map_update_ms = watch.ElapsedMilliseconds();
  if (layer_) scans_since_plan_.push_back(scan.origin_world.head<2>());
}

Path2 CyclePlanner::FinishPath(const Path2& path) const { return ResamplePath(path, shared_.path_spacing_m); }

PlanResult CyclePlanner::Plan(const Pose2& pose_estimate, const Vec2& goal_m) {
  Stopwatch total;
  const Vec2 vehicle = pose_estimate.position_m;
  const bool new_goal = !have_goal_ || !(goal_m - previous_goal_m_).isZero(1e-9);
  if (new_goal) {  // a new goal: forget the old commitments
    have_goal_ = true;
    previous_goal_m_ = goal_m;
    previous_path_.clear();
    cycles_without_path_ = 0;
    OnNewGoal();
  }
  diagnostics_.subgoal.reset();
  diagnostics_.reused_previous_path = false;
  diagnostics_.best_objective = 0.0;
  diagnostics_.phase_ms = {};  // a cycle that ends early ran no phase
  PlanResult result;
  auto finish = [&](PlanResult r) {
    diagnostics_.stage = r.stage;
    diagnostics_.path = r.path;
    FillDiagnostics();
    diagnostics_.plan_ms = total.ElapsedMilliseconds();
    return r;
  };
  if ((vehicle - goal_m).norm() <= shared_.goal_tolerance_m) {
    result.status = PlanStatus::kGoalReached;
    return finish(result);
  }
  if (NeedsMap() && map_.Grid().TileCount() == 0) return finish(result);  // no map yet: kNoPath
  if (layer_) {
    Stopwatch watch;
    for (const Vec2& sensor : scans_since_plan_) layer_->Update(sensor);
    scans_since_plan_.clear();
    diagnostics_.phase_ms.layer = watch.ElapsedMilliseconds();
  }

  // FPAS's searches never return fewer than two waypoints, so the size test only screens the
  // baselines' degenerate paths.
  if (std::optional<Path2> path = PlanPath(vehicle, goal_m, new_goal); path && path->size() >= 2) {
    cycles_without_path_ = 0;
    result.status = PlanStatus::kPathFound;
    result.stage = PathStage();
    result.path = FinishPath(*path);
    if (KeepsCommittedPath() && previous_path_.size() >= 2 && (previous_path_.back() - result.path.back()).norm() < 1e-9) {
      const Path2 rest = RemainingPath(previous_path_, vehicle);
      if (rest.size() >= 2 && PathLength(rest) <= PathLength(result.path) + shared_.path_commitment_m &&
          PathStillUsable(rest)) {
        diagnostics_.reused_previous_path = true;
        result.path = rest;
      }
    }
    previous_path_ = result.path;
    return finish(result);
  }
  ++cycles_without_path_;
  const auto verdict = [&]() -> std::optional<std::string> {
    if (cycles_without_path_ < shared_.unreachable_after_cycles) return std::nullopt;
    return UnreachableReason();
  };
  // A planner that knows why the goal is out of reach says so at once (no leftover path helps).
  if (VerdictBeforeReuse()) {
    if (std::optional<std::string> reason = verdict()) {
      result.status = PlanStatus::kUnreachable;
      result.unreachable_reason = std::move(*reason);
      return finish(result);
    }
  }
  // A transient failure: drive on along what is left of the previous path while it is usable.
  if (previous_path_.size() >= 2) {
    const Path2 rest = RemainingPath(previous_path_, vehicle);
    if (rest.size() >= 2 && PathStillUsable(rest)) {
      diagnostics_.reused_previous_path = true;
      result.status = PlanStatus::kPathFound;
      result.stage = ReusedPathStage();
      result.path = rest;
      previous_path_ = rest;
      return finish(result);
    }
  }
  // Nothing left to follow either: after enough such cycles the goal is out of reach.
  if (std::optional<std::string> reason = verdict()) {
    result.status = PlanStatus::kUnreachable;
    result.unreachable_reason = std::move(*reason);
  }
  return finish(result);
}

bool CyclePlanner::PathPassable(const Path2& path) const {
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!layer_->SegmentPassable(path[i - 1], path[i], i == 1)) return false;
  }
  return true;
}

}  // namespace fpas::planner
