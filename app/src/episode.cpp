#include "fpas/app/episode.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <nlohmann/json.hpp>

#include "fpas/app/sim_rig.h"
#include "fpas/common/error.h"
#include "fpas/common/stats.h"
#include "fpas/common/stopwatch.h"
#include "fpas/worlds/ground_truth.h"

namespace fpas::app {

namespace {

/// The pose the robot believes in: true motion increments integrated with the drift errors.
class PoseEstimator {
 public:
  PoseEstimator(const OdometryDriftOptions& drift, const Pose2& start) : drift_(drift), estimate_(start), last_true_(start) {}

  void Update(const Pose2& truth) {
    const Vec2 delta_world = truth.position_m - last_true_.position_m;
    const double distance = delta_world.norm();
    const Eigen::Rotation2Dd true_to_estimate(estimate_.yaw_rad - last_true_.yaw_rad);
    estimate_.position_m += (1.0 + drift_.scale_error) * (true_to_estimate * delta_world);
    estimate_.yaw_rad = WrapAngle(estimate_.yaw_rad + WrapAngle(truth.yaw_rad - last_true_.yaw_rad) + drift_.yaw_drift_rad_per_m * distance);
    last_true_ = truth;
  }

  const Pose2& estimate() const { return estimate_; }

  /// Maps a true world point into the estimated frame (what the robot would register it as).
  Eigen::Vector3d ToEstimate(const Eigen::Vector3d& p_true) const {
    const Eigen::Rotation2Dd R(estimate_.yaw_rad - last_true_.yaw_rad);
    const Vec2 xy = estimate_.position_m + R * (p_true.head<2>() - last_true_.position_m);
    return {xy.x(), xy.y(), p_true.z()};
  }

  PointScan ToEstimate(PointScan scan) const {
    if (!drift_.enabled()) return scan;
    scan.origin_world = ToEstimate(scan.origin_world);
    for (Eigen::Vector3f& p : scan.points_world) p = ToEstimate(p.cast<double>()).cast<float>();
    return scan;
  }

 private:
  OdometryDriftOptions drift_;
  Pose2 estimate_;
  Pose2 last_true_;
};

}  // namespace

EpisodeResult RunEpisode(const worlds::WorldSpec& world, const EpisodeOptions& options,
                         const std::vector<double>& optimal_leg_lengths_m, EpisodeObserver* observer) {
  if (world.goals.empty()) throw InputError("world '" + world.name + "' has no goals to reach (give --goals)");
  if (!(options.max_sim_time_s >= 0.0) || !std::isfinite(options.max_sim_time_s)) {
    throw InputError("max_sim_time_s = " + std::to_string(options.max_sim_time_s) + ": must be >= 0 (0 picks a budget)");
  }
  if (!(options.stall_timeout_s >= 0.0) || !(options.stall_radius_m > 0.0)) {
    throw InputError("stall_timeout_s = " + std::to_string(options.stall_timeout_s) + ", stall_radius_m = " +
                     std::to_string(options.stall_radius_m) + ": need timeout >= 0 (0 = off) and radius > 0");
  }
  const int control_steps = StepsPerPeriod(options.physics.step_s, options.control_rate_hz, "control_rate_hz");
  const int scan_steps = StepsPerPeriod(options.physics.step_s, options.lidar.rate_hz, "lidar rate_hz");

  SimRig rig(world, {options.physics, options.vehicle, options.lidar});

  // The planner's map must agree with the robot it serves.
  planner::PlannerConfig planner_options = options.planner_options;
  planner_options.shared.map.sensor_height_m = options.vehicle.lidar_height_m;
  planner_options.shared.map.hit_range_m = std::min(planner_options.shared.map.hit_range_m, options.lidar.max_range_m);
  // The world ends at its bounds (no ground beyond): the planner must not plan or explore there.
  planner_options.shared.map.traversability.region_min_m = world.bounds.min_m;
  planner_options.shared.map.traversability.region_max_m = world.bounds.max_m;
  // The oracle plans on the ground truth: the same rasterization as the optimum's (not inflated).
  std::optional<OccupancyGrid2> truth;
  planner::PlannerPrior prior;
  if (planner::NeedsGroundTruth(options.planner)) prior.ground_truth_obstacles = &truth.emplace(worlds::RasterizeObstacles(world, {}));
  const std::unique_ptr<planner::Planner> planner = planner::MakePlanner(options.planner, planner_options, prior);

  const vehicles::PurePursuitOptions follower_options = FollowerFor(options.follower, options.vehicle);
  vehicles::PurePursuit follower(follower_options);
  vehicles::SpeedController speed_controller(options.speed_controller);
  PoseEstimator estimator(options.drift, rig.vehicle().State().pose);

  double optimal_total_m = 0.0;
  for (double length : optimal_leg_lengths_m) optimal_total_m += length;
  double budget_s = options.max_sim_time_s;
  if (budget_s == 0.0) {
    double reference_m = optimal_total_m;
    if (reference_m == 0.0) {  // no ground truth: straight lines between the goals
      Vec2 from = world.start.position_m;
      for (const Vec2& goal : world.goals) reference_m += (goal - std::exchange(from, goal)).norm();
    }
    budget_s = 4.0 * reference_m / follower_options.cruise_speed_mps + 60.0 * static_cast<double>(world.goals.size());
  }

  EpisodeResult result;
  result.world = world.name;
  result.planner = options.planner;
  result.seed = planner_options.shared.seed;
  for (std::size_t i = 0; i < world.goals.size(); ++i) {
    GoalMetrics goal;
    goal.index = static_cast<int>(i + 1);
    goal.goal_m = world.goals[i];
    goal.status = "not attempted";
    if (i < optimal_leg_lengths_m.size()) goal.optimal_distance_m = optimal_leg_lengths_m[i];
    result.goals.push_back(goal);
  }

  std::size_t goal_index = 0;
  std::vector<double> plan_ms, map_ms, scan_ms;
  double leg_start_s = 0.0;
  std::size_t leg_start_collisions = 0;
  int leg_start_recoveries = 0;
  bool have_path = false;
  Vec3 last_position = rig.vehicle().State().T_world_chassis.translation();
  PointScan last_scan;
  double last_plan_ms = 0.0;
  double total_travel_m = 0.0;
  std::int64_t frames = 0;
  const bool record_trajectory = options.record_trajectory || observer != nullptr;
  Vec2 stall_anchor_m = rig.vehicle().State().pose.position_m;
  double stall_anchor_s = 0.0;
  const Stopwatch wall;

  auto finish_leg = [&](const std::string& status) {
    GoalMetrics& g = result.goals[goal_index];
    g.status = status;
    g.reached = status == "reached";
    g.planner_cycles = static_cast<int>(plan_ms.size());
    g.planner_time_ms_mean = Mean(plan_ms);
    g.planner_time_ms_median = Median(plan_ms);
    g.map_update_ms_mean = Mean(map_ms);
    g.map_update_ms_median = Median(map_ms);
    g.graph_nodes = planner->Diagnostics().graph_node_count;
    g.collisions = static_cast<int>(rig.contacts().events().size() - leg_start_collisions);
    g.recoveries = follower.status().recoveries - leg_start_recoveries;
    leg_start_recoveries = follower.status().recoveries;
    g.sim_time_s = rig.time_s() - leg_start_s;
    g.final_distance_to_goal_m = (rig.vehicle().State().pose.position_m - g.goal_m).norm();
    plan_ms.clear();
    map_ms.clear();
    leg_start_s = rig.time_s();
    leg_start_collisions = rig.contacts().events().size();
    have_path = false;
  };

  for (std::int64_t step = 0;; ++step) {
    if (step % control_steps == 0) {
      const vehicles::VehicleState state = rig.vehicle().State();
      const Vec3 position = state.T_world_chassis.translation();
      const double moved_m = (position - last_position).norm();
      result.goals[goal_index].travel_distance_m += moved_m;
      total_travel_m += moved_m;
      last_position = position;
      estimator.Update(state.pose);
      if ((state.pose.position_m - stall_anchor_m).norm() > options.stall_radius_m) {
        stall_anchor_m = state.pose.position_m;
        stall_anchor_s = rig.time_s();
      }
      if (record_trajectory) result.trajectory.push_back({rig.time_s(), position, state.pose.yaw_rad, state.speed_mps});
      // The world ends at its bounds (the terrain stops there): driving off it ends the run.
      if (!world.bounds.Contains(state.pose.position_m) || position.z() < world.terrain.HeightAt(state.pose.position_m) - 1.0) {
        finish_leg("left the world");
        char where[64];
        std::snprintf(where, sizeof where, "(%.1f, %.1f)", position.x(), position.y());
        result.end_reason = "the vehicle left the world at " + std::string(where);
        break;
      }
    }

    if (step % scan_steps == 0) {
      const Stopwatch scan_timer;
      PointScan scan = estimator.ToEstimate(rig.lidar()->Scan(rig.vehicle().T_world_lidar(), rig.time_s()));
      scan_ms.push_back(scan_timer.ElapsedMilliseconds());
      const Pose2 pose = estimator.estimate();
      const Stopwatch map_timer;
      planner->UpdateMap(scan, pose);
      map_ms.push_back(map_timer.ElapsedMilliseconds());
      const Stopwatch plan_timer;
      const planner::PlanResult plan = planner->Plan(pose, world.goals[goal_index]);
      plan_ms.push_back(plan_timer.ElapsedMilliseconds());
      last_plan_ms = plan_ms.back();
      if (observer != nullptr) last_scan = std::move(scan);
      if (plan.stage == planner::Stage::kReplanning) ++result.goals[goal_index].replanning_cycles;
      if (options.record_plan_trace) {
        const planner::PlannerDiagnostics& d = planner->Diagnostics();
        PlanCycleRecord& r = result.plan_trace.emplace_back();
        r.time_s = rig.time_s();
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
        r.plan_ms = plan_ms.back();
        r.map_update_ms = map_ms.back();
        r.graph_nodes = static_cast<int>(d.graph_node_count);
        r.tree_nodes = static_cast<int>(d.tree_node_count);
        r.recoveries = follower.status().recoveries;
      }

      if (plan.status == planner::PlanStatus::kPathFound && !plan.path.empty()) {
        follower.SetPath(plan.path);
        have_path = true;
      } else if (plan.status == planner::PlanStatus::kGoalReached) {
        finish_leg("reached");
        if (++goal_index == world.goals.size()) {
          result.end_reason = "all goals reached";
          break;
        }
      } else if (plan.status == planner::PlanStatus::kUnreachable) {
        finish_leg("unreachable");
        result.end_reason = "goal " + std::to_string(goal_index + 1) + " unreachable";
        break;
      } else {
        have_path = false;  // kNoPath: hold position until the planner has something
      }
    }

    if (step % control_steps == 0) {
      const vehicles::VehicleState state = rig.vehicle().State();
      const Pose2& estimate = estimator.estimate();
      const Pose2 rear_axle{estimate.position_m - 0.5 * options.vehicle.wheelbase_m * HeadingVector(estimate.yaw_rad), estimate.yaw_rad};
      vehicles::FollowerCommand command;
      if (have_path) command = follower.Update(rear_axle, state.speed_mps, rig.time_s());
      const double control_dt_s = control_steps * options.physics.step_s;
      const vehicles::DriveCommand drive = speed_controller.Update(command.speed_mps, state.speed_mps, control_dt_s);
      rig.vehicle().SetControls({drive.throttle, drive.brake, command.steering_rad / options.vehicle.max_steering_rad});
    }

    if (observer != nullptr && rig.time_s() >= static_cast<double>(frames) / observer->frame_rate_hz()) {
      observer->OnFrame({rig.time_s(), world, rig, *planner, last_scan, result.trajectory, goal_index, total_travel_m, last_plan_ms});
      ++frames;
    }

    if (options.stall_timeout_s > 0.0 && rig.time_s() - stall_anchor_s >= options.stall_timeout_s) {
      finish_leg("stalled");
      char where[64];
      std::snprintf(where, sizeof where, "(%.1f, %.1f)", stall_anchor_m.x(), stall_anchor_m.y());
      result.end_reason = "goal " + std::to_string(goal_index + 1) + ": stalled within " +
                          std::to_string(static_cast<int>(options.stall_radius_m)) + " m of " + where + " for " +
                          std::to_string(static_cast<int>(options.stall_timeout_s)) + " s";
      break;
    }
    if (rig.time_s() >= budget_s) {
      finish_leg("timeout");
      result.end_reason = "sim-time budget of " + std::to_string(static_cast<int>(budget_s)) + " s ran out";
      break;
    }
    rig.Step();
  }

  result.wall_time_s = wall.ElapsedSeconds();
  result.sim_time_s = rig.time_s();
  result.real_time_factor = result.wall_time_s > 0.0 ? result.sim_time_s / result.wall_time_s : 0.0;
  result.collision_events = rig.contacts().events();
  result.collisions = static_cast<int>(result.collision_events.size());
  result.recoveries = follower.status().recoveries;
  result.success = true;
  for (const GoalMetrics& g : result.goals) {
    result.success = result.success && g.reached;
    result.travel_distance_m += g.travel_distance_m;
  }
  result.optimal_distance_m = optimal_total_m;
  result.lidar_ms_median = Median(scan_ms);
  if (!options.save_map_path.empty()) planner->SaveMap(options.save_map_path);
  result.final_graph_nodes = planner->Diagnostics().graph_nodes;
  result.final_graph_edges = planner->Diagnostics().graph_edges;
  return result;
}

std::string PlanTraceCsv(const std::vector<PlanCycleRecord>& trace) {
  std::ostringstream out;
  out.precision(7);
  out << "t,goal,x,y,yaw,status,stage,reused_previous_path,local_frontiers,global_frontiers,subgoal_x,subgoal_y,"
         "path_length_m,path_end_x,path_end_y,openness,plan_ms,map_update_ms,graph_nodes,tree_nodes,recoveries\n";
  for (const PlanCycleRecord& r : trace) {
    out << r.time_s << ',' << r.goal_index << ',' << r.pose_estimate.position_m.x() << ',' << r.pose_estimate.position_m.y() << ','
        << r.pose_estimate.yaw_rad << ',' << planner::ToString(r.status) << ',' << planner::ToString(r.stage) << ','
        << (r.reused_previous_path ? 1 : 0) << ',' << r.local_frontiers << ',' << r.global_frontiers << ',';
    if (r.subgoal_m) out << r.subgoal_m->x() << ',' << r.subgoal_m->y();  // empty cells: no subgoal this cycle
    else out << ',';
    out << ',' << r.path_length_m << ',';
    if (r.path_end_m) out << r.path_end_m->x() << ',' << r.path_end_m->y();
    else out << ',';
    out << ',' << r.openness << ',' << r.plan_ms << ',' << r.map_update_ms << ',' << r.graph_nodes << ',' << r.tree_nodes << ','
        << r.recoveries << '\n';
  }
  return out.str();
}

std::string MetricsJson(const EpisodeResult& r) {
  nlohmann::ordered_json goals = nlohmann::ordered_json::array();
  for (const GoalMetrics& g : r.goals) {
    goals.push_back({{"index", g.index},
                     {"goal", {g.goal_m.x(), g.goal_m.y()}},
                     {"reached", g.reached},
                     {"status", g.status},
                     {"travel_distance_m", g.travel_distance_m},
                     {"optimal_distance_m", g.optimal_distance_m},
                     {"suboptimality", g.optimal_distance_m > 0.0 && g.reached ? g.travel_distance_m / g.optimal_distance_m : 0.0},
                     {"planner_time_ms_mean", g.planner_time_ms_mean},
                     {"planner_time_ms_median", g.planner_time_ms_median},
                     {"map_update_ms_mean", g.map_update_ms_mean},
                     {"map_update_ms_median", g.map_update_ms_median},
                     {"planner_cycles", g.planner_cycles},
                     {"replanning_cycles", g.replanning_cycles},
                     {"graph_nodes", g.graph_nodes},
                     {"collisions", g.collisions},
                     {"recoveries", g.recoveries},
                     {"sim_time_s", g.sim_time_s},
                     {"final_distance_to_goal_m", g.final_distance_to_goal_m}});
  }
  nlohmann::ordered_json collisions = nlohmann::ordered_json::array();
  for (const sim::ContactEvent& c : r.collision_events) {
    collisions.push_back({{"time_s", c.start_time_s}, {"obstacle", c.obstacle_name}, {"position", {c.position_world.x(), c.position_world.y()}}});
  }
  const nlohmann::ordered_json json = {{"schema", "fpas.metrics/1"},
                                       {"world", r.world},
                                       {"world_seed", r.world_seed},
                                       {"world_source", r.world_source},
                                       {"planner", r.planner},
                                       {"seed", r.seed},
                                       {"success", r.success},
                                       {"end_reason", r.end_reason},
                                       {"collisions", r.collisions},
                                       {"recoveries", r.recoveries},
                                       {"travel_distance_m", r.travel_distance_m},
                                       {"optimal_distance_m", r.optimal_distance_m},
                                       {"sim_time_s", r.sim_time_s},
                                       {"wall_time_s", r.wall_time_s},
                                       {"real_time_factor", r.real_time_factor},
                                       {"lidar_scan_ms_median", r.lidar_ms_median},
                                       {"goals", goals},
                                       {"collision_events", collisions}};
  return json.dump(2) + "\n";
}

std::string GraphJson(const EpisodeResult& r) {
  nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const Vec3& n : r.final_graph_nodes) nodes.push_back({n.x(), n.y(), n.z()});
  for (const auto& [a, b] : r.final_graph_edges) edges.push_back({a, b});
  return nlohmann::json{{"nodes", nodes}, {"edges", edges}}.dump() + "\n";
}

}  // namespace fpas::app
