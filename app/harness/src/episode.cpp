#include "fpas/app/harness/episode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "fpas/app/harness/closed_loop.h"
#include "fpas/app/harness/grid_footprint_map.h"
#include "fpas/app/harness/pose_estimator.h"
#include "fpas/app/harness/process_memory.h"
#include "fpas/app/harness/sim_rig.h"
#include "fpas/app/harness/stall_monitor.h"
#include "fpas/common/error.h"
#include "fpas/common/stats.h"
#include "fpas/common/stopwatch.h"
#include "fpas/worlds/ground_truth.h"

namespace fpas::app {

const char* ToString(GoalStatus status) {
  switch (status) {
    case GoalStatus::kNotAttempted: return "not attempted";
    case GoalStatus::kReached: return "reached";
    case GoalStatus::kUnreachable: return "unreachable";
    case GoalStatus::kTimeout: return "timeout";
    case GoalStatus::kStalled: return "stalled";
    case GoalStatus::kLeftTheWorld: return "left the world";
  }
  return "not attempted";
}

std::optional<GoalStatus> ParseGoalStatus(std::string_view name) {
  for (GoalStatus s : {GoalStatus::kNotAttempted, GoalStatus::kReached, GoalStatus::kUnreachable, GoalStatus::kTimeout,
                       GoalStatus::kStalled, GoalStatus::kLeftTheWorld}) {
    if (name == ToString(s)) return s;
  }
  return std::nullopt;
}

namespace {

void CheckEpisodeOptionValues(const worlds::WorldSpec& world, const EpisodeOptions& options) {
  if (world.goals.empty()) throw InputError("world '" + world.name + "' has no goals to reach (give --goals)");
  if (!(options.max_sim_time_s >= 0.0) || !std::isfinite(options.max_sim_time_s)) {
    throw InputError("max_sim_time_s = " + std::to_string(options.max_sim_time_s) + ": must be >= 0 (0 picks a budget)");
  }
  if (!(options.stall_timeout_s >= 0.0) || !(options.stall_radius_m > 0.0)) {
    throw InputError("stall_timeout_s = " + std::to_string(options.stall_timeout_s) + ", stall_radius_m = " +
                     std::to_string(options.stall_radius_m) + ": need timeout >= 0 (0 = off) and radius > 0");
  }
}

/// The planner, with its map made to agree with the robot it serves and the world it is in.
std::unique_ptr<planner::Planner> MakeEpisodePlanner(const worlds::WorldSpec& world, const EpisodeOptions& options) {
  planner::PlannerConfig planner_options = options.planner_options;
  planner::MapOptions& map = planner_options.shared.map;
  map.sensor_height_m = options.vehicle.lidar_height_m;
  map.hit_range_m = std::min(map.hit_range_m, options.lidar.max_range_m);
  // The world ends at its bounds (no ground beyond): the planner must not plan or explore there.
  map.traversability.region_min_m = world.bounds.min_m;
  map.traversability.region_max_m = world.bounds.max_m;
  // Edges near obstacles are checked with this robot's own rectangle.
  map.traversability.footprint.length_m = options.vehicle.body_length_m;
  map.traversability.footprint.width_m = options.vehicle.body_width_m;
  // What stands higher than the body's underside is an obstacle, less 2 cm for pitch and travel;
  // with range noise, plus the spread the extremes of many noisy ground hits reach (6 sigma).
  map.low_obstacle_height_m =
      std::max(0.01, options.vehicle.ground_clearance_m - 0.02 + 6.0 * options.lidar.range_noise_stddev_m);
  // The oracle plans on the ground truth: the same rasterization as the optimum's (not inflated).
  std::optional<OccupancyGrid2> truth;
  planner::PlannerPrior prior;
  if (planner::NeedsGroundTruth(options.planner)) prior.ground_truth_obstacles = &truth.emplace(worlds::RasterizeObstacles(world, {}));
  return planner::MakePlanner(options.planner, planner_options, prior);
}

/// The episode's sim-time budget: the option, or 4 x (optimal length / cruise speed) + 60 s per
/// goal (straight lines between the goals when there is no optimum).
double EpisodeBudgetS(const worlds::WorldSpec& world, const EpisodeOptions& options, double optimal_total_m,
                      double cruise_speed_mps) {
  if (options.max_sim_time_s != 0.0) return options.max_sim_time_s;
  double reference_m = optimal_total_m;
  if (reference_m == 0.0) {
    Vec2 from = world.start.position_m;
    for (const Vec2& goal : world.goals) reference_m += (goal - std::exchange(from, goal)).norm();
  }
  return 4.0 * reference_m / cruise_speed_mps + 60.0 * static_cast<double>(world.goals.size());
}

PlanCycleRecord CycleRecord(double time_s, std::size_t goal_index, const Pose2& pose, const planner::PlanResult& plan,
                            const planner::PlannerDiagnostics& d, double plan_ms, double map_ms, int recoveries) {
  PlanCycleRecord r;
  r.time_s = time_s;
  r.goal_index = static_cast<int>(goal_index) + 1;
  r.pose_estimate = pose;
  r.status = plan.status;
  r.stage = plan.stage;
  r.reused_previous_path = d.reused_previous_path;
  r.local_frontiers = static_cast<int>(d.local_frontiers.size());
  r.global_frontiers = static_cast<int>(d.global_frontiers.size());
  r.subgoal_m = d.subgoal;
  r.path_length_m = PathLength(plan.path);
  if (!plan.path.empty()) r.path_end_m = plan.path.back();
  r.openness = d.openness;
  r.plan_ms = plan_ms;
  r.map_update_ms = map_ms;
  r.graph_nodes = static_cast<int>(d.graph_node_count);
  r.tree_nodes = static_cast<int>(d.tree_node_count);
  r.recoveries = recoveries;
  r.phase_ms = d.phase_ms;
  return r;
}

std::string Where(const Vec2& p) {
  char where[64];
  std::snprintf(where, sizeof where, "(%.1f, %.1f)", p.x(), p.y());
  return where;
}

/// fpas run on the closed loop: the planner plans at each scan, the follower drives its path.
class EpisodeRun final : public LoopController {
 public:
  EpisodeRun(SimRig& rig, const worlds::WorldSpec& world, const EpisodeOptions& options,
             const std::vector<double>& optimal_leg_lengths_m, EpisodeObserver* observer);

  bool Sense(const vehicles::VehicleState& state) override;
  bool OnScan() override;
  bool Act(const vehicles::VehicleState& state, double control_dt_s) override;
  bool AfterAct() override;
  EpisodeResult Finish(double wall_time_s);

 private:
  void FinishLeg(GoalStatus status);
  /// The episode's state now (once per leg: the known area and the OcTree's size are walks over
  /// the map, a few milliseconds on a large one).
  LegResources MeasureResources() const;
  /// Acts on the planner's answer; false when the episode ends.
  bool Follow(const planner::PlanResult& plan);

  SimRig& rig_;
  const worlds::WorldSpec& world_;
  const EpisodeOptions& options_;
  EpisodeObserver* observer_;
  std::unique_ptr<planner::Planner> planner_;
  vehicles::PurePursuit follower_;
  vehicles::MotionGuard guard_;
  vehicles::SpeedController speed_controller_;
  PoseEstimator estimator_;
  StallMonitor stall_;
  double optimal_total_m_ = 0.0;
  double budget_s_ = 0.0;
  bool record_trajectory_;
  EpisodeResult result_;
  std::size_t goal_index_ = 0;
  std::vector<double> plan_ms_, map_ms_, scan_ms_;
  double leg_start_s_ = 0.0;
  std::size_t leg_start_collisions_ = 0;
  double leg_start_contact_s_ = 0.0;
  double leg_min_clearance_m_;
  int leg_start_recoveries_ = 0;
  bool have_path_ = false;
  double guard_blocked_since_s_ = -1.0;  // the guard has stopped the car since then (-1: it has not)
  Vec3 last_position_;
  PointScan last_scan_;
  double last_plan_ms_ = 0.0;
  double total_travel_m_ = 0.0;
  std::int64_t frames_ = 0;
};

EpisodeRun::EpisodeRun(SimRig& rig, const worlds::WorldSpec& world, const EpisodeOptions& options,
                       const std::vector<double>& optimal_leg_lengths_m, EpisodeObserver* observer)
    : rig_(rig),
      world_(world),
      options_(options),
      observer_(observer),
      planner_(MakeEpisodePlanner(world, options)),
      follower_(FollowerFor(options.follower, options.vehicle)),
      guard_(options.guard, follower_.options(), options.vehicle.steering_rate_radps),
      speed_controller_(options.speed_controller),
      estimator_(options.drift, rig.vehicle().State().pose),
      stall_(options.stall_radius_m, options.stall_timeout_s, rig.vehicle().State().pose.position_m),
      record_trajectory_(options.record_trajectory || observer != nullptr),
      leg_min_clearance_m_(rig.contacts().clearance_m()),
      last_position_(rig.vehicle().State().T_world_chassis.translation()) {
  for (double length : optimal_leg_lengths_m) optimal_total_m_ += length;
  budget_s_ = EpisodeBudgetS(world, options, optimal_total_m_, FollowerFor(options.follower, options.vehicle).cruise_speed_mps);
  result_.world = world.name;
  result_.planner = options.planner;
  result_.seed = options.planner_options.shared.seed;
  for (std::size_t i = 0; i < world.goals.size(); ++i) {
    GoalMetrics goal;
    goal.index = static_cast<int>(i + 1);
    goal.goal_m = world.goals[i];
    if (i < optimal_leg_lengths_m.size()) goal.optimal_distance_m = optimal_leg_lengths_m[i];
    result_.goals.push_back(goal);
  }
}

void EpisodeRun::FinishLeg(GoalStatus status) {
  GoalMetrics& g = result_.goals[goal_index_];
  g.status = status;
  g.reached = status == GoalStatus::kReached;
  g.planner_cycles = static_cast<int>(plan_ms_.size());
  g.planner_time_ms_mean = Mean(plan_ms_);
  g.planner_time_ms_median = Median(plan_ms_);
  g.map_update_ms_mean = Mean(map_ms_);
  g.map_update_ms_median = Median(map_ms_);
  g.graph_nodes = planner_->Diagnostics().graph_node_count;
  g.collisions = static_cast<int>(rig_.contacts().events().size() - leg_start_collisions_);
  g.contact_time_s = rig_.contacts().contact_time_s() - leg_start_contact_s_;
  g.min_clearance_m = std::min(leg_min_clearance_m_, rig_.contacts().clearance_m());
  g.recoveries = follower_.status().recoveries - leg_start_recoveries_;
  leg_start_recoveries_ = follower_.status().recoveries;
  g.sim_time_s = rig_.time_s() - leg_start_s_;
  g.final_distance_to_goal_m = (rig_.vehicle().State().pose.position_m - g.goal_m).norm();
  g.resources = MeasureResources();
  plan_ms_.clear();
  map_ms_.clear();
  leg_start_s_ = rig_.time_s();
  leg_start_collisions_ = rig_.contacts().events().size();
  leg_start_contact_s_ = rig_.contacts().contact_time_s();
  leg_min_clearance_m_ = rig_.contacts().clearance_m();
  have_path_ = false;
}

LegResources EpisodeRun::MeasureResources() const {
  LegResources r;
  const ProcessMemory memory = ReadProcessMemory();
  r.peak_rss_mib = memory.peak_rss_mib;
  r.rss_mib = memory.rss_mib;
  const planner::PlannerDiagnostics& d = planner_->Diagnostics();
  r.graph_nodes = d.graph_node_count;
  r.graph_edges = d.graph_edges.size();
  const planner::OccupancyMap& map = planner_->Map();
  r.octree_mib = static_cast<double>(map.MemoryUsageBytes()) / (1024.0 * 1024.0);
  r.octree_leaves = map.LeafCount();
  const planner::TraversabilityGrid& grid = map.Grid();
  r.grid_tiles = grid.TileCount();
  const double cell_m2 = grid.resolution_m() * grid.resolution_m();
  r.known_area_m2 =
      static_cast<double>(grid.CountState(planner::CellState::kFree) + grid.CountState(planner::CellState::kObstacle)) * cell_m2;
  r.trajectory_samples = result_.trajectory.size();
  r.plan_trace_rows = result_.plan_trace.size();
  return r;
}

bool EpisodeRun::Sense(const vehicles::VehicleState& state) {
  const Vec3 position = state.T_world_chassis.translation();
  const double moved_m = (position - last_position_).norm();
  result_.goals[goal_index_].travel_distance_m += moved_m;
  total_travel_m_ += moved_m;
  last_position_ = position;
  estimator_.Update(state.pose);
  // The monitor measures the clearance every few physics steps (ContactMonitorOptions); a sample
  // lasts longer than a control period, so polling it here sees every one.
  leg_min_clearance_m_ = std::min(leg_min_clearance_m_, rig_.contacts().clearance_m());
  stall_.Update(state.pose.position_m, rig_.time_s());
  if (record_trajectory_) result_.trajectory.push_back({rig_.time_s(), position, state.pose.yaw_rad, state.speed_mps});
  // The world ends at its bounds (the terrain stops there): driving off it ends the run.
  if (!world_.bounds.Contains(state.pose.position_m) || position.z() < world_.terrain.HeightAt(state.pose.position_m) - 1.0) {
    FinishLeg(GoalStatus::kLeftTheWorld);
    result_.end_reason = "the vehicle left the world at " + Where(position.head<2>());
    return false;
  }
  return true;
}

bool EpisodeRun::OnScan() {
  const Stopwatch scan_timer;
  PointScan scan = estimator_.ToEstimate(rig_.lidar()->Scan(rig_.vehicle().T_world_lidar(), rig_.time_s()));
  scan_ms_.push_back(scan_timer.ElapsedMilliseconds());
  const Pose2 pose = estimator_.estimate();
  const Stopwatch map_timer;
  planner_->UpdateMap(scan, pose);
  map_ms_.push_back(map_timer.ElapsedMilliseconds());
  const Stopwatch plan_timer;
  const planner::PlanResult plan = planner_->Plan(pose, world_.goals[goal_index_]);
  plan_ms_.push_back(plan_timer.ElapsedMilliseconds());
  last_plan_ms_ = plan_ms_.back();
  if (observer_ != nullptr) last_scan_ = std::move(scan);
  if (plan.stage == planner::Stage::kReplanning) ++result_.goals[goal_index_].replanning_cycles;
  if (options_.record_plan_trace) {
    result_.plan_trace.push_back(CycleRecord(rig_.time_s(), goal_index_, pose, plan, planner_->Diagnostics(), plan_ms_.back(),
                                             map_ms_.back(), follower_.status().recoveries));
  }
  return Follow(plan);
}

bool EpisodeRun::Follow(const planner::PlanResult& plan) {
  if (plan.status == planner::PlanStatus::kPathFound && !plan.path.empty()) {
    follower_.SetPath(plan.path);
    have_path_ = true;
  } else if (plan.status == planner::PlanStatus::kGoalReached) {
    FinishLeg(GoalStatus::kReached);
    if (++goal_index_ == world_.goals.size()) {
      result_.end_reason = "all goals reached";
      return false;
    }
  } else if (plan.status == planner::PlanStatus::kUnreachable) {
    FinishLeg(GoalStatus::kUnreachable);
    result_.goals[goal_index_].unreachable_reason = plan.unreachable_reason;
    result_.end_reason = "goal " + std::to_string(goal_index_ + 1) + " unreachable" +
                         (plan.unreachable_reason.empty() ? "" : " (" + plan.unreachable_reason + ")");
    return false;
  } else {
    have_path_ = false;  // kNoPath: hold position until the planner has something
  }
  return true;
}

bool EpisodeRun::Act(const vehicles::VehicleState& state, double control_dt_s) {
  const Pose2& estimate = estimator_.estimate();
  const Pose2 rear_axle{estimate.position_m - 0.5 * options_.vehicle.wheelbase_m * HeadingVector(estimate.yaw_rad), estimate.yaw_rad};
  vehicles::FollowerCommand command;
  if (!have_path_) guard_blocked_since_s_ = -1.0;
  if (have_path_) {
    command = follower_.Update(rear_axle, state.speed_mps, rig_.time_s());
    GridFootprintMap map(planner_->Map(), options_.vehicle, options_.guard.footprint_padding_m);
    command = guard_.Filter(command, follower_, rear_axle, state.speed_mps, state.steering_rad, rig_.time_s(), map);
    // Stopped with no way forward for half a second: back out (the follower's recovery). The
    // half second is counted afresh after each recovery.
    const bool blocked = guard_.status().blocked && !follower_.status().recovering;
    if (!blocked || guard_blocked_since_s_ < 0.0) {
      guard_blocked_since_s_ = blocked ? rig_.time_s() : -1.0;
    } else if (rig_.time_s() - guard_blocked_since_s_ >= 0.5) {
      follower_.RequestRecovery();
      guard_blocked_since_s_ = -1.0;
    }
  }
  ApplyFollowerCommand(rig_, speed_controller_, command, state.speed_mps, options_.vehicle.max_steering_rad, control_dt_s);
  return true;
}

bool EpisodeRun::AfterAct() {
  if (observer_ != nullptr && rig_.time_s() >= static_cast<double>(frames_) / observer_->frame_rate_hz()) {
    observer_->OnFrame({rig_.time_s(), world_, rig_, *planner_, last_scan_, result_.trajectory, goal_index_, total_travel_m_, last_plan_ms_});
    ++frames_;
  }
  if (stall_.Stalled(rig_.time_s())) {
    FinishLeg(GoalStatus::kStalled);
    result_.end_reason = "goal " + std::to_string(goal_index_ + 1) + ": stalled within " +
                         std::to_string(static_cast<int>(options_.stall_radius_m)) + " m of " + Where(stall_.anchor_m()) + " for " +
                         std::to_string(static_cast<int>(options_.stall_timeout_s)) + " s";
    return false;
  }
  if (rig_.time_s() >= budget_s_) {
    FinishLeg(GoalStatus::kTimeout);
    result_.end_reason = "sim-time budget of " + std::to_string(static_cast<int>(budget_s_)) + " s ran out";
    return false;
  }
  return true;
}

EpisodeResult EpisodeRun::Finish(double wall_time_s) {
  EpisodeResult& result = result_;
  result.wall_time_s = wall_time_s;
  result.sim_time_s = rig_.time_s();
  result.real_time_factor = result.wall_time_s > 0.0 ? result.sim_time_s / result.wall_time_s : 0.0;
  result.collision_events = rig_.contacts().events();
  result.collisions = static_cast<int>(result.collision_events.size());
  result.contact_time_s = rig_.contacts().contact_time_s();
  result.min_clearance_m = rig_.contacts().min_clearance_m();
  result.recoveries = follower_.status().recoveries;
  result.success = true;
  for (const GoalMetrics& g : result.goals) {
    result.success = result.success && g.reached;
    result.travel_distance_m += g.travel_distance_m;
  }
  result.optimal_distance_m = optimal_total_m_;
  result.lidar_ms_median = Median(scan_ms_);
  if (!options_.save_map_path.empty()) planner_->SaveMap(options_.save_map_path);
  result.final_graph_nodes = planner_->Diagnostics().graph_nodes;
  result.final_graph_edges = planner_->Diagnostics().graph_edges;
  return std::move(result_);
}

}  // namespace

std::pair<int, int> CheckEpisodeInputs(const worlds::WorldSpec& world, const EpisodeOptions& options) {
  CheckEpisodeOptionValues(world, options);
  // The real footprint refuses a start inside an obstacle and a goal no footprint fits at.
  worlds::CheckBodyFits(world, {0.5 * options.vehicle.body_length_m, 0.5 * options.vehicle.body_width_m});
  FollowerFor(options.follower, options.vehicle);  // the follower's speeds within the vehicle's
  vehicles::ValidateMotionGuardOptions(options.guard);
  return {StepsPerPeriod(options.physics.step_s, options.control_rate_hz, "control_rate_hz"),
          StepsPerPeriod(options.physics.step_s, options.lidar.rate_hz, "lidar.rate_hz (--lidar-rate)")};
}

EpisodeResult RunEpisode(const worlds::WorldSpec& world, const EpisodeOptions& options,
                         const std::vector<double>& optimal_leg_lengths_m, EpisodeObserver* observer) {
  const auto [control_steps, scan_steps] = CheckEpisodeInputs(world, options);
  SimRig rig(world, {options.physics, options.vehicle, options.lidar});
  EpisodeRun run(rig, world, options, optimal_leg_lengths_m, observer);
  const Stopwatch wall;
  RunClosedLoop(rig, {control_steps, scan_steps}, run);
  return run.Finish(wall.ElapsedSeconds());
}

}  // namespace fpas::app
