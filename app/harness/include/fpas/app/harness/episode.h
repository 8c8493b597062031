#pragma once
// One planner episode: LiDAR -> planner map -> planner -> pure pursuit -> Bullet vehicle, over a
// sequence of goals, on simulated time. The map and the planner's graph persist across goals.
// Metrics per goal and per episode as in the paper, plus collisions, success and suboptimality.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fpas/app/harness/drive.h"
#include "fpas/app/harness/pose_estimator.h"
#include "fpas/app/harness/sim_rig.h"
#include "fpas/planner/registry.h"
#include "fpas/vehicles/motion_guard.h"
#include "fpas/worlds/world_spec.h"

namespace fpas::app {

struct EpisodeOptions : RigOptions {
  std::string planner = "fpas";
  planner::PlannerConfig planner_options;
  OdometryDriftOptions drift;
  /// The follower's footprint check over the next second (vehicles/motion_guard.h).
  vehicles::MotionGuardOptions guard;
  // (The planner runs once per LiDAR scan.)
  /// Sim-time budget for the whole episode; 0 picks 4 x (optimal length / cruise speed) + 60 s per goal.
  double max_sim_time_s = 0.0;
  /// The episode ends as "stalled" when the vehicle stays within stall_radius_m of one spot for
  /// stall_timeout_s of sim time without reaching the goal: a planner dithering between two
  /// choices (seen in the tunnel: ~1100 s back and forth in one place) would otherwise burn the
  /// whole budget. 0 disables it.
  double stall_timeout_s = 120.0;
  double stall_radius_m = 3.0;
  /// Keep the whole trajectory (trajectory.csv) at the control rate. (A video observer reads it
  /// for the trail, so it stays on when one is attached.)
  bool record_trajectory = true;
  /// Keep one PlanCycleRecord per planning cycle (planner_trace.csv): why a run stalled or
  /// backtracked, readable without re-running it.
  bool record_plan_trace = true;
  /// When set, the planner's final OctoMap is written here (.bt).
  std::string save_map_path;

  /// Every option that changes what a run does (run.json records them; the output switches
  /// record_trajectory, record_plan_trace and save_map_path do not change a run and are not listed).
  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"planner", "the planner (fpas registry name)"}, planner);
    v(FieldInfo{"max_sim_time_s", "sim-time budget (s); 0: 4 x optimal time + 60 s per goal", 0.0, 1e7}, max_sim_time_s);
    v(FieldInfo{"stall_timeout_s", "end as stalled after this long within stall_radius_m of one spot (s; 0: never)", 0.0, 1e7},
      stall_timeout_s);
    v(FieldInfo{"stall_radius_m", "radius of the stall test (m)", 1e-3, 1e4}, stall_radius_m);
    RigOptions::VisitFields(v);
    v.Section("drift", drift);
    v.Section("guard", guard);
    v.Section("planner_options", planner_options);
  }
};

/// How a leg (the drive to one goal) ended.
enum class GoalStatus { kNotAttempted, kReached, kUnreachable, kTimeout, kStalled, kLeftTheWorld };
/// The names metrics.json uses: "not attempted", "reached", "unreachable", "timeout", "stalled",
/// "left the world".
const char* ToString(GoalStatus status);
/// The status of a name ToString gives; nullopt for any other text.
std::optional<GoalStatus> ParseGoalStatus(std::string_view name);

/// What the episode's state costs when a leg ends (metrics.json goals[].resources): how a long
/// episode's memory grows with the ground it has explored. The RSS figures are the process's (in
/// `fpas run` and `fpas bench` the episode has its process to itself) and differ from run to run;
/// the others are deterministic.
struct LegResources {
  double peak_rss_mib = 0.0;       ///< process peak RSS so far (VmHWM)
  double rss_mib = 0.0;            ///< process RSS now (VmRSS)
  std::size_t graph_nodes = 0;     ///< the planner's global graph (as GoalMetrics::graph_nodes)
  std::size_t graph_edges = 0;
  double octree_mib = 0.0;         ///< the OcTree's own count (octomap's memoryUsage())
  std::size_t octree_leaves = 0;
  std::size_t grid_tiles = 0;      ///< 64 x 64-cell tiles of the 2.5D traversability grid
  double known_area_m2 = 0.0;      ///< 2.5D cells classified free or obstacle, as area
  std::size_t trajectory_samples = 0;  ///< rows kept in memory for trajectory.csv so far
  std::size_t plan_trace_rows = 0;     ///< rows kept in memory for planner_trace.csv so far
};

struct GoalMetrics {
  int index = 0;  ///< 1-based
  Vec2 goal_m = Vec2::Zero();
  bool reached = false;
  GoalStatus status = GoalStatus::kNotAttempted;
  double travel_distance_m = 0.0;
  double optimal_distance_m = 0.0;  ///< omniscient optimum of this leg (0 if unknown)
  double planner_time_ms_mean = 0.0;
  double planner_time_ms_median = 0.0;
  double map_update_ms_mean = 0.0;
  double map_update_ms_median = 0.0;
  int planner_cycles = 0;
  int replanning_cycles = 0;  ///< cycles in which the replanning stage ran
  std::size_t graph_nodes = 0;  ///< global-graph size when the leg ended
  int collisions = 0;
  /// Simulated time the chassis spent touching anything during this leg (terrain included).
  double contact_time_s = 0.0;
  /// Smallest chassis-to-obstacle distance measured during this leg (the terrain excluded;
  /// capped at sim::ContactMonitorOptions::clearance_cap_m, 2 m; 0 when touching).
  double min_clearance_m = 0.0;
  int recoveries = 0;  ///< stuck recoveries the follower ran during this leg (backing out)
  double sim_time_s = 0.0;  ///< duration of this leg
  double final_distance_to_goal_m = 0.0;  ///< true distance when the leg ended
  /// kUnreachable only: the planner's reason (planner::PlanResult::unreachable_reason).
  std::string unreachable_reason;
  /// Memory and state size when the leg ended (for a leg never driven: all 0).
  LegResources resources;
};

/// One planning cycle as the planner saw it (estimated pose) and answered (planner_trace.csv).
struct PlanCycleRecord {
  double time_s = 0.0;
  int goal_index = 0;  ///< 1-based
  Pose2 pose_estimate;
  planner::PlanStatus status = planner::PlanStatus::kNoPath;
  planner::Stage stage = planner::Stage::kNone;
  bool reused_previous_path = false;
  int local_frontiers = 0;
  int global_frontiers = 0;
  std::optional<Vec3> subgoal_m;
  double path_length_m = 0.0;
  std::optional<Vec2> path_end_m;
  double openness = 0.0;
  double plan_ms = 0.0;
  double map_update_ms = 0.0;
  int graph_nodes = 0;
  int tree_nodes = 0;
  int recoveries = 0;  ///< the follower's stuck recoveries so far in the episode
  planner::PlanPhaseTimes phase_ms;  ///< where plan_ms went
};

struct EpisodeResult {
  std::string world;
  std::uint64_t world_seed = 0;
  std::string planner;
  std::uint64_t seed = 0;
  std::vector<GoalMetrics> goals;
  bool success = false;  ///< every goal reached
  int collisions = 0;
  double contact_time_s = 0.0;   ///< simulated time in contact over the episode
  double min_clearance_m = 0.0;  ///< smallest clearance over the episode (as GoalMetrics')
  int recoveries = 0;  ///< stuck recoveries over the episode
  std::vector<sim::ContactEvent> collision_events;
  double travel_distance_m = 0.0;
  double optimal_distance_m = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  double lidar_ms_median = 0.0;
  std::string end_reason;  ///< all goals reached | goal N unreachable | sim-time budget ran out
  std::string world_source;  ///< what --world named (a built-in or a file), so tools can reload it
  std::vector<TrajectorySample> trajectory;
  std::vector<PlanCycleRecord> plan_trace;
  /// The planner's global graph at the end (graph.json; `fpas plot` draws it).
  std::vector<Vec3> final_graph_nodes;
  std::vector<std::pair<int, int>> final_graph_edges;
};

class SimRig;

/// What an observer (a video recorder) may read at a frame, all const: observing never changes
/// the run, so the same seed gives the same metrics with or without it.
struct EpisodeView {
  double time_s = 0.0;
  const worlds::WorldSpec& world;
  const SimRig& rig;
  const planner::Planner& planner;
  const PointScan& last_scan;
  const std::vector<TrajectorySample>& trajectory;
  std::size_t goal_index = 0;  ///< 0-based goal being driven to
  double travel_distance_m = 0.0;
  double last_plan_ms = 0.0;
};

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  /// Frames per second of simulated time.
  virtual double frame_rate_hz() const = 0;
  virtual void OnFrame(const EpisodeView& view) = 0;
};

/// Every check RunEpisode makes of its inputs (goals, budgets, rates, follower speeds), for a
/// caller that must refuse bad input before it writes anything. Returns the physics steps per
/// control period and per scan.
std::pair<int, int> CheckEpisodeInputs(const worlds::WorldSpec& world, const EpisodeOptions& options);

/// Runs the episode. `optimal_leg_lengths_m` (one per goal, may be empty) fills optimal_distance_m.
/// The observer, if any, is called at its frame rate of simulated time.
EpisodeResult RunEpisode(const worlds::WorldSpec& world, const EpisodeOptions& options,
                         const std::vector<double>& optimal_leg_lengths_m = {}, EpisodeObserver* observer = nullptr);

}  // namespace fpas::app
