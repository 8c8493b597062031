#include "fpas/planner/baseline_planner.h"

#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"
#include "fpas/planner/fpas_planner.h"
#include "fpas/planner/path_tools.h"

namespace fpas::planner {

SharedPlannerOptions SharedPlannerOptions::From(const FpasOptions& fpas) {
  SharedPlannerOptions shared;
  shared.map = fpas.map;
  shared.goal_tolerance_m = fpas.goal_tolerance_m;
  shared.unreachable_after_cycles = fpas.unreachable_after_cycles;
  shared.path_spacing_m = fpas.path_spacing_m;
  shared.path_commitment_m = fpas.path_commitment_m;
  return shared;
}

BaselinePlanner::BaselinePlanner(const SharedPlannerOptions& shared, std::string name, bool free_space_view,
                                 double caution_radius_m)
    : map_(shared.map), shared_(shared), name_(std::move(name)) {
  if (free_space_view) layer_ = std::make_unique<ObstacleLayer>(map_.Grid(), shared.map.free_range_m, caution_radius_m);
  if (!(shared.path_spacing_m > 0.0)) throw InputError(name_ + ": path_spacing_m must be > 0");
  if (!(shared.goal_tolerance_m > 0.0)) throw InputError(name_ + ": goal_tolerance_m must be > 0");
}

void BaselinePlanner::UpdateMap(const PointScan& scan, const Pose2& /*pose_estimate*/) {
  Stopwatch watch;
  diagnostics_.last_insert = map_.InsertScan(scan);
  diagnostics_.map_update_ms = watch.ElapsedMilliseconds();
  if (layer_) scans_since_plan_.push_back(scan.origin_world.head<2>());
}

PlanResult BaselinePlanner::Plan(const Pose2& pose_estimate, const Vec2& goal_m) {
  Stopwatch total;
  const Vec2 vehicle = pose_estimate.position_m;
  const bool new_goal = !have_goal_ || !(goal_m - previous_goal_m_).isZero(1e-9);
  if (new_goal) {
    have_goal_ = true;
    previous_goal_m_ = goal_m;
    previous_path_.clear();
    cycles_without_path_ = 0;
  }
  diagnostics_.reused_previous_path = false;
  PlanResult result;
  auto finish = [&](PlanResult r) {
    diagnostics_.stage = r.stage;
    diagnostics_.path = r.path;
    diagnostics_.plan_ms = total.ElapsedMilliseconds();
    return r;
  };
  if ((vehicle - goal_m).norm() <= shared_.goal_tolerance_m) {
    result.status = PlanStatus::kGoalReached;
    return finish(result);
  }
  if (NeedsMap() && map_.Grid().TileCount() == 0) return finish(result);  // no map yet: kNoPath
  if (layer_) {
    for (const Vec2& sensor : scans_since_plan_) layer_->Update(sensor);
    scans_since_plan_.clear();
  }

  if (std::optional<Path2> path = PlanPath(vehicle, goal_m, new_goal); path && path->size() >= 2) {
    cycles_without_path_ = 0;
    result.status = PlanStatus::kPathFound;
    result.stage = Stage::kDirectToGoal;
    result.path = ResamplePath(*path, shared_.path_spacing_m);
    if (previous_path_.size() >= 2 && (previous_path_.back() - result.path.back()).norm() < 1e-9) {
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
  // A transient failure: drive on along what is left of the previous path while it is usable.
  if (previous_path_.size() >= 2) {
    const Path2 rest = RemainingPath(previous_path_, vehicle);
    if (rest.size() >= 2 && PathStillUsable(rest)) {
      diagnostics_.reused_previous_path = true;
      result.status = PlanStatus::kPathFound;
      result.stage = Stage::kDirectToGoal;
      result.path = rest;
      previous_path_ = rest;
      return finish(result);
    }
  }
  result.status =
      cycles_without_path_ >= shared_.unreachable_after_cycles ? PlanStatus::kUnreachable : PlanStatus::kNoPath;
  return finish(result);
}

bool BaselinePlanner::PathPassable(const Path2& path) const {
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!layer_->SegmentPassable(path[i - 1], path[i], i == 1)) return false;
  }
  return true;
}

}  // namespace fpas::planner
